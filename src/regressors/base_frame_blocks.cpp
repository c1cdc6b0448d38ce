// Derivation (per body, at the body origin O, in base orientation; R = body -> base rotation,
// p = position of O, m, h = R h_body, Ibar = R Ibar_body R^T):
// with the velocity v = (w, v_O), the reference velocity v_r = (w_r, .) and the reference
// acceleration alpha = (alpha_a, alpha_l) (spatial, at O), the Christoffel-consistent body force
// f = I (alpha - v x v_r / 2) + (v x* I v_r + v_r x* I v) / 2 (algorithms.md §3.3) is, grouped
// by parameter (triple-product identities; the terms in the reference linear velocity cancel):
//   m:    moment 0,                 force c = alpha_l + w_r x v_O
//   h:    moment h x c,             force W h, W = [psi]x + (w w_r^T + w_r w^T) / 2 - (w . w_r) 1
//   Ibar: moment Ibar psi + (w x Ibar w_r + w_r x Ibar w) / 2,  force 0
// with psi = alpha_a - w x w_r / 2. For the standard regressor (v_r = v, alpha = a) c is the
// classical acceleration of O, psi = wdot and W = [wdot]x + [w]x[w]x. The momentum I v is the
// same with w = w_r = 0 in the quadratic terms, psi = w and c = v_O. Moments are moved to the
// base origin with n_0 = n + p x f.
//
// Two passes: the recursion over the tree (scalar) leaves R, p and the
// velocities and acceleration about the base origin of every body in s.blocks.kinematics; the
// blocks then follow body by body with no dependence between bodies, eight at a time in SIMD
// lanes over the structure of arrays.
#include "base_frame_blocks.hpp"

#include <array>
#include <cmath>

#include "../algorithms/common.hpp"
#include "../detail/lane_sincos.hpp"

