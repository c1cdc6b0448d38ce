// Forward kinematics: poses and velocities of bodies and frames.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/algorithms/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl {

/// Coordinates in which a frame's velocity or Jacobian is expressed.
enum class ReferenceFrame {
  Local,              ///< the frame's own axes, about the frame origin ("body" Jacobian)
  LocalWorldAligned,  ///< base (world) axes, about the frame origin (linear part = d/dt of its position)
};

/// Pose of every body in the base frame (ws.body_poses). O(n).
/// @throws DimensionError, NonFiniteError
const std::vector<Pose>& forward_kinematics(const Model& model, Workspace& ws,
                                            const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of a frame (Model::frames(), also every link) in the base frame. O(depth).
Pose frame_pose(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                int frame);

/// Spatial velocity of every body in its own coordinates (ws.body_velocities): v_i = X_i v_p + S_i qd_i.
const std::vector<Motion>& body_velocities(const Model& model, Workspace& ws,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Spatial velocity [angular; linear] of a frame, in the given coordinates; the linear part is
/// the velocity of the frame origin.
Motion frame_velocity(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                      ReferenceFrame reference = ReferenceFrame::Local);

}  // namespace ardl
