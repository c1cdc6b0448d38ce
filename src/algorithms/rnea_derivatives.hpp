// The analytical RNEA derivatives' pass and argument checks (dynamics_derivatives.cpp), for the
// entry points outside the algorithms: the derivatives of the regressor product Y theta.
#pragma once

#include <Eigen/Core>

#include "../workspace/scratch.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

/// The checks of q, qd, qdd (sizes; finiteness unless the workspace skips it) and of the two
/// nv x nv outputs, naming `fn` (theta is the caller's to check).
void check_state_and_outputs(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qdd,
                             const Eigen::Ref<Eigen::MatrixXd>& dq,
                             const Eigen::Ref<Eigen::MatrixXd>& dqd);

/// d tau / d q and d tau / d qd of RNEA(q, qd, qdd; theta) (theta: 10 per body), for any joints;
/// M, when not null, receives M(q; theta), tau (nv), when not null, the torque. No checks.
void rnea_derivatives(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, const double* theta, Eigen::Ref<Eigen::MatrixXd> dq,
                      Eigen::Ref<Eigen::MatrixXd> dqd, Eigen::Ref<Eigen::MatrixXd>* M, double* tau);

}  // namespace ardl::detail
