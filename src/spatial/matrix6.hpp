// 6x6 spatial matrices (articulated inertias, Coriolis composites) and their congruence X^T A X.
#pragma once

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl::detail {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

inline Force times(const Matrix6d& A, const Motion& m) {
  return {A.topLeftCorner<3, 3>() * m.angular + A.topRightCorner<3, 3>() * m.linear,
          A.bottomLeftCorner<3, 3>() * m.angular + A.bottomRightCorner<3, 3>() * m.linear};
}

inline Eigen::Matrix3d rotate_block(const Eigen::Matrix3d& E, const Eigen::Matrix3d& A) {
  // E^T A E with explicit temporaries: the nested product expression compiles to a slow loop.
  Eigen::Matrix3d t;
  t.noalias() = A.lazyProduct(E);
  Eigen::Matrix3d r;
  r.noalias() = E.transpose().lazyProduct(t);
  return r;
}

/// out += X^T A X for a symmetric A (articulated inertias): three rotated blocks, mirrored.
inline void add_symmetric_congruence(const Transform& X, const Matrix6d& A, Matrix6d& out) {
  const Eigen::Matrix3d& E = X.rotation;
  const Eigen::Matrix3d rx = skew(X.translation);
  const Eigen::Matrix3d A11 = rotate_block(E, A.topLeftCorner<3, 3>());
  const Eigen::Matrix3d A12 = rotate_block(E, A.topRightCorner<3, 3>());
  const Eigen::Matrix3d A22 = rotate_block(E, A.bottomRightCorner<3, 3>());
  Eigen::Matrix3d P11 = A11, P12 = A12;
  P11.noalias() += rx.lazyProduct(A12.transpose());
  P12.noalias() += rx.lazyProduct(A22);
  P11.noalias() -= P12.lazyProduct(rx);
  out.topLeftCorner<3, 3>() += P11;
  out.topRightCorner<3, 3>() += P12;
  out.bottomLeftCorner<3, 3>() += P12.transpose();
  out.bottomRightCorner<3, 3>() += A22;
}

/// B(I, v) = ((v x*) I - I (v x) + (I v) bar x*) / 2 (docs/algorithms.md §3.2) written out: for a rigid
/// body its right half is zero, B = [top, 0; bottom, 0] with
///   top = (w x Ibar - Ibar w x - u x h x - h x u x - n x) / 2,  bottom = -(f x),  (n; f) = I v,
/// and the composite X^T B X keeps that shape (coriolis_block_to_parent).
inline void coriolis_block(const double* pi, const Motion& v, Eigen::Matrix3d& top,
                           Eigen::Matrix3d& bottom) {
  Eigen::Matrix3d Ibar;
  Ibar << pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9];
  const Eigen::Vector3d h(pi[1], pi[2], pi[3]);
  const Eigen::Vector3d n = Ibar * v.angular + h.cross(v.linear);
  const Eigen::Vector3d f = pi[0] * v.linear - h.cross(v.angular);
  const Eigen::Matrix3d wx = skew(v.angular), ux = skew(v.linear), hx = skew(h);
  top = 0.5 * (wx * Ibar - Ibar * wx - ux * hx - hx * ux - skew(n));
  bottom = -skew(f);
}

/// (top, bottom)_parent += X^T [top, 0; bottom, 0] X = [E^T top E + r x E^T bottom E, 0; E^T bottom E, 0].
inline void add_coriolis_block_to_parent(const Transform& X, const Eigen::Matrix3d& top,
                                         const Eigen::Matrix3d& bottom, Eigen::Matrix3d& top_p,
                                         Eigen::Matrix3d& bottom_p) {
  const Eigen::Matrix3d b = rotate_block(X.rotation, bottom);
  top_p += rotate_block(X.rotation, top);
  top_p.noalias() += skew(X.translation).lazyProduct(b);
  bottom_p += b;
}

}  // namespace ardl::detail
