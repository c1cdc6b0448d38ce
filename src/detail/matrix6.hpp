// 6x6 spatial matrices (articulated inertias, Coriolis composites) and their congruence X^T A X.
#pragma once

#include "ardl/spatial/spatial.hpp"
#include "scratch.hpp"

namespace ardl::detail {

inline Eigen::Matrix<double, 6, 1> as_vector(const Motion& m) { return m.vector(); }

inline Force times(const Matrix6d& A, const Motion& m) {
  return {A.topLeftCorner<3, 3>() * m.angular + A.topRightCorner<3, 3>() * m.linear,
          A.bottomLeftCorner<3, 3>() * m.angular + A.bottomRightCorner<3, 3>() * m.linear};
}

/// A^T m (the result of A^T acting on a motion is paired with motions like a force).
inline Force transpose_times(const Matrix6d& A, const Motion& m) {
  return {A.topLeftCorner<3, 3>().transpose() * m.angular +
              A.bottomLeftCorner<3, 3>().transpose() * m.linear,
          A.topRightCorner<3, 3>().transpose() * m.angular +
              A.bottomRightCorner<3, 3>().transpose() * m.linear};
}

inline Eigen::Matrix3d rotate_block(const Eigen::Matrix3d& E, const Eigen::Matrix3d& A) {
  // E^T A E with explicit temporaries: the nested product expression compiles to a slow loop.
  Eigen::Matrix3d t;
  t.noalias() = A.lazyProduct(E);
  Eigen::Matrix3d r;
  r.noalias() = E.transpose().lazyProduct(t);
  return r;
}

/// out += X^T A X for X = (E, r). With X = diag(E, E) [1 0; -r x 1], rotate the blocks
/// (Ar = E^T A_ab E), then P = T^T Ar T = [P11 - P12 r x, P12; P21 - P22 r x, P22] where
/// P1b = Ar1b + r x Ar2b, P2b = Ar2b.
inline void add_congruence(const Transform& X, const Matrix6d& A, Matrix6d& out) {
  const Eigen::Matrix3d& E = X.rotation;
  const Eigen::Matrix3d rx = skew(X.translation);
  const Eigen::Matrix3d A11 = rotate_block(E, A.topLeftCorner<3, 3>());
  const Eigen::Matrix3d A12 = rotate_block(E, A.topRightCorner<3, 3>());
  const Eigen::Matrix3d A21 = rotate_block(E, A.bottomLeftCorner<3, 3>());
  const Eigen::Matrix3d A22 = rotate_block(E, A.bottomRightCorner<3, 3>());
  Eigen::Matrix3d P11 = A11, P12 = A12;
  P11.noalias() += rx.lazyProduct(A21);
  P12.noalias() += rx.lazyProduct(A22);
  out.topLeftCorner<3, 3>() += P11;
  out.topLeftCorner<3, 3>().noalias() -= P12.lazyProduct(rx);
  out.topRightCorner<3, 3>() += P12;
  out.bottomLeftCorner<3, 3>() += A21;
  out.bottomLeftCorner<3, 3>().noalias() -= A22.lazyProduct(rx);
  out.bottomRightCorner<3, 3>() += A22;
}

/// (f bar x*): the matrix with (f bar x*) v = v x* f.
inline Matrix6d bar_cross_force(const Force& f) {
  Matrix6d B;
  const Eigen::Matrix3d nx = skew(f.angular), fx = skew(f.linear);
  B << -nx, -fx, -fx, Eigen::Matrix3d::Zero();
  return B;
}

inline Matrix6d cross_motion_matrix(const Motion& v) {
  Matrix6d X;
  const Eigen::Matrix3d wx = skew(v.angular), vx = skew(v.linear);
  X << wx, Eigen::Matrix3d::Zero(), vx, wx;
  return X;
}

inline Matrix6d cross_force_matrix(const Motion& v) { return -cross_motion_matrix(v).transpose(); }

}  // namespace ardl::detail
