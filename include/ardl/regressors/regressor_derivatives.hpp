// Analytical partial derivatives of the regressor product tau = Y(q, qd, qdd) theta with the
// per-joint columns of a ParameterLayout, on the RNEA derivatives of
// ardl/algorithms/dynamics_derivatives.hpp (docs/algorithms.md §3.5).
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

///@{
/// Partial derivatives of tau = Y(q, qd, qdd) theta for the columns of `layout`
/// (inverse_dynamics_regressor_times): the inertial part as inverse_dynamics_derivatives(), plus
/// the per-joint columns, Fv + Fc (1 - tanh^2(qd / width)) / width on the diagonal of
/// d tau / d qd and Ia on the diagonal of d tau / d qdd = M(q; theta) + diag(Ia). These are the
/// blocks G = [d/dq, d/dqd, d/dqdd] of (Y theta) that the semi-parametric Gaussian mixture's
/// consistency transform uses. O(n d), no allocation; every entry is
/// written. The three outputs must be different matrices. The second form also writes tau = Y
/// theta itself (size model.nv()), a by-product of the same pass.
///
/// Shapes: q: model.nq(); qd, qdd: model.nv(); theta: layout.size() (need not be physical);
/// dtau_dq, dtau_dqd, dtau_dqdd: model.nv() x model.nv() (dtau_dq as in
/// inverse_dynamics_derivatives). ws may be any workspace made for the model (its regressor
/// columns are not used); its results are left as they were.
/// @throws DimensionError if an argument or output has the wrong size, the layout was made for
///         another model, or ws was made for a model of another shape; NonFiniteError for NaN or
///         infinity in q, qd, qdd or theta (unless ws.set_check_finite(false));
///         InvalidArgumentError for a quaternion in q that is not of unit norm.
void regressor_times_derivatives(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                 const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                 const VectorRef& theta, Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqd,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqdd);
void regressor_times_derivatives(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                 const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                 const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dq, Eigen::Ref<Eigen::MatrixXd> dtau_dqd,
                                 Eigen::Ref<Eigen::MatrixXd> dtau_dqdd);
///@}

}  // namespace ardl
