// The joint transform, velocity and acceleration step of one body on plain scalars, shared by
// inverse dynamics (inverse_dynamics.cpp) and the articulated-body algorithm
// (forward_dynamics.cpp), so that both compute X_i, v_i and a_i with the same operations in the
// same order, to the last bit: ID(FD(tau)) = tau then holds to rounding on long chains.
//
// Motions and forces are 6-arrays [angular; linear]. Each joint's computation is picked by its
// kind: an axis-aligned joint's S is sign e_k, so S qd and v x S qd touch single entries, and
// its X turns two coordinates about e_k unless the placement rotates.
#pragma once

#include "ardl/model/joint_model.hpp"
#include "joint_sines.hpp"

namespace ardl::detail {

constexpr int kGeneral = 6;  ///< the kind of a joint whose axis is not axis-aligned

/// 0..2: revolute about sign e_kind; 3..5: prismatic along sign e_{kind - 3}; 6: any other axis.
inline int joint_kind(const JointModel& J) {
  if (J.alignment() == AxisAlignment::General) return kGeneral;
  return static_cast<int>(J.alignment()) + (J.rotational() ? 0 : 3);
}

/// The parts of kind kKind that are compile-time constants.
template <int kKind>
struct JointKind {
  static constexpr bool kAligned = kKind < kGeneral;
  static constexpr bool kRevolute = kKind < 3;  // axis-aligned revolute
  static constexpr bool kOther = kKind == kGeneral;
  static constexpr int kJ = kKind;  // the index of S's non-zero entry (aligned)
  static constexpr int k = kKind % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;  // rotation plane
};

/// A body's X = [E 0; -E r x, E] as the kernels read it: E whole (column-major) where it rotates
/// (a rotated placement or a general axis), else the turn about e_k given by c = cos q and
/// sk = sign sin q (revolute) or the identity (prismatic).
struct JointFrame {
  const double* E;
  const double* r;
  double c, sk;
  bool rotates;
};

/// The JointFrame of the transform X of joint J (of kind `kind`).
__attribute__((always_inline)) inline JointFrame joint_frame(const JointModel& J, int kind,
                                                             const Transform& X) {
  JointFrame F{X.rotation.data(), X.translation.data(), 1.0, 0.0,
               kind == kGeneral || J.placement_rotates()};
  if (!F.rotates && kind < 3) {
    const int k1 = (kind + 1) % 3, k2 = (kind + 2) % 3;
    F.c = X.rotation(k1, k1), F.sk = X.rotation(k1, k2);
  }
  return F;
}

/// X_i(q) into X: joint_transform()'s to the last bit, written out for an axis-aligned revolute
/// joint with an identity placement (with E_T exactly the identity, rows k1 and k2 of R_J^T E_T
/// are c e_k1 + sk e_k2 and c e_k2 - sk e_k1, exactly).
__attribute__((always_inline)) inline void set_joint_transform(const JointModel& J, int kind,
                                                               const JointSines& js, int i,
                                                               const double* q, Transform& X) {
  if (kind < 3 && !J.placement_rotates()) {
    const int k = kind, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const double c = js.cos[i], sk = J.axis_sign() * js.sin[i];
    X.rotation.setZero();
    X.rotation(k, k) = 1.0;
    X.rotation(k1, k1) = c, X.rotation(k2, k2) = c;
    X.rotation(k1, k2) = sk, X.rotation(k2, k1) = -sk;
    X.translation = J.placement().translation;
  } else {
    X = joint_transform(J, js, i, q);
  }
}

/// y = E x.
template <int kKind>
__attribute__((always_inline)) inline void rotate(const JointFrame& F, const double* x, double* y) {
  using K = JointKind<kKind>;
  if (K::kOther || F.rotates) {
    const double* E = F.E;
    for (int r = 0; r < 3; ++r) y[r] = E[r] * x[0] + E[3 + r] * x[1] + E[6 + r] * x[2];
  } else if (K::kRevolute) {
    y[K::k] = x[K::k];
    y[K::k1] = F.c * x[K::k1] + F.sk * x[K::k2];
    y[K::k2] = F.c * x[K::k2] - F.sk * x[K::k1];
  } else {
    for (int r = 0; r < 3; ++r) y[r] = x[r];
  }
}

/// y = E^T x.
template <int kKind>
__attribute__((always_inline)) inline void rotate_transpose(const JointFrame& F, const double* x,
                                                            double* y) {
  using K = JointKind<kKind>;
  if (K::kOther || F.rotates) {
    const double* E = F.E;
    for (int r = 0; r < 3; ++r)
      y[r] = E[3 * r] * x[0] + E[3 * r + 1] * x[1] + E[3 * r + 2] * x[2];
  } else if (K::kRevolute) {
    y[K::k] = x[K::k];
    y[K::k1] = F.c * x[K::k1] - F.sk * x[K::k2];
    y[K::k2] = F.sk * x[K::k1] + F.c * x[K::k2];
  } else {
    for (int r = 0; r < 3; ++r) y[r] = x[r];
  }
}

/// y = a x b for 3-vectors.
__attribute__((always_inline)) inline void cross3(const double* a, const double* b, double* y) {
  y[0] = a[1] * b[2] - a[2] * b[1];
  y[1] = a[2] * b[0] - a[0] * b[2];
  y[2] = a[0] * b[1] - a[1] * b[0];
}

/// y = X m for a motion m = [w; u]: [E w; E (u - r x w)].
template <int kKind>
__attribute__((always_inline)) inline void transform_motion(const JointFrame& F, const double* m,
                                                            double* y) {
  double rw[3], t[3];
  cross3(F.r, m, rw);
  for (int e = 0; e < 3; ++e) t[e] = m[3 + e] - rw[e];
  rotate<kKind>(F, m, y);
  rotate<kKind>(F, t, y + 3);
}

/// y = X^T f for a force f = [n; l]: [E^T n + r x E^T l; E^T l].
template <int kKind>
__attribute__((always_inline)) inline void transform_force_transpose(const JointFrame& F,
                                                                     const double* f, double* y) {
  double rl[3];
  rotate_transpose<kKind>(F, f + 3, y + 3);
  rotate_transpose<kKind>(F, f, y);
  cross3(F.r, y + 3, rl);
  for (int e = 0; e < 3; ++e) y[e] += rl[e];
}

/// v = X v_parent + S qd.
template <int kKind>
__attribute__((always_inline)) inline void velocity_step(const JointModel& J, const JointFrame& F,
                                                         const double* vp, double qd, double* v) {
  transform_motion<kKind>(F, vp, v);
  if constexpr (JointKind<kKind>::kAligned) {
    v[kKind] += J.axis_sign() * qd;
  } else {
    const Motion S = J.motion_subspace();
    for (int e = 0; e < 3; ++e) v[e] += S.angular[e] * qd, v[3 + e] += S.linear[e] * qd;
  }
}

/// c = v x S qd, the velocity-product acceleration (v: the body's velocity).
template <int kKind>
__attribute__((always_inline)) inline void velocity_product(const JointModel& J, const double* v,
                                                            double qd, double* c) {
  using K = JointKind<kKind>;
  if constexpr (K::kAligned) {
    // S qd = s e_kJ: c = s [w x e_k; u x e_k] (revolute) or s [0; w x e_k] (prismatic), with
    // (x x e_k)_k = 0, (x x e_k)_k1 = x_k2 and (x x e_k)_k2 = -x_k1.
    const double s = J.axis_sign() * qd;
    for (int e = 0; e < 6; ++e) c[e] = 0.0;
    const int o = K::kRevolute ? 0 : 3;
    c[o + K::k1] = v[K::k2] * s, c[o + K::k2] = -(v[K::k1] * s);
    if (K::kRevolute) c[3 + K::k1] = v[3 + K::k2] * s, c[3 + K::k2] = -(v[3 + K::k1] * s);
  } else {
    // v x vJ = [w x wJ; w x uJ + u x wJ].
    const Motion S = J.motion_subspace();
    const double vJ[6] = {S.angular[0] * qd, S.angular[1] * qd, S.angular[2] * qd,
                          S.linear[0] * qd,  S.linear[1] * qd,  S.linear[2] * qd};
    double uw[3];
    cross3(v, vJ, c);
    cross3(v, vJ + 3, c + 3);
    cross3(v + 3, vJ, uw);
    for (int e = 0; e < 3; ++e) c[3 + e] += uw[e];
  }
}

/// a = X a_parent + v x S qd, the acceleration before the joint's own S qdd.
template <int kKind>
__attribute__((always_inline)) inline void bias_acceleration_step(const JointModel& J,
                                                                  const JointFrame& F,
                                                                  const double* ap, const double* v,
                                                                  double qd, double* a) {
  double c[6];
  velocity_product<kKind>(J, v, qd, c);
  transform_motion<kKind>(F, ap, a);
  for (int e = 0; e < 6; ++e) a[e] += c[e];
}

/// a += S qdd.
template <int kKind>
__attribute__((always_inline)) inline void add_joint_acceleration(const JointModel& J, double qdd,
                                                                  double* a) {
  if constexpr (JointKind<kKind>::kAligned) {
    a[kKind] += J.axis_sign() * qdd;
  } else {
    const Motion S = J.motion_subspace();
    for (int e = 0; e < 3; ++e) a[e] += S.angular[e] * qdd, a[3 + e] += S.linear[e] * qdd;
  }
}

/// S . f.
template <int kKind>
__attribute__((always_inline)) inline double joint_torque(const JointModel& J, const double* f) {
  if constexpr (JointKind<kKind>::kAligned) {
    return J.axis_sign() * f[kKind];
  } else {
    const Motion S = J.motion_subspace();
    return S.angular[0] * f[0] + S.angular[1] * f[1] + S.angular[2] * f[2] + S.linear[0] * f[3] +
           S.linear[1] * f[4] + S.linear[2] * f[5];
  }
}

/// Calls call(K) with the compile-time kind K of the run-time kind `kind`.
#define ARDL_JOINT_KIND_DISPATCH(kind, call) \
  switch (kind) {                            \
    case 0: call(0); break;                  \
    case 1: call(1); break;                  \
    case 2: call(2); break;                  \
    case 3: call(3); break;                  \
    case 4: call(4); break;                  \
    case 5: call(5); break;                  \
    default: call(6); break;                 \
  }

/// A motion or force as a 6-array [angular; linear], and back.
template <typename SpatialVector>
inline void to_array6(const SpatialVector& m, double* x) {
  for (int e = 0; e < 3; ++e) x[e] = m.angular[e], x[3 + e] = m.linear[e];
}
template <typename SpatialVector>
inline void from_array6(const double* x, SpatialVector& m) {
  for (int e = 0; e < 3; ++e) m.angular[e] = x[e], m.linear[e] = x[3 + e];
}

}  // namespace ardl::detail
