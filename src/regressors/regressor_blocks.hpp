// The per-body block A(x) of the regressors (docs/algorithms.md §1.3), I(pi) x = A(x) pi, as the
// transposed product that the O(n) Y^T s products use.
#pragma once

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl::detail {

using Vector10 = Eigen::Matrix<double, 10, 1>;

/// A(x) with I(pi) x = A(x) pi for x = [w; u] is
/// A = [0, -u x, L(w); u, w x, 0] with L(w) pi_I = Ibar w for pi_I = (Ixx, Ixy, Iyy, Ixz, Iyz, Izz).
/// A(x)^T y for a force-like y = [y1; y2]: [u.y2, u x y1 - w x y2, L(w)^T y1].
inline Vector10 inertia_regressor_transpose_times(const Motion& x, const Force& y) {
  const Eigen::Vector3d& w = x.angular;
  const Eigen::Vector3d& u = x.linear;
  const Eigen::Vector3d& y1 = y.angular;
  const Eigen::Vector3d h = u.cross(y1) - w.cross(y.linear);
  Vector10 r;
  r << u.dot(y.linear), h, w.x() * y1.x(), w.y() * y1.x() + w.x() * y1.y(), w.y() * y1.y(),
      w.z() * y1.x() + w.x() * y1.z(), w.z() * y1.y() + w.y() * y1.z(), w.z() * y1.z();
  return r;
}

}  // namespace ardl::detail
