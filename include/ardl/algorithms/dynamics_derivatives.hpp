// Analytical partial derivatives of inverse dynamics (Carpentier & Mansard 2018, "Analytical
// derivatives of rigid body dynamics algorithms", RSS), docs/algorithms.md §3.5.
//
// Same call shape as dynamics.hpp: every function takes the state it needs, checks sizes (always)
// and finiteness (unless ws.set_check_finite(false)), and writes into the caller's matrices
// without allocating. The `theta` forms take a caller's parameter vector, which need not be
// physical (a parameter difference, a negative mass). The derivatives of the regressor product
// Y theta with its per-joint columns are in ardl/regressors/regressor_derivatives.hpp.
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl {

///@{
/// Partial derivatives d tau / d q and d tau / d qd of tau = RNEA(q, qd, qdd; theta), the
/// inverse dynamics of inverse_dynamics() (gravity included, no joint friction); d tau / d qdd
/// is M(q). Entry (j, k) is d tau_j / d q_k (d tau_j / d qd_k). One forward and one backward
/// pass in base coordinates, O(n), then O(n d) for the entries (d the depth of the tree, n on a
/// chain): O(n d) in all, no allocation. Every entry is written (zero for joints on different
/// branches). dtau_dq and dtau_dqd must be different matrices.
///
/// Column k of dtau_dq is the derivative along velocity coordinate k: d/dh tau(q (+) h e_k) at
/// h = 0, with q (+) v = integrate(model, q, v, 1). For revolute, continuous and prismatic joints
/// that is d / d q_k; for a spherical or floating joint it is the body-frame rotation or twist of
/// docs/conventions.md (R exp(e_k h), T exp(e_k h)), so nv columns for nq coordinates. Models
/// with spherical or floating joints take a textbook pass (Eigen spatial types, O(nv d)).
///
/// Shapes: q: model.nq(); qd, qdd: model.nv(); theta (model.parameters() in the first form):
/// 10 * model.num_bodies(); dtau_dq, dtau_dqd: model.nv() x model.nv(). The workspace's results
/// are left as they were.
/// @throws DimensionError if an argument or output has the wrong size or ws was made for a model
///         of another shape; NonFiniteError for NaN or infinity in q, qd, qdd or a caller's theta
///         (unless ws.set_check_finite(false)); InvalidArgumentError for a quaternion in q that
///         is not of unit norm.
void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd);
void inverse_dynamics_derivatives(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd);
///@}

}  // namespace ardl
