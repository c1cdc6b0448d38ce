// Forward kinematics: poses and velocities of bodies and frames.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl {

/// Coordinates in which a frame's velocity or Jacobian is expressed.
enum class ReferenceFrame {
  Local,              ///< the frame's own axes, about the frame origin ("body" Jacobian)
  /// base (world) axes, about the frame origin (linear part = d/dt of its position)
  LocalWorldAligned,
};

/// Pose of every body in the base frame (ws.body_poses(), nb poses). O(n), no allocation.
/// Shapes: q: model.nq().
/// @throws DimensionError (q, or ws made for a model of another shape), NonFiniteError (q,
///         unless ws.set_check_finite(false))
const std::vector<Pose>& forward_kinematics(const Model& model, Workspace& ws,
                                            const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose of a frame (Model::frames(), also every link) in the base frame. O(n) (the poses of all
/// bodies are computed), no allocation; no workspace result member is written.
/// Shapes: q: model.nq(); frame: an index into model.frames().
/// @throws DimensionError (q, or ws made for a model of another shape), NonFiniteError (q,
///         unless ws.set_check_finite(false)), InvalidArgumentError (frame outside
///         [0, model.frames().size())).
Pose frame_pose(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                int frame);

/// Spatial velocity of every body in its own coordinates (ws.body_velocities(), nb motions):
/// v_i = X_i v_p + S_i qd_i. O(n), no allocation.
/// Shapes: q: model.nq(); qd: model.nv().
/// @throws DimensionError (q, qd, or ws made for a model of another shape), NonFiniteError (q,
///         qd, unless ws.set_check_finite(false))
const std::vector<Motion>& body_velocities(const Model& model, Workspace& ws,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Spatial velocity [angular; linear] of a frame, in the given coordinates; the linear part is
/// the velocity of the frame origin. Equals frame_jacobian(q, frame, reference) qd; zero for a
/// frame fixed to the base. O(n), no allocation; no workspace result member is written.
/// Shapes: q: model.nq(); qd: model.nv(); frame: an index into model.frames().
/// @throws DimensionError (q, qd, or ws made for a model of another shape), NonFiniteError (q,
///         qd, unless ws.set_check_finite(false)), InvalidArgumentError (frame outside
///         [0, model.frames().size())).
Motion frame_velocity(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                      ReferenceFrame reference = ReferenceFrame::Local);

}  // namespace ardl
