// Base (identifiable) parameters: the numerical reduction of Gautier (1991), docs/algorithms.md §6.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

struct BaseParameterOptions {
  /// Number of random states stacked (0: enough for 10 rows per parameter, at least 50).
  int samples = 0;
  /// Seed of the random states: the result is deterministic for a given seed.
  unsigned seed = 1;
  /// Rank threshold on |R_kk| / |R_11| of the column-scaled QR (0: 1e3 * rows * machine epsilon).
  double tolerance = 0.0;
  /// Regrouping coefficients below this are set to zero.
  double coefficient_tolerance = 1e-10;
};

/// The result of the reduction. With E_b the kept columns (a column selection) and
/// K = E_b^T + beta E_d^T, every regressor of the layout satisfies Y theta = reduce(Y) (K theta)
/// for every theta: reduce(Y) keeps the independent columns, project(theta) regroups.
class BaseParameters {
 public:
  int size() const { return static_cast<int>(independent_.size()); }  ///< b, the rank
  int full_size() const { return static_cast<int>(K_.cols()); }        ///< p
  /// Kept (independent) and dependent columns of the layout, in pivoting order.
  const std::vector<int>& independent_columns() const { return independent_; }
  const std::vector<int>& dependent_columns() const { return dependent_; }
  /// Names of the base parameters: the kept column's name, with the columns regrouped into it,
  /// e.g. "lwr_link_2.Izz + 1*lwr_link_3.Iyy + ...".
  /// A name with more than one term is a group: its estimate is the whole sum, and the leading
  /// term (say an armature grouped with a link's Izz) read alone means nothing.
  const std::vector<std::string>& names() const { return names_; }
  /// True if layout parameter k is a base parameter by itself (kept, with nothing regrouped
  /// into it): the estimate of that base parameter is an estimate of k alone.
  /// @throws InvalidArgumentError for k outside [0, full_size()).
  bool identifiable_alone(int k) const;
  /// The layout parameters that are identifiable alone, in layout order.
  std::vector<int> identifiable_alone() const;
  /// K (b x p), theta_b = K theta.
  const Eigen::MatrixXd& regrouping_matrix() const { return K_; }
  /// beta (b x (p - b)): Y E_d = Y E_b beta.
  const Eigen::MatrixXd& dependency_matrix() const { return beta_; }
  /// |R_kk| of the column-scaled pivoted QR (relative to |R_11|) and the threshold used.
  const Eigen::VectorXd& relative_pivots() const { return pivots_; }
  double threshold() const { return threshold_; }

  /// The methods below throw DimensionError for wrong sizes, NonFiniteError for NaN or inf.
  Eigen::VectorXd project(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  /// Y_b = Y E_b (nv x b). The _into form writes a caller's matrix without allocating.
  Eigen::MatrixXd reduce(const Eigen::Ref<const Eigen::MatrixXd>& Y) const;
  void reduce_into(const Eigen::Ref<const Eigen::MatrixXd>& Y, Eigen::Ref<Eigen::MatrixXd> Yb) const;
  /// Full parameters with K theta = theta_b, the closest to `prior` in the kept coordinates:
  /// theta = prior + E_b (theta_b - K prior).
  Eigen::VectorXd full_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                                  const Eigen::Ref<const Eigen::VectorXd>& prior) const;

 private:
  friend BaseParameters compute_base_parameters(const Model&, const ParameterLayout&,
                                                const BaseParameterOptions&);
  std::vector<int> independent_, dependent_;
  std::vector<std::string> names_;
  Eigen::MatrixXd K_, beta_;
  Eigen::VectorXd pivots_;
  double threshold_ = 0.0;
};

/// Stacks standard regressors at random states (q within limits, qd and qdd random) and reduces
/// them by column-pivoted QR on the stacked regressor itself (not on Y^T Y), with columns scaled to
/// unit norm so that units do not decide the rank. Deterministic for a given seed.
/// @throws DimensionError (layout of another model), InvalidArgumentError (negative samples,
///         tolerances not non-negative and finite, a reduction that fails its identity check).
BaseParameters compute_base_parameters(const Model& model, const ParameterLayout& layout,
                                       const BaseParameterOptions& options = {});

}  // namespace ardl
