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

using Matrix3x10 = Eigen::Matrix<double, 3, 10>;

/// L(w) (3 x 6) with L(w) (Ixx, Ixy, Iyy, Ixz, Iyz, Izz) = Ibar w.
inline Eigen::Matrix<double, 3, 6> inertia_rate_matrix(const Eigen::Vector3d& w) {
  Eigen::Matrix<double, 3, 6> L;
  L << w.x(), w.y(), 0, w.z(), 0, 0,  //
      0, w.x(), w.y(), 0, w.z(), 0,   //
      0, 0, 0, w.x(), w.y(), w.z();
  return L;
}

/// The force block K of a body as its top (moment) and bottom (force) rows, written out from
/// A(x) = [0, -[u]x, L(w); u, [w]x, 0] (so that I(pi) x = A(x) pi) and
/// B(x, y) = x x* A(y) = [u x u', [u]x[w']x - [w]x[u']x, [w]x L(w'); w x u', [w]x[w']x, 0]
/// for x = (w, u), y = (w', u'):
///   standard   K = A(a) + B(v, v)
///   Slotine-Li K = A(alpha - v x w / 2) + (B(v, w) + B(w, v)) / 2.
struct ForceBlock {
  Matrix3x10 top = Matrix3x10::Zero(), bottom = Matrix3x10::Zero();

  void add_A(const Motion& x) {
    top.block<3, 3>(0, 1) -= skew(x.linear);
    top.block<3, 6>(0, 4) += inertia_rate_matrix(x.angular);
    bottom.col(0) += x.linear;
    bottom.block<3, 3>(0, 1) += skew(x.angular);
  }
  void add_B(const Motion& x, const Motion& y, double scale) {
    const Eigen::Matrix3d wx = skew(x.angular);
    top.col(0) += scale * x.linear.cross(y.linear);
    top.block<3, 3>(0, 1) += scale * (skew(x.linear) * skew(y.angular) - wx * skew(y.linear));
    top.block<3, 6>(0, 4) += scale * (wx * inertia_rate_matrix(y.angular));
    bottom.col(0) += scale * x.angular.cross(y.linear);
    bottom.block<3, 3>(0, 1) += scale * (wx * skew(y.angular));
  }
};

}  // namespace ardl::detail
