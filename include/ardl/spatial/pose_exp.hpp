// Rigid motions as twists: the exponential and logarithm of SE(3) and the right Jacobian of the
// exponential with its inverse. A twist xi = (w, v) (Motion's order: angular, then linear) held
// constant in a moving frame for unit time takes the frame from T to T exp(xi): the operation that
// integrates a free-flying body's pose with its body-frame velocity, and whose logarithm is the
// pose error log(T^-1 T_d) of a task-space controller. Conventions: docs/conventions.md,
// "Rotations".
#pragma once

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl {

/// exp(xi) for the twist xi = (w, v): the pose (rotation_exp(w), J_l(w) v), J_l(w) = J_r(-w) the
/// left Jacobian of SO(3). Exact to rounding at every angle, w = 0 included. Throws
/// NonFiniteError for a NaN or infinite entry.
Pose pose_exp(const Motion& xi);

/// log(T): the twist xi = (w, v) with |w| <= pi and pose_exp(xi) = T. Throws NonFiniteError for a
/// NaN or infinite entry and InvalidArgumentError when T's rotation is not a rotation matrix (as
/// rotation_log()).
Motion pose_log(const Pose& T);

/// The right Jacobian J_r(xi) (6 x 6, rows and columns in Motion's order: angular, then linear):
/// exp(xi + dxi) = exp(xi) exp(J_r(xi) dxi) to first order. Block form [J_r(w) 0; Q J_r(w)] with
/// J_r(w) the right Jacobian of SO(3) and Q the coupling of the linear part. Throws as pose_exp().
Eigen::Matrix<double, 6, 6> pose_right_jacobian(const Motion& xi);

/// J_r(xi)^-1 = [J_r(w)^-1 0; -J_r(w)^-1 Q J_r(w)^-1 J_r(w)^-1]: the derivative of
/// log(exp(xi) exp(d)) with respect to d at d = 0. Defined for |w| < 2 pi. Throws NonFiniteError
/// for a non-finite entry and InvalidArgumentError for |w| >= 2 pi.
Eigen::Matrix<double, 6, 6> pose_right_jacobian_inverse(const Motion& xi);

}  // namespace ardl
