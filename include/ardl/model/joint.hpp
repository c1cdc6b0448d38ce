// Joint kinds and per-joint data.
#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>

#include "ardl/spatial/spatial.hpp"

namespace ardl {

/// Joint kinds. Continuous is a revolute joint without position limits (one coordinate, the
/// angle, as for Revolute). Fixed joints exist only while building: the builder merges the child
/// into its parent body and keeps the child's frame as a named frame.
enum class JointType {
  Revolute,    ///< rotation by q (rad) about the axis, with position limits (data, not enforced)
  Continuous,  ///< rotation by q (rad) about the axis, without position limits
  Prismatic,   ///< translation along the axis by q (m)
  Fixed,       ///< no motion: merged into the parent body by ModelBuilder::build()
  /// Free rotation about the joint frame's origin (MJCF ball): q = unit quaternion (x, y, z, w)
  /// of the rotation from the body frame to the joint frame (4 coordinates), velocity = the
  /// body's angular velocity relative to its parent in body coordinates (3). No axis, no limits.
  Spherical,
  /// Six degrees of freedom (URDF floating, MJCF free, Pinocchio's free-flyer): q = position of
  /// the body origin in the joint frame, then the unit quaternion (x, y, z, w) of the rotation
  /// from the body frame to the joint frame (7 coordinates); velocity = the body twist relative
  /// to the parent, in body coordinates, [angular; linear] (6). docs/conventions.md, "Floating
  /// base".
  Floating,
};

/// "revolute", "continuous", "prismatic", "fixed", "spherical", "floating" ("unknown" for a
/// value outside the enum).
const char* to_string(JointType type);

/// True for the joint kinds that turn about their axis (Revolute, Continuous).
inline bool is_rotational(JointType type) {
  return type == JointType::Revolute || type == JointType::Continuous;
}

/// True for the joint kinds with one coordinate and one velocity (Revolute, Continuous,
/// Prismatic): the kinds every algorithm accepts. Spherical and Floating joints have several.
inline bool is_single_dof(JointType type) {
  return type == JointType::Revolute || type == JointType::Continuous ||
         type == JointType::Prismatic;
}

/// Limits of one joint in its coordinate (rad or m); infinite where the model gives none.
struct JointLimits {
  ///@{
  /// Position window [lower, upper]; +-infinity for continuous joints (ModelBuilder::build()
  /// sets them) and where none is given. lower = upper (an exporter's placeholder) reads as no
  /// limits where base parameters and excitation trajectories sample states.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  ///@}
  double velocity = std::numeric_limits<double>::infinity();  ///< |qd| bound; +infinity when none
  double effort = std::numeric_limits<double>::infinity();    ///< |tau| bound; +infinity when none
};

/// Joint friction and rotor inertia as the model file gives them (URDF `<dynamics>`, MJCF
/// damping, frictionloss and armature). The rigid-body algorithms ignore these (M is the bodies'
/// alone); the friction and armature columns of a ParameterLayout and simulators use them.
struct JointDynamics {
  double damping = 0.0;   ///< viscous, N m s / rad (N s / m)
  double friction = 0.0;  ///< Coulomb, N m (N)
  double armature = 0.0;  ///< rotor inertia reflected to the joint, kg m^2 (kg); URDF has none
};

}  // namespace ardl
