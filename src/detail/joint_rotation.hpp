// The rotation of a revolute joint composed onto its parent's: R = G R_J(q), in the scalar form
// the base-frame passes (regressor blocks, inverse-dynamics derivatives) share.
#pragma once

#include <Eigen/Core>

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

}  // namespace ardl::detail
