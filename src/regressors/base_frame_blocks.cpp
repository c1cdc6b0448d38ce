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
// classical acceleration of O, psi = wdot and W = [wdot]x + [w]x[w]x. Moments are moved to the
// base origin with n_0 = n + p x f. Because Ibar only ever produces a moment, the bottom rows of
// the six inertia columns are zero, which the entry kernels use.
#include "base_frame_blocks.hpp"

#include <cmath>

#include "../algorithms/common.hpp"

namespace ardl::detail {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Matrix3x6 = Eigen::Matrix<double, 3, 6>;

/// Body -> base rotation after the joint, G R_J(q) with G = R_parent E_T^T and R_J the rotation by
/// q about the unit axis a (body coordinates). For a = +-e_k only two columns of G turn (the
/// common case of URDF arms); otherwise R_J = c 1 + s [a]x + (1 - c) a a^T (Rodrigues). Both are
/// products with an exact rotation, so rounding does not grow along a long chain (the shortcut
/// G [a]x = [G a]x G holds only for an exactly orthogonal G, and its error grew geometrically).
Matrix3d rotate_about_axis(const Matrix3d& G, const Vector3d& a, double q) {
  const double c = std::cos(q), s = std::sin(q);
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    if (a[k1] != 0.0 || a[k2] != 0.0 || std::abs(a[k]) != 1.0) continue;
    const double sk = a[k] * s;  // rotation by q about -e_k is rotation by -q about e_k
    Matrix3d R;
    R.col(k) = G.col(k);
    R.col(k1) = c * G.col(k1) + sk * G.col(k2);
    R.col(k2) = c * G.col(k2) - sk * G.col(k1);
    return R;
  }
  const double t = 1.0 - c;
  Matrix3d RJ;
  RJ << c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
      t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x(),
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z();
  return G * RJ;
}

/// a x col of L(b), accumulated with a scale: block += scale [a]x L(b), where L(b) pi_I = Ibar b
/// for pi_I = (Ixx, Ixy, Iyy, Ixz, Iyz, Izz).
void add_cross_L(const Vector3d& a, const Vector3d& b, double scale, Matrix3x6& block) {
  const Vector3d ax(0.0, a.z(), -a.y()), ay(-a.z(), 0.0, a.x()), az(a.y(), -a.x(), 0.0);
  block.col(0) += (scale * b.x()) * ax;
  block.col(1) += scale * (b.y() * ax + b.x() * ay);
  block.col(2) += (scale * b.y()) * ay;
  block.col(3) += scale * (b.z() * ax + b.x() * az);
  block.col(4) += scale * (b.z() * ay + b.y() * az);
  block.col(5) += (scale * b.z()) * az;
}

/// L(b): Ibar b = L(b) pi_I.
Matrix3x6 rate_matrix(const Vector3d& b) {
  Matrix3x6 L;
  L << b.x(), b.y(), 0, b.z(), 0, 0,  //
      0, b.x(), b.y(), 0, b.z(), 0,   //
      0, 0, 0, b.x(), b.y(), b.z();
  return L;
}

template <bool kSlotineLi>
void force_blocks(const Model& model, Scratch& s, const double* q, const double* qd,
                  const double* qd_r, const double* qdd_r) {
  const auto& bodies = model.bodies();
  const Motion a0 = base_acceleration(model);
  const Motion zero{Vector3d::Zero(), Vector3d::Zero()};
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = bodies[i];
    BaseFrameBody& x = s.base_bodies[i];
    const bool root = b.parent < 0;
    const BaseFrameBody* parent = root ? nullptr : &s.base_bodies[b.parent];

    // Pose and joint axis.
    const Transform& XT = b.joint_placement;
    const Matrix3d G = root ? XT.rotation.transpose() : Matrix3d(parent->R * XT.rotation.transpose());
    const Vector3d z = G * b.axis;
    x.p = root ? XT.translation : Vector3d(parent->p + parent->R * XT.translation);
    const double qi = q[b.q_index];
    Motion S;
    if (b.joint_type == JointType::Prismatic) {
      x.R = G;
      x.p += qi * z;
      S = {Vector3d::Zero(), z};
    } else {
      x.R = rotate_about_axis(G, b.axis, qi);
      S = {z, x.p.cross(z)};
    }
    s.Sw.row(b.v_index) << S.angular.transpose(), S.linear.transpose();

    // Velocities and reference acceleration about the base origin: no frame changes needed.
    const int v = b.v_index;
    x.V = (root ? zero : parent->V) + S * qd[v];
    const Motion SqdR = kSlotineLi ? S * qd_r[v] : S * qd[v];
    if (kSlotineLi) x.W = (root ? zero : parent->W) + SqdR;
    x.A = (root ? a0 : parent->A) + S * qdd_r[v] + cross(x.V, SqdR);

    // The quantities of the derivation at the body origin.
    const Vector3d& w = x.V.angular;
    const Vector3d& wr = kSlotineLi ? x.W.angular : w;
    const Vector3d vO = x.V.linear + w.cross(x.p);
    const Vector3d c = x.A.linear + x.A.angular.cross(x.p) + wr.cross(vO);
    const Vector3d psi = kSlotineLi ? Vector3d(x.A.angular - 0.5 * w.cross(wr)) : x.A.angular;
    const Vector3d w_b = x.R.transpose() * w;
    const Vector3d wr_b = kSlotineLi ? Vector3d(x.R.transpose() * wr) : w_b;
    const Vector3d psi_b = x.R.transpose() * psi;
    const double w_wr = w.dot(wr);

    auto K = s.Kw.block<6, 10>(0, 10 * i);
    K.col(0) << x.p.cross(c), c;
    for (int k = 0; k < 3; ++k) {
      const Vector3d r = x.R.col(k);  // h = e_k in the body frame
      const Vector3d f = psi.cross(r) + 0.5 * (wr_b[k] * w + w_b[k] * wr) - w_wr * r;
      K.col(1 + k) << r.cross(c) + x.p.cross(f), f;
    }
    Matrix3x6 inertia = rate_matrix(psi_b);
    if (kSlotineLi) {
      add_cross_L(w_b, wr_b, 0.5, inertia);
      add_cross_L(wr_b, w_b, 0.5, inertia);
    } else {
      add_cross_L(w_b, w_b, 1.0, inertia);
    }
    K.block<3, 6>(0, 4).noalias() = x.R * inertia;
    K.block<3, 6>(3, 4).setZero();
  }
}

}  // namespace

void base_frame_force_blocks(const Model& model, Scratch& s, const double* q, const double* qd,
                             const double* qd_r, const double* qdd_r) {
  if (qd_r)
    force_blocks<true>(model, s, q, qd, qd_r, qdd_r);
  else
    force_blocks<false>(model, s, q, qd, nullptr, qdd_r);
}

}  // namespace ardl::detail
