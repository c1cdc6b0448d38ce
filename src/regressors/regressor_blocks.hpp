// The per-body blocks the regressors are made of (algorithms.md §1.3): I(pi) x = A(x) pi.
#pragma once

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl::detail {

using Matrix6x10 = Eigen::Matrix<double, 6, 10>;
using Vector10 = Eigen::Matrix<double, 10, 1>;

/// A(x) with I(pi) x = A(x) pi for x = [w; u]:
/// A = [0, -u x, L(w); u, w x, 0] with L(w) pi_I = Ibar w for pi_I = (Ixx, Ixy, Iyy, Ixz, Iyz, Izz).
inline Matrix6x10 inertia_regressor(const Motion& x) {
  const Eigen::Vector3d& w = x.angular;
  const Eigen::Vector3d& u = x.linear;
  Matrix6x10 A;
  A << 0, 0, u.z(), -u.y(), w.x(), w.y(), 0, w.z(), 0, 0,  //
      0, -u.z(), 0, u.x(), 0, w.x(), w.y(), 0, w.z(), 0,   //
      0, u.y(), -u.x(), 0, 0, 0, 0, w.x(), w.y(), w.z(),   //
      u.x(), 0, -w.z(), w.y(), 0, 0, 0, 0, 0, 0,            //
      u.y(), w.z(), 0, -w.x(), 0, 0, 0, 0, 0, 0,            //
      u.z(), -w.y(), w.x(), 0, 0, 0, 0, 0, 0, 0;
  return A;
}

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

/// Adds v x* (each column of A) to K.
inline void add_force_cross(const Motion& v, const Matrix6x10& A, double scale, Matrix6x10& K) {
  for (int c = 0; c < 10; ++c) {
    const Force f = cross(v, Force(A.col(c).head<3>(), A.col(c).tail<3>()));
    K.col(c).head<3>() += scale * f.angular;
    K.col(c).tail<3>() += scale * f.linear;
  }
}

}  // namespace ardl::detail
