// SO(3)'s exponential, logarithm and right Jacobian (include/ardl/spatial/rotation.hpp). The
// coefficients that are 0/0 at theta = 0 are in rotation_coefficients.hpp; the one only the
// inverse Jacobian needs is here.
#include "ardl/spatial/rotation.hpp"

#include <cmath>
#include <sstream>

#include "../model/check_inputs.hpp"
#include "rotation_coefficients.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/spatial/spatial.hpp"

namespace ardl {

namespace {

/// log of the unit quaternion (w, v), |w| <= pi: the sign that puts w >= 0 (the shorter way).
Eigen::Vector3d unit_quaternion_log(double w, Eigen::Vector3d v) {
  if (w < 0.0) w = -w, v = -v;
  const double s = v.norm();
  // theta / s with theta = 2 atan2(s, w); s -> 0 (then w -> 1): 2 / w (1 - s^2 / (3 w^2)).
  const double factor = s < 1e-8 ? 2.0 / w * (1.0 - s * s / (3.0 * w * w)) : 2.0 * std::atan2(s, w) / s;
  return factor * v;
}

}  // namespace

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w) {
  detail::check_finite("rotation_exp", "w", w);
  const double theta = w.norm();
  const Eigen::Matrix3d K = skew(w);
  return Eigen::Matrix3d::Identity() + detail::sinc(theta) * K + detail::one_minus_cos_over_square(theta) * K * K;
}

Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& w) {
  detail::check_finite("quaternion_exp", "w", w);
  const double theta = w.norm();
  // sin(theta / 2) / theta = sinc(theta / 2) / 2.
  const Eigen::Vector3d v = 0.5 * detail::sinc(0.5 * theta) * w;
  return Eigen::Quaterniond(std::cos(0.5 * theta), v.x(), v.y(), v.z());
}

Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q) {
  detail::check_finite("quaternion_log", "q.coeffs()", q.coeffs());
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= 1e-9)) {
    std::ostringstream s;
    s.precision(17);
    s << "quaternion_log(): |q| is " << norm << ", expected a unit quaternion (| |q| - 1 | <= 1e-9)";
    throw InvalidArgumentError(s.str());
  }
  return unit_quaternion_log(q.w(), q.vec());
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  detail::check_finite("rotation_log", "R", R);
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = R.determinant();
  if (!(off <= 1e-9) || !(det > 0.0)) {
    std::ostringstream s;
    s << "rotation_log(): R is not a rotation matrix (max |R^T R - 1| = " << off
      << ", det R = " << det << "; expected <= 1e-9 and > 0)";
    throw InvalidArgumentError(s.str());
  }
  // Eigen's conversion picks the largest of the quaternion's four components to divide by
  // (Shepperd's method), which stays accurate at every angle, pi included.
  const Eigen::Quaterniond q = Eigen::Quaterniond(R).normalized();
  return unit_quaternion_log(q.w(), q.vec());
}

Eigen::Matrix3d rotation_right_jacobian(const Eigen::Vector3d& w) {
  detail::check_finite("rotation_right_jacobian", "w", w);
  const double theta = w.norm();
  const Eigen::Matrix3d K = skew(w);
  return Eigen::Matrix3d::Identity() - detail::one_minus_cos_over_square(theta) * K +
         detail::theta_minus_sin_over_cube(theta) * K * K;
}

Eigen::Matrix3d rotation_right_jacobian_inverse(const Eigen::Vector3d& w) {
  detail::check_finite("rotation_right_jacobian_inverse", "w", w);
  const double theta = w.norm(), t2 = theta * theta;
  if (!(theta < 2.0 * M_PI))
    detail::throw_invalid_value("rotation_right_jacobian_inverse", "|w|", theta,
                                "below 2 pi (J_r is singular there)");
  // 1 / theta^2 - cot(theta / 2) / (2 theta); cot(theta / 2) = cos / sin keeps theta = pi finite.
  const double d = theta < 1e-2 ? 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
                                : 1.0 / t2 - std::cos(0.5 * theta) / (2.0 * theta * std::sin(0.5 * theta));
  const Eigen::Matrix3d K = skew(w);
  return Eigen::Matrix3d::Identity() + 0.5 * K + d * K * K;
}

}  // namespace ardl
