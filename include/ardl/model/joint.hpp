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
enum class JointType { Revolute, Continuous, Prismatic, Fixed };

/// "revolute", "continuous", "prismatic", "fixed".
const char* to_string(JointType type);

/// True for the joint kinds that turn about their axis.
inline bool is_rotational(JointType type) {
  return type == JointType::Revolute || type == JointType::Continuous;
}

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();  ///< |qd| bound
  double effort = std::numeric_limits<double>::infinity();    ///< |tau| bound
};

/// Joint friction as the model file gives it (URDF <dynamics>, MJCF damping/frictionloss).
/// The rigid-body algorithms ignore these; friction regressors and simulators use them.
struct JointDynamics {
  double damping = 0.0;   ///< viscous, N m s / rad (N s / m)
  double friction = 0.0;  ///< Coulomb, N m (N)
};

}  // namespace ardl
