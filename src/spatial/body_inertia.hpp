// Spatial inertia stored as its 10 parameters [m, h, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] (about the
// frame origin), with the two operations the recursive algorithms need: I v and X^T I X.
#pragma once

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl::detail {

/// Symmetric 3x3 product S w with S given by its entries (xx, xy, yy, xz, yz, zz).
inline Eigen::Vector3d sym_times(const double* s, const Eigen::Vector3d& w) {
  return {s[0] * w.x() + s[1] * w.y() + s[3] * w.z(),  //
          s[1] * w.x() + s[2] * w.y() + s[4] * w.z(),  //
          s[3] * w.x() + s[4] * w.y() + s[5] * w.z()};
}

/// f = I(pi) v = [Ibar w + h x u; m u - h x w] for v = [w; u].
inline Force inertia_times(const double* pi, const Motion& v) {
  const Eigen::Vector3d h(pi[1], pi[2], pi[3]);
  return {sym_times(pi + 4, v.angular) + h.cross(v.linear),
          pi[0] * v.linear - h.cross(v.angular)};
}

/// X^T I X: parameters pi of a body in frame B, expressed in frame A, for X = B_X_A.
/// Rotate into A's axes, then shift the reference point from O_B to O_A (O_B = O_A + r):
/// Ibar_A = E^T Ibar E - r x h' x - h' x r x - m r x r x with h' = E^T h, h_A = h' + m r.
inline void inertia_to_parent(const Transform& X, const double* pi, double* out) {
  const Eigen::Matrix3d& E = X.rotation;
  const Eigen::Vector3d& r = X.translation;
  const double m = pi[0];
  const Eigen::Vector3d h = E.transpose() * Eigen::Vector3d(pi[1], pi[2], pi[3]);
  Eigen::Matrix3d I;
  I << pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9];
  Eigen::Matrix3d Ir = E.transpose() * I * E;
  // -(r x h x + h x r x) = 2 (r.h) 1 - r h^T - h r^T ... written out: (a x)(b x) = b a^T - (a.b) 1.
  const double rh = r.dot(h), rr = r.dot(r);
  Ir += 2.0 * rh * Eigen::Matrix3d::Identity() - r * h.transpose() - h * r.transpose();
  Ir += m * (rr * Eigen::Matrix3d::Identity() - r * r.transpose());
  const Eigen::Vector3d hA = h + m * r;
  out[0] = m;
  out[1] = hA.x();
  out[2] = hA.y();
  out[3] = hA.z();
  out[4] = Ir(0, 0);
  out[5] = Ir(0, 1);
  out[6] = Ir(1, 1);
  out[7] = Ir(0, 2);
  out[8] = Ir(1, 2);
  out[9] = Ir(2, 2);
}

/// out += X^T I X.
inline void add_inertia_to_parent(const Transform& X, const double* pi, double* out) {
  double t[10];
  inertia_to_parent(X, pi, t);
  for (int k = 0; k < 10; ++k) out[k] += t[k];
}

}  // namespace ardl::detail
