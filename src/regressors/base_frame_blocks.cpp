// Derivation (per body, at the body origin O, in base orientation; R = body -> base rotation,
// p = position of O, m, h = R h_body, Ibar = R Ibar_body R^T):
// with the velocity v = (w, v_O), the reference velocity v_r = (w_r, .) and the reference
// acceleration alpha = (alpha_a, alpha_l) (spatial, at O), the Christoffel-consistent body force
// f = I (alpha - v x v_r / 2) + (v x* I v_r + v_r x* I v) / 2 (docs/algorithms.md §3.3) is, grouped
// by parameter (triple-product identities; the terms in the reference linear velocity cancel):
//   m:    moment 0,                 force c = alpha_l + w_r x v_O
//   h:    moment h x c,             force W h, W = [psi]x + (w w_r^T + w_r w^T) / 2 - (w . w_r) 1
//   Ibar: moment Ibar psi + (w x Ibar w_r + w_r x Ibar w) / 2,  force 0
// with psi = alpha_a - w x w_r / 2. For the standard regressor (v_r = v, alpha = a) c is the
// classical acceleration of O, psi = wdot and W = [wdot]x + [w]x[w]x. The momentum I v is the
// same with w = w_r = 0 in the quadratic terms, psi = w and c = v_O. Moments are moved to the
// base origin with n_0 = n + p x f.
//
// Two passes: the recursion over the tree (scalar) leaves R, p and the velocities and
// acceleration about the base origin of every body in s.blocks.kinematics; the blocks then follow
// body by body with no dependence between bodies, eight at a time in SIMD lanes over the
// structure of arrays.
#include "base_frame_blocks.hpp"

#include <array>
#include <cmath>

#include "../algorithms/common.hpp"
#include "../kernels/joint_rotation.hpp"
#include "../kernels/lane_sincos.hpp"

