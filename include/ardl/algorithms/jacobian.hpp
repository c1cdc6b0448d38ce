// Frame Jacobians and their time derivatives.
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/kinematics.hpp"

namespace ardl {

/// J (6 x nv, rows [angular; linear]) with frame_velocity(q, qd, frame, reference) = J qd.
/// Columns of joints that do not move the frame are zero. O(depth). Result in ws.jacobian.
/// @throws DimensionError, NonFiniteError, InvalidArgumentError (frame index)
const Eigen::MatrixXd& frame_jacobian(const Model& model, Workspace& ws,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                      ReferenceFrame reference = ReferenceFrame::Local);
void frame_jacobian_into(const Model& model, Workspace& ws,
                         const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                         ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> J);

/// dJ/dt along (q, qd) for the same frame and coordinates, so that the frame's acceleration in
/// those coordinates is J qdd + Jdot qd (for LocalWorldAligned the linear rows give the
/// classical acceleration of the frame origin). Result in ws.jacobian_dot; for Local it also
/// overwrites ws.jacobian (with the world-aligned Jacobian it needs).
const Eigen::MatrixXd& frame_jacobian_time_derivative(const Model& model, Workspace& ws,
                                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                      int frame,
                                                      ReferenceFrame reference = ReferenceFrame::Local);
void frame_jacobian_time_derivative_into(const Model& model, Workspace& ws,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                                         ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> Jdot);

}  // namespace ardl
