// SE(3)'s exponential, logarithm and right Jacobian (include/ardl/spatial/pose_exp.hpp), on the
// SO(3) functions of rotation.cpp. The coupling block Q of the Jacobian follows Barfoot, "State
// Estimation for Robotics" (2017), eq. 7.86 (there for the left Jacobian, linear part first);
// its coefficients switch to Taylor series where the closed forms lose digits near theta = 0.
#include "ardl/spatial/pose_exp.hpp"

#include <cmath>

#include "../model/check_inputs.hpp"
#include "ardl/spatial/rotation.hpp"
#include "rotation_coefficients.hpp"

namespace ardl {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

void check_twist(const char* fn, const Motion& xi) {
  detail::check_finite(fn, "xi.angular", xi.angular);
  detail::check_finite(fn, "xi.linear", xi.linear);
}

/// Q_l(rho, phi) of the left Jacobian [J_l(phi) 0; Q_l J_l(phi)] (angular first). a1, a2 and a3
/// multiply terms of first, second and third order in theta = |phi|: each series below its
/// threshold leaves out less than 1e-15 |rho| of Q, and above it the closed form's rounding,
/// about 1e-16 / theta^2, 1e-16 / theta^4 and 1e-16 / theta^4 in a1, a2, a3, stays below that too.
Eigen::Matrix3d left_coupling(const Eigen::Vector3d& rho, const Eigen::Vector3d& phi) {
  const double theta = phi.norm(), t2 = theta * theta, t4 = t2 * t2;
  const double a1 = detail::theta_minus_sin_over_cube(theta);
  // (theta^2 / 2 + cos theta - 1) / theta^4 = 2 (x - sin x)(x + sin x) / theta^4, x = theta / 2
  double a2;
  if (theta < 1e-2) {
    a2 = 1.0 / 24.0 - t2 / 720.0 + t4 / 40320.0;
  } else {
    const double x = 0.5 * theta;
    a2 = 2.0 * (x - std::sin(x)) * (x + std::sin(x)) / t4;
  }
  // (2 theta - 3 sin theta + theta cos theta) / (2 theta^5)
  const double a3 = theta < 0.5 ? 1.0 / 120.0 - t2 / 2520.0 + t4 / 120960.0 - t4 * t2 / 9979200.0 +
                                      t4 * t4 / 1245404160.0 - t4 * t4 * t2 / 217945728000.0
                                : (2.0 * theta - 3.0 * std::sin(theta) + theta * std::cos(theta)) /
                                      (2.0 * t4 * theta);
  const Eigen::Matrix3d P = skew(phi), R = skew(rho);
  const Eigen::Matrix3d PR = P * R, RP = R * P, PRP = PR * P;
  return 0.5 * R + a1 * (PR + RP + PRP) + a2 * (P * PR + RP * P - 3.0 * PRP) +
         a3 * (PRP * P + P * PRP);
}

/// [A 0; C A] (angular rows and columns first).
Matrix6d lower_block_triangular(const Eigen::Matrix3d& A, const Eigen::Matrix3d& C) {
  Matrix6d out = Matrix6d::Zero();
  out.topLeftCorner<3, 3>() = A;
  out.bottomRightCorner<3, 3>() = A;
  out.bottomLeftCorner<3, 3>() = C;
  return out;
}

}  // namespace

Pose pose_exp(const Motion& xi) {
  check_twist("pose_exp", xi);
  // J_l(w) = J_r(-w).
  return {rotation_exp(xi.angular), rotation_right_jacobian(-xi.angular) * xi.linear};
}

Motion pose_log(const Pose& T) {
  detail::check_finite("pose_log", "T.translation", T.translation);
  const Eigen::Vector3d w = rotation_log(T.rotation);
  return {w, rotation_right_jacobian_inverse(-w) * T.translation};
}

Eigen::Matrix<double, 6, 6> pose_right_jacobian(const Motion& xi) {
  check_twist("pose_right_jacobian", xi);
  // J_r(xi) = J_l(-xi).
  return lower_block_triangular(rotation_right_jacobian(xi.angular), left_coupling(-xi.linear, -xi.angular));
}

Eigen::Matrix<double, 6, 6> pose_right_jacobian_inverse(const Motion& xi) {
  check_twist("pose_right_jacobian_inverse", xi);
  const Eigen::Matrix3d J_inverse = rotation_right_jacobian_inverse(xi.angular);
  return lower_block_triangular(J_inverse, -J_inverse * left_coupling(-xi.linear, -xi.angular) * J_inverse);
}

}  // namespace ardl
