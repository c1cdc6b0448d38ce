// The coefficients of SO(3)'s exponential and of its Jacobians that are 0/0 at theta = 0, each
// switching to its Taylor series below a threshold. Internal: rotation.cpp and pose_exp.cpp.
#pragma once

#include <cmath>

namespace ardl::detail {

/// sin theta / theta.
inline double sinc(double theta) { return theta < 1e-4 ? 1.0 - theta * theta / 6.0 : std::sin(theta) / theta; }

/// (1 - cos theta) / theta^2, written 2 sin^2(theta / 2) / theta^2 (no cancellation near 0).
inline double one_minus_cos_over_square(double theta) {
  if (theta < 1e-4) return 0.5 - theta * theta / 24.0;
  const double h = std::sin(0.5 * theta) / theta;
  return 2.0 * h * h;
}

/// (theta - sin theta) / theta^3. The closed form rounds to about 1e-16 / theta^2; SE(3)'s
/// coupling block multiplies this coefficient by terms of first order in theta, so below 0.2 the
/// series (to theta^8, first omitted term under 1e-17) takes over.
inline double theta_minus_sin_over_cube(double theta) {
  const double t2 = theta * theta, t4 = t2 * t2;
  if (theta < 0.2) return 1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0 - t4 * t2 / 362880.0 + t4 * t4 / 39916800.0;
  return (theta - std::sin(theta)) / (t2 * theta);
}

}  // namespace ardl::detail
