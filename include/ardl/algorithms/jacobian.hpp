// Frame Jacobians and their time derivatives.
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/kinematics.hpp"

namespace ardl {

///@{
/// J (6 x nv, rows [angular; linear]) with frame_velocity(q, qd, frame, reference) = J qd.
/// Columns of joints that do not move the frame are zero (all of them for a frame fixed to the
/// base). O(n): the poses of all bodies, then one column per joint between the frame and the
/// base (O(depth)); no allocation. frame_jacobian returns ws.jacobian(); frame_jacobian_into
/// writes J (6 x nv) instead.
///
/// Shapes: q: model.nq(); frame: an index into model.frames().
/// @throws DimensionError (q or J of the wrong size, ws made for a model of another shape),
///         NonFiniteError (q, unless ws.set_check_finite(false)), InvalidArgumentError (frame
///         outside [0, model.frames().size())).
const Eigen::MatrixXd& frame_jacobian(const Model& model, Workspace& ws,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                      ReferenceFrame reference = ReferenceFrame::Local);
void frame_jacobian_into(const Model& model, Workspace& ws,
                         const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                         ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> J);
///@}

///@{
/// dJ/dt along (q, qd) for the same frame and coordinates (6 x nv), so that the frame's
/// acceleration in those coordinates is J qdd + Jdot qd (for LocalWorldAligned the linear rows
/// give the classical acceleration of the frame origin). O(n) as frame_jacobian, no allocation.
/// frame_jacobian_time_derivative returns ws.jacobian_dot(); frame_jacobian_time_derivative_into
/// writes Jdot (6 x nv) instead. For Local both forms also overwrite ws.jacobian() (with the
/// world-aligned Jacobian they need).
///
/// Shapes: q: model.nq(); qd: model.nv(); frame: an index into model.frames().
/// @throws DimensionError (q, qd or Jdot of the wrong size, ws made for a model of another
///         shape), NonFiniteError (q, qd, unless ws.set_check_finite(false)),
///         InvalidArgumentError (frame outside [0, model.frames().size())).
const Eigen::MatrixXd& frame_jacobian_time_derivative(const Model& model, Workspace& ws,
                                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                      int frame,
                                                      ReferenceFrame reference = ReferenceFrame::Local);
void frame_jacobian_time_derivative_into(const Model& model, Workspace& ws,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                                         ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> Jdot);
///@}

}  // namespace ardl
