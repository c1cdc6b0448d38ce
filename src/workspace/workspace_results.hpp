// The algorithms' write access to a Workspace's results (its API gives const references only).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/core/workspace.hpp"

namespace ardl::detail {

/// References to every result of `ws`, for the function that writes one.
struct WorkspaceResults {
  explicit WorkspaceResults(Workspace& ws)
      : tau(ws.tau_), qdd(ws.qdd_), g(ws.g_), ctqd(ws.ctqd_), M(ws.M_), C(ws.C_), jacobian(ws.jacobian_),
        jacobian_dot(ws.jacobian_dot_), body_poses(ws.body_poses_), body_velocities(ws.body_velocities_),
        Y(ws.Y_), regressor_product(ws.regressor_product_) {}
  Eigen::VectorXd &tau, &qdd, &g, &ctqd;
  Eigen::MatrixXd &M, &C, &jacobian, &jacobian_dot;
  std::vector<Pose>& body_poses;
  std::vector<Motion>& body_velocities;
  Eigen::MatrixXd& Y;
  Eigen::VectorXd& regressor_product;
};

/// detail::results(ws).tau = ...: the workspace's results, writable.
inline WorkspaceResults results(Workspace& ws) { return WorkspaceResults(ws); }

}  // namespace ardl::detail
