// Rotations as rotation vectors: the exponential and logarithm of SO(3) (rotation matrices and
// unit quaternions) and the right Jacobian of the exponential with its inverse. These are the
// operations that integrate and difference orientations (a spherical or free-flyer joint's unit
// quaternion) and that an orientation error in a task-space controller needs.
//
// A rotation vector w = theta a (unit axis a, angle theta = |w|) stands for the rotation by theta
// about a; exp and log are inverse for theta < pi. Conventions: docs/conventions.md, "Rotations".
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ardl {

/// exp([w]x): the rotation matrix of the rotation vector w (Rodrigues' formula, exact to rounding
/// at every angle, w = 0 included). Throws NonFiniteError for a NaN or infinite entry.
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w);

/// The unit quaternion of the rotation vector w: (cos(theta / 2), sin(theta / 2) a). Throws as
/// rotation_exp().
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& w);

/// log(R): the rotation vector w with |w| <= pi and rotation_exp(w) = R. At |w| = pi the axis's
/// sign is not determined by R; either sign is returned. Throws NonFiniteError for a NaN or
/// infinite entry and InvalidArgumentError when R is not a rotation (|R^T R - 1| > 1e-9 in any
/// entry, or det R < 0).
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

/// log(q) of a unit quaternion: the rotation vector w with |w| <= pi and quaternion_exp(w) = q or
/// -q (q and -q are the same rotation and have the same logarithm). Throws NonFiniteError for a
/// NaN or infinite coefficient and InvalidArgumentError when | |q| - 1 | > 1e-9 (normalise a
/// quaternion that has drifted, e.g. with Eigen's normalized(), before taking its logarithm).
Eigen::Vector3d quaternion_log(const Eigen::Quaterniond& q);

/// The right Jacobian J_r(w) of the exponential: exp(w + dw) = exp(w) exp(J_r(w) dw) to first
/// order in dw, J_r = 1 - (1 - cos theta) / theta^2 [w]x + (theta - sin theta) / theta^3 [w]x^2.
/// It maps the change of a rotation vector to the body-frame angular displacement. Throws as
/// rotation_exp().
Eigen::Matrix3d rotation_right_jacobian(const Eigen::Vector3d& w);

/// J_r(w)^-1 = 1 + [w]x / 2 + (1 / theta^2 - cot(theta / 2) / (2 theta)) [w]x^2: the derivative of
/// log(exp(w) exp(d)) with respect to the body-frame displacement d at d = 0. Defined for
/// |w| < 2 pi (logarithms have |w| <= pi). Throws NonFiniteError for a non-finite entry and
/// InvalidArgumentError for |w| >= 2 pi.
Eigen::Matrix3d rotation_right_jacobian_inverse(const Eigen::Vector3d& w);

}  // namespace ardl
