// A body's pose in base coordinates from its parent's, in the scalar form the base-frame passes
// (regressor blocks, inverse-dynamics derivatives) share: R = R_parent E_T^T R_J(q).
#pragma once

#include <Eigen/Core>

#include "ardl/model/joint_model.hpp"

namespace ardl::detail {

/// R = G R_J(q) and the joint axis z = G a in base coordinates for a = sign e_k (kAxis = k): only
/// two columns of G turn. A product with an exact rotation, so rounding does not grow along a
/// long chain (the shortcut G [a]x = [G a]x G holds only for an exactly orthogonal G, and its
/// error grew geometrically).
template <int kAxis>
__attribute__((always_inline)) inline void turn_about_axis(const double (&G)[3][3], double c,
                                                           double s, double sign,
                                                           double (&R)[3][3], double* z) {
  constexpr int k1 = (kAxis + 1) % 3, k2 = (kAxis + 2) % 3;
  const double sk = sign * s;  // rotation by q about -e_k is rotation by -q about e_k
  for (int r = 0; r < 3; ++r) {
    z[r] = sign * G[r][kAxis];
    R[r][kAxis] = G[r][kAxis];
    R[r][k1] = c * G[r][k1] + sk * G[r][k2];
    R[r][k2] = c * G[r][k2] - sk * G[r][k1];
  }
}

/// R = G R_J(q) for a general unit axis a: R_J = c 1 + s [a]x + (1 - c) a a^T (Rodrigues).
__attribute__((always_inline)) inline void turn_about(const Eigen::Vector3d& a,
                                                      const double (&G)[3][3], double c, double s,
                                                      double (&R)[3][3]) {
  const double t = 1.0 - c;
  const double RJ[3][3] = {
      {c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y()},
      {t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x()},
      {t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z()}};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      R[r][col] = G[r][0] * RJ[0][col] + G[r][1] * RJ[1][col] + G[r][2] * RJ[2][col];
}

/// Body pose and joint axis in base coordinates from the parent's pose (Rp: body -> base, pp:
/// origin): p = pp + Rp r_T (+ q z for a prismatic joint), R = G R_J(q) with G = Rp E_T^T, and z
/// the joint axis in base coordinates. c, s: cos and sin of q (read for rotational joints only).
/// Every index is a compile-time constant (the axis by a switch), so that along a chain the
/// state can stay in registers.
__attribute__((always_inline)) inline void compose_joint_pose(const JointModel& J,
                                                              const double (&Rp)[3][3],
                                                              const double* pp, double q, double c,
                                                              double s, double (&R)[3][3],
                                                              double* p, double* z) {
  const Transform& XT = J.placement();
  double G[3][3];
  for (int r = 0; r < 3; ++r) {
    p[r] = pp[r] + Rp[r][0] * XT.translation[0] + Rp[r][1] * XT.translation[1] +
           Rp[r][2] * XT.translation[2];
    for (int col = 0; col < 3; ++col)
      G[r][col] = J.placement_rotates() ? Rp[r][0] * XT.rotation(col, 0) +
                                              Rp[r][1] * XT.rotation(col, 1) +
                                              Rp[r][2] * XT.rotation(col, 2)
                                        : Rp[r][col];  // URDF joints usually have rpy = 0
  }
  const bool revolute = J.rotational();
  switch (revolute ? static_cast<int>(J.alignment()) : -1) {
    case 0: turn_about_axis<0>(G, c, s, J.axis_sign(), R, z); break;
    case 1: turn_about_axis<1>(G, c, s, J.axis_sign(), R, z); break;
    case 2: turn_about_axis<2>(G, c, s, J.axis_sign(), R, z); break;
    default: {
      const Eigen::Vector3d& a = J.axis();
      for (int r = 0; r < 3; ++r) z[r] = G[r][0] * a[0] + G[r][1] * a[1] + G[r][2] * a[2];
      if (revolute) {
        turn_about(a, G, c, s, R);
      } else {
        for (int r = 0; r < 3; ++r)
          for (int col = 0; col < 3; ++col) R[r][col] = G[r][col];
        for (int k = 0; k < 3; ++k) p[k] += q * z[k];
      }
    }
  }
}

}  // namespace ardl::detail