namespace ardl::detail {

namespace {

/// Rows of BodyForceBlocks::kinematics (element (e, i) at e * stride + i).
enum KinematicsRow : int { kR = 0, kP = 9, kW = 12, kV = 15, kWr = 18, kAa = 21, kAl = 24 };

using Vec = std::array<double, 3>;

__attribute__((always_inline)) inline Vec cross3(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// A body's state in the recursion, in plain scalars (what the blocks need): R, p, velocity
/// (w, v about the base origin), reference angular velocity, reference acceleration.
struct BodyState {
  double R[3][3];  // R[row][col], body -> base
  Vec p, w, v, wr, A_angular, A_linear;
};

/// One step of the recursion: body b's state from its parent's (the base's for a root body).
/// The joint axis S = (z, p x z) (revolute) or (0, z) (prismatic) goes to row v of Sw, and
/// v_j x S_j to row v of Sdw for kMomentum. Every index is a compile-time constant (the axis by
/// a switch), so that on a chain the state stays in registers from one body to the next.
template <BlockKind kKind>
__attribute__((always_inline)) inline void step(const JointModel& J, const BodyState& parent, double q,
                                                double c, double s, double qd, double qd_r,
                                                double qdd_r, BodyState& x, Scratch& scratch) {
  constexpr bool kMomentum = kKind == BlockKind::kMomentum;
  // Pose: R = R_parent E_T^T R_J(q); p = p_parent + R_parent r_T (+ q z, prismatic).
  Vec z;
  detail::compose_joint_pose(J, parent.R, parent.p.data(), q, c, s, x.R, x.p.data(), z.data());
  const bool revolute = J.rotational();
  const Vec zero{0.0, 0.0, 0.0};
  const Vec S_angular = revolute ? z : zero, S_linear = revolute ? cross3(x.p, z) : z;
  const int v = J.idx_v();
  for (int k = 0; k < 3; ++k) scratch.Sw(v, k) = S_angular[k], scratch.Sw(v, 3 + k) = S_linear[k];

  // Velocities and reference acceleration about the base origin: no frame changes needed.
  for (int k = 0; k < 3; ++k)
    x.w[k] = parent.w[k] + S_angular[k] * qd, x.v[k] = parent.v[k] + S_linear[k] * qd;
  const Vec wS = cross3(x.w, S_angular), wSl = cross3(x.w, S_linear), vS = cross3(x.v, S_angular);
  if constexpr (kMomentum) {
    for (int k = 0; k < 3; ++k) scratch.Sdw(v, k) = wS[k], scratch.Sdw(v, 3 + k) = wSl[k] + vS[k];
  } else {
    if constexpr (kKind == BlockKind::kSlotineLi)
      for (int k = 0; k < 3; ++k) x.wr[k] = parent.wr[k] + S_angular[k] * qd_r;
    // A = A_parent + S qdd_r + V x S qd_r
    for (int k = 0; k < 3; ++k) {
      x.A_angular[k] = parent.A_angular[k] + S_angular[k] * qdd_r + wS[k] * qd_r;
      x.A_linear[k] = parent.A_linear[k] + S_linear[k] * qdd_r + (wSl[k] + vS[k]) * qd_r;
    }
  }
}

/// Body i's column of the structure of arrays: the state that step() left, or that a child
/// reads back (trees).
template <BlockKind kKind>
__attribute__((always_inline)) inline void store_state(const BodyState& x, double* kin,
                                                       Eigen::Index n, int i) {
  auto put3 = [&](int row, const Vec& value) {
    for (int k = 0; k < 3; ++k) kin[(row + k) * n + i] = value[k];
  };
  for (int e = 0; e < 9; ++e) kin[(kR + e) * n + i] = x.R[e % 3][e / 3];
  put3(kP, x.p), put3(kW, x.w), put3(kV, x.v);
  if (kKind == BlockKind::kSlotineLi) put3(kWr, x.wr);
  if (kKind != BlockKind::kMomentum) put3(kAa, x.A_angular), put3(kAl, x.A_linear);
}

template <BlockKind kKind>
__attribute__((always_inline)) inline void load_state(BodyState& x, const double* kin,
                                                      Eigen::Index n, int i) {
  auto get3 = [&](int row, Vec& value) {
    for (int k = 0; k < 3; ++k) value[k] = kin[(row + k) * n + i];
  };
  for (int e = 0; e < 9; ++e) x.R[e % 3][e / 3] = kin[(kR + e) * n + i];
  get3(kP, x.p), get3(kW, x.w), get3(kV, x.v);
  if (kKind == BlockKind::kSlotineLi) get3(kWr, x.wr);
  if (kKind != BlockKind::kMomentum) get3(kAa, x.A_angular), get3(kAl, x.A_linear);
}

/// The recursion: poses, axes, velocities and the reference acceleration about the base origin,
/// into s.blocks.kinematics. On a chain (body i's parent is i - 1) each body's state passes to
/// the next in registers; on a tree a body reads its parent's back from the structure of arrays
/// (scalar stores reread as the same scalars, which store forwarding serves without a stall;
/// Eigen structs copied and reread at other widths and offsets stall on every body).
template <BlockKind kKind, bool kChain>
void recursion(const Model& model, Scratch& s, const double* q, const double* qd,
               const double* qd_r, const double* qdd_r, const MovingBase* moving) {
  const auto& bodies = model.bodies();
  BodyForceBlocks& blocks = s.blocks;
  const Eigen::Index n = blocks.stride;
  double* kin = blocks.kinematics.data();
  BodyState base{};
  for (int k = 0; k < 3; ++k) base.R[k][k] = 1.0, base.A_linear[k] = -model.gravity()[k];
  if (moving)
    for (int k = 0; k < 3; ++k) {
      base.w[k] = moving->velocity.angular[k], base.v[k] = moving->velocity.linear[k];
      base.wr[k] = moving->reference_angular[k];
      base.A_angular[k] = moving->acceleration.angular[k];
      base.A_linear[k] = moving->acceleration.linear[k];
    }
  BodyState previous = base, parent;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    const int v = J.idx_v();
    const double qd_ref = kKind == BlockKind::kSlotineLi ? qd_r[v] : qd[v];
    const double qdd_ref = kKind == BlockKind::kMomentum ? 0.0 : qdd_r[v];
    // The two branches stay apart: with one step() through a reference to either state, GCC
    // keeps a chain's state in memory instead of registers.
    if constexpr (kChain) {
      BodyState x;
      step<kKind>(J, previous, q[J.idx_q()], s.sines.cos[i], s.sines.sin[i], qd[v],
                  qd_ref, qdd_ref, x, s);
      store_state<kKind>(x, kin, n, i);
      previous = x;
    } else {
      if (b.parent >= 0) load_state<kKind>(parent, kin, n, b.parent);
      BodyState x;
      step<kKind>(J, b.parent >= 0 ? parent : base, q[J.idx_q()], s.sines.cos[i],
                  s.sines.sin[i], qd[v], qd_ref, qdd_ref, x, s);
      store_state<kKind>(x, kin, n, i);
    }
  }
}

template <BlockKind kKind>
void forward_pass(const Model& model, Scratch& s, const double* q, const double* qd,
                  const double* qd_r, const double* qdd_r, const MovingBase* base) {
  // The velocities are first read only after the sines: ask for them now, so that inputs not in
  // cache arrive together (a controller's are hot; a benchmark cycling over many states' not).
  const int nv = model.nv();
  for (const double* x : {qd, qd_r, qdd_r})
    if (x != nullptr && nv > 0) __builtin_prefetch(x), __builtin_prefetch(x + nv - 1);
  compute_joint_sines(model, s.sines, q);
  if (model.is_chain())
    recursion<kKind, true>(model, s, q, qd, qd_r, qdd_r, base);
  else
    recursion<kKind, false>(model, s, q, qd, qd_r, qdd_r, base);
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
void blocks_from_kinematics(BodyForceBlocks& blocks, Eigen::Index lanes) {
  constexpr bool kSame = kKind == BlockKind::kStandard;
  constexpr bool kLinear = kKind == BlockKind::kMomentum;
  const Eigen::Index n = blocks.stride;
  const double* in = blocks.kinematics.data();
  double* out = blocks.K.data();
  for (Eigen::Index i = 0; i < lanes; i += 8) {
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
    // Ibar x. Column (a, b) of L(x) is x_b e_a + x_a e_b (x_a e_a for a diagonal one), and
    // R (u_b x e_a) = u x r_a with r_a = R e_a, so in base coordinates column (a, b) is
    //   psi_b,b r_a + psi_b,a r_b + (wr_b,b t_a + wr_b,a t_b + w_b,b tr_a + w_b,a tr_b) / 2
    // with t_a = w x r_a, tr_a = wr x r_a (kStandard: w_b,b t_a + w_b,a t_b).
    Lanes t[3][3], tr[3][3];  // t[a]: w x r_a (kSlotineLi: halved, as tr)
    for (int col = 0; col < 3 && !kLinear; ++col) {
      const Lanes r[3] = {R[0][col], R[1][col], R[2][col]};
      if (kSame) {
        cross(w, r, t[col]);
      } else {
        Lanes half_w[3], half_wr[3];
        for (int k = 0; k < 3; ++k) half_w[k] = 0.5 * w[k], half_wr[k] = 0.5 * wr[k];
        cross(half_w, r, t[col]);
        cross(half_wr, r, tr[col]);
      }
    }
    static constexpr int kPairs[6][2] = {{0, 0}, {0, 1}, {1, 1}, {0, 2}, {1, 2}, {2, 2}};
    for (int col = 0; col < 6; ++col) {
      const int a = kPairs[col][0], b = kPairs[col][1];
      for (int j = 0; j < 3; ++j) {
        Lanes n = psib[b] * R[j][a];
        if (a != b) n += psib[a] * R[j][b];
        if (kSame) {
          n += wb[b] * t[a][j];
          if (a != b) n += wb[a] * t[b][j];
        } else if (!kLinear) {
          n += wrb[b] * t[a][j] + wb[b] * tr[a][j];
          if (a != b) n += wrb[a] * t[b][j] + wb[a] * tr[b][j];
        }
        put(24 + 3 * col + j, n);
      }
    }
  }
}

}  // namespace

void gravity_force_blocks(const Model& model, const Scratch& s, BodyForceBlocks& gravity) {
  // c = -a_g, the acceleration of every body origin (docs: c with v = 0, alpha = (0, -a_g)).
  const Lanes c[3] = {Lanes::Constant(-model.gravity()[0]), Lanes::Constant(-model.gravity()[1]),
                      Lanes::Constant(-model.gravity()[2])};
  const Eigen::Index n = s.blocks.stride;
  const double* in = s.blocks.kinematics.data();
  double* out = gravity.K.data();
  for (Eigen::Index i = 0; i < lane_count(model); i += 8) {
    auto get = [&](int e) -> Lanes { return Eigen::Map<const Lanes>(in + e * n + i); };
    auto put = [&](int e, const Lanes& value) { Eigen::Map<Lanes>(out + e * n + i) = value; };
    const Lanes p[3] = {get(kP), get(kP + 1), get(kP + 2)};
    Lanes n0[3];
    cross(p, c, n0);
    for (int k = 0; k < 3; ++k) put(k, n0[k]), put(3 + k, c[k]);
    // h_k: moment r_k x c (r_k = R e_k), force 0.
    for (int k = 0; k < 3; ++k) {
      const Lanes r[3] = {get(kR + 3 * k), get(kR + 3 * k + 1), get(kR + 3 * k + 2)};
      Lanes rc[3];
      cross(r, c, rc);
      for (int j = 0; j < 3; ++j) put(6 * (1 + k) + j, rc[j]);
    }
  }
}

void base_frame_force_blocks(BlockKind kind, const Model& model, Scratch& s, const double* q,
                             const double* qd, const double* qd_r, const double* qdd_r,
                             const MovingBase* base) {
  switch (kind) {
    case BlockKind::kStandard:
      forward_pass<BlockKind::kStandard>(model, s, q, qd, nullptr, qdd_r, base);
      return blocks_from_kinematics<BlockKind::kStandard>(s.blocks, lane_count(model));
    case BlockKind::kSlotineLi:
      forward_pass<BlockKind::kSlotineLi>(model, s, q, qd, qd_r, qdd_r, base);
      return blocks_from_kinematics<BlockKind::kSlotineLi>(s.blocks, lane_count(model));
    case BlockKind::kMomentum:
      forward_pass<BlockKind::kMomentum>(model, s, q, qd, nullptr, nullptr, base);
      return blocks_from_kinematics<BlockKind::kMomentum>(s.blocks, lane_count(model));
  }
}

}  // namespace ardl::detail
