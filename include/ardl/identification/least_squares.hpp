// Batch least-squares identification of base parameters (docs/algorithms.md §7.1-7.2).
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

/// Recorded samples, one column per sample (each n x N).
struct JointTrajectoryData {
  ///@{
  /// Positions, velocities, accelerations and joint torques: model.nv() x N each, column k the
  /// sample k (a matrix with the samples as rows is refused with a hint to transpose it).
  Eigen::MatrixXd q, qd, qdd, tau;
  ///@}
};

/// Stacked regression problem W theta = T: sample k gives rows [k n, (k + 1) n).
struct RegressionProblem {
  /// The stacked regressor: N nv x p (full layout) or N nv x b (reduced to base parameters).
  Eigen::MatrixXd W;
  Eigen::VectorXd T;  ///< the stacked torques (or filtered torques), size W.rows()
  int nv = 0;  ///< rows per sample (for per-joint weighting)
  /// Correlation rho of the noise of a row with the same joint's row of the next sample, the
  /// noise being AR(1) (correlation rho^|k - l| between samples k and l): 0 for independent
  /// samples (stack_regressors), the filter's pole for stack_filtered_regressors, whose low-pass
  /// filter turns white torque noise into such noise. The standard deviations account for it.
  double row_correlation = 0.0;
};

/// What least_squares() and weighted_least_squares() return.
struct LeastSquaresResult {
  Eigen::VectorXd estimate;            ///< the parameters (base parameters if W was reduced)
  /// sqrt(diag Cov): Cov = sigma^2 (W^T W)^-1 (or weighted) for independent rows; with
  /// problem.row_correlation > 0 the sandwich A^-1 (W^T C W) A^-1 (A = W^T W, or weighted),
  /// C the AR(1) noise covariance per joint with the variances of the residuals.
  Eigen::VectorXd standard_deviation;
  /// Estimated noise standard deviation per joint: sigma_j of weighted_least_squares (size nv);
  /// least_squares repeats the pooled sigma = |T - W estimate| / sqrt(rows - columns) for every
  /// joint (size nv, 1 if problem.nv is 0).
  Eigen::VectorXd joint_noise;
  double condition_number = 0.0;       ///< of W (unweighted)
  double residual_rms = 0.0;           ///< rms of T - W estimate (unweighted)
};

/// Standard regressors of the data, reduced to base parameters when `base` is given: W is
/// N nv x layout.size() (or N nv x base->size()), T the torques, row_correlation 0.
/// O(N n d) plus the N nv x p result, allocates.
/// @throws DimensionError for inconsistent data sizes (each of q, qd, qdd, tau must be
///         model.nv() x N), a layout made for another model or base parameters computed for
///         another layout; NonFiniteError for NaN or infinity in the data.
RegressionProblem stack_regressors(const Model& model, const ParameterLayout& layout,
                                   const JointTrajectoryData& data, const BaseParameters* base = nullptr);

/// Filtered regressors of consecutive samples taken every `dt` (no joint acceleration needed):
/// rows W_k and targets tau_f,k of a FilteredRegressor with the given cut-off, skipping the first
/// `skip` samples (the filter's start). data.tau column k must be the torque applied over
/// (k-1, k]; data.qdd is not used and may be empty. W has (N - skip) nv rows; row_correlation
/// is the filter's pole (the filter turns white torque noise into AR(1) noise). Allocates.
/// @throws as stack_regressors, and InvalidArgumentError for cutoff_hz or dt not positive and
///         finite or skip outside [0, samples).
RegressionProblem stack_filtered_regressors(const Model& model, const ParameterLayout& layout,
                                            const JointTrajectoryData& data, double cutoff_hz,
                                            double dt, int skip, const BaseParameters* base = nullptr);

/// Ordinary least squares by column-pivoted QR (no normal equations): estimate minimises
/// |W theta - T|, with standard deviations sigma sqrt(diag (W^T W)^-1), sigma^2 =
/// |T - W estimate|^2 / (rows - columns) (or the sandwich form for correlated rows).
/// O(rows columns^2), allocates.
/// @throws DimensionError if T does not have W.rows() entries, NonFiniteError for NaN or inf in
///         W or T, InvalidArgumentError if W has fewer rows than columns or is rank deficient
///         (naming the columns that are zero in every row), if problem.row_correlation is not
///         in [0, 1), or if it is positive and problem.nv does not divide the rows.
LeastSquaresResult least_squares(const RegressionProblem& problem);

/// Weighted least squares (Gautier): OLS, per-joint noise sigma_j from the residuals, rows of
/// joint j scaled by 1/sigma_j, solved again; the covariance is (W^T Sigma^-1 W)^-1.
/// condition_number and residual_rms are those of the unweighted W. O(rows columns^2),
/// allocates.
/// @throws as least_squares, and InvalidArgumentError if problem.nv is not positive or does not
///         divide the number of rows.
LeastSquaresResult weighted_least_squares(const RegressionProblem& problem);

}  // namespace ardl
