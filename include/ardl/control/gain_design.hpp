// Gains scaled to the robot's inertia, for robots whose joints differ by orders of magnitude in
// inertia (the LWR IV's wrist has 1e-4 of the shoulder's): one number per gain for all joints,
// without instability at the light joints or sluggishness at the heavy ones.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::control {

/// K_D = bandwidth diag(M(q_0)) of the model's nominal parameters (q_0 the first column of `q`),
/// scaled down if needed so that the spectral radius of dt M(q)^-1 K_D stays within max_radius
/// on every column of `q` (nq x N samples, for example along the reference). A feedback -K_D s held
/// over the period dt is stable only while that radius is below 2. Returns the diagonal of K_D
/// (size nv; +infinity max_radius: no scaling). O(N nv^3) (a Cholesky factorisation and a
/// symmetric eigenvalue problem per sample), allocates.
/// @throws DimensionError (q rows), NonFiniteError (q), InvalidArgumentError (bandwidth, dt,
///         max_radius not positive, no sample), PhysicalConsistencyError (M not positive definite
///         at a sample).
Eigen::VectorXd inertia_scaled_feedback_gains(const Model& model, const Eigen::Ref<const Eigen::MatrixXd>& q,
                                              double bandwidth, double dt, double max_radius = 0.5);

/// Diagonal adaptation gain rate diag(1 / E[sum_i Y_b,ik^2 / M_ii]) (Gamma of direct, P0 of
/// composite adaptation): every base parameter then adapts at the same rate in units of joint
/// acceleration, and the discrete adaptation loop Y Gamma Y^T dt stays far below M per joint.
/// E is the mean over the samples (columns of q, qd, qdd: nq x N, nv x N, nv x N) of the
/// Slotine-Li regressor with qd_r = qd, qdd_r = qdd, and M the nominal mass matrix. Columns
/// that are zero on every sample get the largest gain of the others. Returns the diagonal of
/// Gamma (size base.size(), for DirectAdaptiveOptions::gamma_diagonal or
/// CompositeAdaptiveOptions::p0_diagonal). O(N (n d + nv b)), allocates.
/// @throws DimensionError (sizes, layout), NonFiniteError (q, qd, qdd), InvalidArgumentError
///         (rate not positive, no sample).
Eigen::VectorXd mass_normalized_adaptation_gains(const Model& model, const ParameterLayout& layout,
                                                 const BaseParameters& base,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& q,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& qd,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& qdd, double rate);

}  // namespace ardl::control