namespace ardl::detail {

namespace {


/// Rows of BodyForceBlocks::kinematics (element (e, i) at e * stride + i).
enum KinematicsRow : int { kR = 0, kP = 9, kW = 12, kV = 15, kWr = 18, kAa = 21, kAl = 24 };

/// A body's column of the structure of arrays: entry e at at(e).
struct Column {
  double* base;
  Eigen::Index stride;
  double& at(int e) const { return base[e * stride]; }
  double R(int row, int col) const { return base[(kR + 3 * col + row) * stride]; }
};

using Vec = std::array<double, 3>;

__attribute__((always_inline)) inline Vec cross3(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// R = G R_J(q), R_J the rotation by q about the unit axis a (body coordinates), G = R_parent
/// E_T^T, both in columns of the structure of arrays (G may be R's own column: each entry is read
/// before it is written). For a = +-e_k only two columns of G turn (the common case of URDF
/// arms); otherwise R_J = c 1 + s [a]x + (1 - c) a a^T (Rodrigues). Both are products with an
/// exact rotation, so rounding does not grow along a long chain (the shortcut G [a]x = [G a]x G
/// holds only for an exactly orthogonal G, and its error grew geometrically).
__attribute__((always_inline)) inline void turn_by_joint(const Body& b, double c, double s,
                                                         const Column& G, const Column& R) {
  if (b.axis_index >= 0) {
    const int k = b.axis_index, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double sk = b.axis_sign * s;  // rotation by q about -e_k is rotation by -q about e_k
    for (int r = 0; r < 3; ++r) {
      const double g1 = G.R(r, k1), g2 = G.R(r, k2);
      R.at(kR + 3 * k + r) = G.R(r, k);
      R.at(kR + 3 * k1 + r) = c * g1 + sk * g2;
      R.at(kR + 3 * k2 + r) = c * g2 - sk * g1;
    }
    return;
  }
  const Eigen::Vector3d& a = b.axis;
  const double t = 1.0 - c;
  const double RJ[3][3] = {
      {c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y()},
      {t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x()},
      {t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z()}};
  double g[3][3];
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) g[r][col] = G.R(r, col);
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      R.at(kR + 3 * col + r) = g[r][0] * RJ[0][col] + g[r][1] * RJ[1][col] + g[r][2] * RJ[2][col];
}

/// The recursion: poses, axes, velocities and the reference acceleration about the base origin.
/// Its state lives only in the structure of arrays, as scalars (each body reads its parent's
/// entries there): a scalar store reread as the same scalar is forwarded without a stall, where
/// Eigen structs copied and reread at other widths and offsets stalled on every body.
template <BlockKind kKind>
void forward_pass(const Model& model, Scratch& s, const double* q, const double* qd,
                  const double* qd_r, const double* qdd_r) {
  constexpr bool kSlotineLi = kKind == BlockKind::kSlotineLi;
  constexpr bool kMomentum = kKind == BlockKind::kMomentum;
  const auto& bodies = model.bodies();
  const Motion a0 = base_acceleration(model);
  BodyForceBlocks& blocks = s.blocks;
  const Eigen::Index n = blocks.stride;
  double* kin = blocks.kinematics.data();
  // sin and cos of every joint angle at once, eight lanes at a time.
  for (int i = 0; i < model.num_bodies(); ++i)
    blocks.angle[i] = bodies[i].joint_type == JointType::Prismatic ? 0.0 : q[bodies[i].q_index];
  for (Eigen::Index i = 0; i < n; i += 8) {
    Lanes sin_q, cos_q;
    lane_sincos(Eigen::Map<const Lanes>(blocks.angle.data() + i), sin_q, cos_q);
    Eigen::Map<Lanes>(blocks.sin_angle.data() + i) = sin_q;
    Eigen::Map<Lanes>(blocks.cos_angle.data() + i) = cos_q;
  }
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = bodies[i];
    const bool root = b.parent < 0;
    const Column x{kin + i, n}, parent{kin + (root ? 0 : b.parent), n};
    auto get = [root, &parent](int e, double base_value) {
      return root ? base_value : parent.at(e);
    };
    auto get3 = [&get](int row, const Eigen::Vector3d& base_value) {
      return Vec{get(row, base_value[0]), get(row + 1, base_value[1]), get(row + 2, base_value[2])};
    };
    auto put3 = [&x](int row, const Vec& value) {
      for (int k = 0; k < 3; ++k) x.at(row + k) = value[k];
    };
    // Pose: R = G R_J(q), G = R_parent E_T^T; p = p_parent + R_parent r_T (+ q z, prismatic).
    const Transform& XT = b.joint_placement;
    Vec p = get3(kP, Eigen::Vector3d::Zero());
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) p[r] += (root ? double(r == k) : parent.R(r, k)) * XT.translation[k];
    Column G = parent;  // URDF joints usually have rpy = 0: G = R_parent
    if (root || b.placement_rotates) {
      double g[3][3];
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
          g[r][col] = 0.0;
          for (int k = 0; k < 3; ++k)
            g[r][col] += (root ? double(r == k) : parent.R(r, k)) * XT.rotation(col, k);
        }
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) x.at(kR + 3 * col + r) = g[r][col];
      G = x;
    }
    // Joint axis in base coordinates (the rotation about it leaves it alone).
    Vec z;
    for (int r = 0; r < 3; ++r)
      z[r] = b.axis_index >= 0
                 ? b.axis_sign * G.R(r, b.axis_index)
                 : G.R(r, 0) * b.axis[0] + G.R(r, 1) * b.axis[1] + G.R(r, 2) * b.axis[2];
    // S = (z, p x z) for a revolute joint, (0, z) for a prismatic one.
    Vec S_angular, S_linear;
    if (b.joint_type == JointType::Prismatic) {
      if (G.base != x.base)
        for (int e = 0; e < 9; ++e) x.at(kR + e) = G.at(kR + e);
      for (int k = 0; k < 3; ++k) p[k] += q[b.q_index] * z[k];
      S_angular = {0.0, 0.0, 0.0};
      S_linear = z;
    } else {
      turn_by_joint(b, blocks.cos_angle[i], blocks.sin_angle[i], G, x);
      S_angular = z;
      S_linear = cross3(p, z);
    }
    put3(kP, p);
    const int v = b.v_index;
    for (int k = 0; k < 3; ++k) s.Sw(v, k) = S_angular[k], s.Sw(v, 3 + k) = S_linear[k];

    // Velocities and reference acceleration about the base origin: no frame changes needed.
    const double qdv = qd[v];
    Vec w = get3(kW, Eigen::Vector3d::Zero()), v0 = get3(kV, Eigen::Vector3d::Zero());
    for (int k = 0; k < 3; ++k) w[k] += S_angular[k] * qdv, v0[k] += S_linear[k] * qdv;
    put3(kW, w), put3(kV, v0);
    if constexpr (kMomentum) {
      // v x S for Y3 of the filtered regressor.
      const Vec wS = cross3(w, S_angular), wSl = cross3(w, S_linear), vS = cross3(v0, S_angular);
      for (int k = 0; k < 3; ++k) s.Sdw(v, k) = wS[k], s.Sdw(v, 3 + k) = wSl[k] + vS[k];
    } else {
      const double qr = kSlotineLi ? qd_r[v] : qdv;
      if constexpr (kSlotineLi) {
        Vec wr = get3(kWr, Eigen::Vector3d::Zero());
        for (int k = 0; k < 3; ++k) wr[k] += S_angular[k] * qr;
        put3(kWr, wr);
      }
      // A = A_parent + S qdd_r + V x S qd_r
      Vec A_angular = get3(kAa, a0.angular), A_linear = get3(kAl, a0.linear);
      const Vec wS = cross3(w, S_angular), wSl = cross3(w, S_linear), vS = cross3(v0, S_angular);
      const double qa = qdd_r[v];
      for (int k = 0; k < 3; ++k) {
        A_angular[k] += S_angular[k] * qa + wS[k] * qr;
        A_linear[k] += S_linear[k] * qa + (wSl[k] + vS[k]) * qr;
      }
      put3(kAa, A_angular), put3(kAl, A_linear);
    }
  }
}

// Lanes (lane_sincos.hpp): eight bodies at a time, one SIMD lane each (AVX-512: one register;
// narrower instruction sets: several).

__attribute__((always_inline)) inline void cross(const Lanes* a, const Lanes* b, Lanes* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

/// The blocks from the kinematics, every body independently. kStandard: w_r = w (the symmetrised
/// terms collapse); kMomentum: no quadratic terms (w = w_r = 0).
template <BlockKind kKind>
void blocks_from_kinematics(BodyForceBlocks& blocks) {
  constexpr bool kSame = kKind == BlockKind::kStandard;
  constexpr bool kLinear = kKind == BlockKind::kMomentum;
  const Eigen::Index n = blocks.stride;
  const double* in = blocks.kinematics.data();
  double* out = blocks.K.data();
  for (Eigen::Index i = 0; i < n; i += 8) {
    auto get = [&](int e) -> Lanes { return Eigen::Map<const Lanes>(in + e * n + i); };
    auto put = [&](int e, const Lanes& value) { Eigen::Map<Lanes>(out + e * n + i) = value; };
    Lanes R[3][3];  // R[row][col]
    for (int e = 0; e < 9; ++e) R[e % 3][e / 3] = get(kR + e);
    Lanes p[3], w[3], v0[3], wr[3], alpha_a[3], alpha_l[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = get(kP + k), w[k] = get(kW + k), v0[k] = get(kV + k);
      if (kKind == BlockKind::kSlotineLi) wr[k] = get(kWr + k);
      if (!kLinear) alpha_a[k] = get(kAa + k), alpha_l[k] = get(kAl + k);
    }
    // vO = v_0 + w x p (velocity of the body origin); the derivation's c and psi.
    Lanes vO[3], c[3], psi[3];
    cross(w, p, vO);
    for (int k = 0; k < 3; ++k) vO[k] += v0[k];
    if (kLinear) {
      for (int k = 0; k < 3; ++k) psi[k] = w[k], c[k] = vO[k], w[k] = wr[k] = Lanes::Zero();
    } else {
      if (kSame)
        for (int k = 0; k < 3; ++k) wr[k] = w[k];
      Lanes ap[3], wv[3];
      cross(alpha_a, p, ap);
      cross(wr, vO, wv);
      for (int k = 0; k < 3; ++k) c[k] = alpha_l[k] + ap[k] + wv[k];
      if (kSame) {
        for (int k = 0; k < 3; ++k) psi[k] = alpha_a[k];
      } else {
        Lanes wwr[3];
        cross(w, wr, wwr);
        for (int k = 0; k < 3; ++k) psi[k] = alpha_a[k] - 0.5 * wwr[k];
      }
    }
    // Body-frame components R^T x.
    Lanes wb[3], wrb[3], psib[3];
    for (int k = 0; k < 3; ++k) {
      psib[k] = R[0][k] * psi[0] + R[1][k] * psi[1] + R[2][k] * psi[2];
      if (kLinear) continue;
      wb[k] = R[0][k] * w[0] + R[1][k] * w[1] + R[2][k] * w[2];
      wrb[k] = kSame ? wb[k] : Lanes(R[0][k] * wr[0] + R[1][k] * wr[1] + R[2][k] * wr[2]);
    }
    const Lanes w_wr = kLinear ? Lanes::Zero() : Lanes(w[0] * wr[0] + w[1] * wr[1] + w[2] * wr[2]);
    // m: moment p x c, force c.
    Lanes n0[3];
    cross(p, c, n0);
    for (int k = 0; k < 3; ++k) put(k, n0[k]), put(3 + k, c[k]);
    // h_k: force f = psi x r + (wr_b[k] w + w_b[k] wr) / 2 - (w . wr) r, moment r x c + p x f.
    for (int k = 0; k < 3; ++k) {
      const Lanes r[3] = {R[0][k], R[1][k], R[2][k]};
      Lanes f[3], rc[3], pf[3];
      cross(psi, r, f);
      if (kSame)
        for (int j = 0; j < 3; ++j) f[j] += wb[k] * w[j] - w_wr * r[j];
      else if (!kLinear)
        for (int j = 0; j < 3; ++j) f[j] += 0.5 * (wrb[k] * w[j] + wb[k] * wr[j]) - w_wr * r[j];
      cross(r, c, rc);
      cross(p, f, pf);
      for (int j = 0; j < 3; ++j) put(6 * (1 + k) + j, rc[j] + pf[j]), put(6 * (1 + k) + 3 + j, f[j]);
    }
    // Ibar: in body coordinates L(psi_b) + ([w_b]x L(wr_b) + [wr_b]x L(w_b)) / 2, L(x) pi_I =
    // Ibar x; column (a, b) of L(x) is x_b e_a + x_a e_b (x_a e_a for a diagonal one), so
    // [u]x L(x) has columns x_b (u x e_a) + x_a (u x e_b). u x e_a is row a of ux.
    const Lanes zero = Lanes::Zero();
    Lanes ux[3][3], vx[3][3];  // row a: u x e_a
    auto cross_rows = [&zero](const Lanes* u, Lanes (*rows)[3]) {
      rows[0][0] = zero, rows[0][1] = u[2], rows[0][2] = -u[1];
      rows[1][0] = -u[2], rows[1][1] = zero, rows[1][2] = u[0];
      rows[2][0] = u[1], rows[2][1] = -u[0], rows[2][2] = zero;
    };
    if (!kLinear) cross_rows(wb, ux);
    if (!kLinear && !kSame) cross_rows(wrb, vx);
    static constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {1, 1}, {0, 2}, {1, 2}, {2, 2}};
    for (int col = 0; col < 6; ++col) {
      const int a = kPairs[col][0], b = kPairs[col][1];
      Lanes body[3];
      for (int j = 0; j < 3; ++j) {
        if (kLinear) {
          body[j] = zero;
        } else if (kSame) {
          body[j] = wb[b] * ux[a][j];
          if (a != b) body[j] += wb[a] * ux[b][j];
        } else {
          body[j] = 0.5 * (wrb[b] * ux[a][j] + wb[b] * vx[a][j]);
          if (a != b) body[j] += 0.5 * (wrb[a] * ux[b][j] + wb[a] * vx[b][j]);
        }
      }
      body[a] += psib[b];
      if (a != b) body[b] += psib[a];
      for (int j = 0; j < 3; ++j)
        put(24 + 3 * col + j, R[j][0] * body[0] + R[j][1] * body[1] + R[j][2] * body[2]);
    }
  }
}

}  // namespace

void base_frame_force_blocks(BlockKind kind, const Model& model, Scratch& s, const double* q,
                             const double* qd, const double* qd_r, const double* qdd_r) {
  switch (kind) {
    case BlockKind::kStandard:
      forward_pass<BlockKind::kStandard>(model, s, q, qd, nullptr, qdd_r);
      return blocks_from_kinematics<BlockKind::kStandard>(s.blocks);
    case BlockKind::kSlotineLi:
      forward_pass<BlockKind::kSlotineLi>(model, s, q, qd, qd_r, qdd_r);
      return blocks_from_kinematics<BlockKind::kSlotineLi>(s.blocks);
    case BlockKind::kMomentum:
      forward_pass<BlockKind::kMomentum>(model, s, q, qd, nullptr, nullptr);
      return blocks_from_kinematics<BlockKind::kMomentum>(s.blocks);
  }
}

}  // namespace ardl::detail
