// Base (identifiable) parameters: the numerical reduction of Gautier (1991), docs/algorithms.md §6.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

/// Settings of compute_base_parameters().
struct BaseParameterOptions {
  /// Number of random states stacked, >= 0 (0: enough for 10 rows per parameter, at least 50).
  int samples = 0;
  /// Seed of the random states: the result is deterministic for a given seed.
  unsigned seed = 1;
  /// Rank threshold on |R_kk| / |R_11| of the column-scaled QR, >= 0 and finite
  /// (0: 1e3 * rows * machine epsilon).
  double tolerance = 0.0;
  /// Regrouping coefficients (entries of beta) below this in magnitude are set to zero; >= 0 and
  /// finite.
  double coefficient_tolerance = 1e-10;
};

/// The result of the reduction. With E_b the kept columns (a column selection) and
/// K = E_b^T + beta E_d^T, every regressor of the layout satisfies Y theta = reduce(Y) (K theta)
/// for every theta: reduce(Y) keeps the independent columns, project(theta) regroups.
/// Immutable after construction (any number of threads may read one); made by
/// compute_base_parameters() (a default-constructed one has b = p = 0).
class BaseParameters {
 public:
  int size() const { return static_cast<int>(independent_.size()); }  ///< b, the rank
  int full_size() const { return static_cast<int>(K_.cols()); }        ///< p = layout.size()
  ///@{
  /// Kept (independent, b of them) and dependent (p - b) columns of the layout, in pivoting
  /// order: base parameter i is kept column independent_columns()[i] plus its regrouped terms.
  const std::vector<int>& independent_columns() const { return independent_; }
  const std::vector<int>& dependent_columns() const { return dependent_; }
  ///@}
  /// Names of the base parameters: the kept column's name, with the columns regrouped into it,
  /// for example "lwr_link_2.Izz + 1*lwr_link_3.Iyy + ...".
  /// A name with more than one term is a group: its estimate is the whole sum, and the leading
  /// term (say an armature grouped with a link's Izz) read alone means nothing.
  const std::vector<std::string>& names() const { return names_; }
  /// True if layout parameter k is a base parameter by itself (kept, with nothing regrouped
  /// into it): the estimate of that base parameter is an estimate of k alone. O(b + p).
  /// @throws InvalidArgumentError for k outside [0, full_size()).
  bool identifiable_alone(int k) const;
  /// The layout parameters that are identifiable alone, in layout order. O(p (b + p)),
  /// allocates.
  std::vector<int> identifiable_alone() const;
  /// K (b x p), theta_b = K theta.
  const Eigen::MatrixXd& regrouping_matrix() const { return K_; }
  /// beta (b x (p - b)): Y E_d = Y E_b beta.
  const Eigen::MatrixXd& dependency_matrix() const { return beta_; }
  /// |R_kk| of the column-scaled pivoted QR relative to |R_11| (min(rows, p) entries, in
  /// pivoting order); the base parameters are those above threshold().
  const Eigen::VectorXd& relative_pivots() const { return pivots_; }
  /// The rank threshold used on relative_pivots() (options.tolerance, or its default).
  double threshold() const { return threshold_; }

  /// theta_b = K theta (size b) for a layout vector theta (size p). O(b p), allocates the result.
  /// @throws DimensionError if theta does not have p entries, NonFiniteError for NaN or inf.
  Eigen::VectorXd project(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  ///@{
  /// Y_b = Y E_b: the kept columns of a regressor with p columns and any number of rows r
  /// (r x b; e.g. nv x b for one state, or a stack of states). O(r b). reduce() allocates the
  /// result; reduce_into() writes Yb (r x b) without allocating.
  /// @throws DimensionError if Y does not have p columns or Yb is not r x b, NonFiniteError for
  ///         NaN or inf in Y.
  Eigen::MatrixXd reduce(const Eigen::Ref<const Eigen::MatrixXd>& Y) const;
  void reduce_into(const Eigen::Ref<const Eigen::MatrixXd>& Y, Eigen::Ref<Eigen::MatrixXd> Yb) const;
  ///@}
  /// Full parameters with K theta = theta_b, the closest to `prior` in the kept coordinates:
  /// theta = prior + E_b (theta_b - K prior). theta_b: size b; prior and the result: size p.
  /// O(b p), allocates the result.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or inf in theta_b or prior.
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
/// unit norm so that units do not decide the rank. Deterministic for a given seed. Before it
/// returns, the identity Y theta = reduce(Y) project(theta) is checked on fresh random states
/// and parameter vectors. O(N p^2) for the N = samples nv stacked rows (the QR), allocates. A
/// layout without columns (a model without moving joints) gives b = p = 0.
/// @throws DimensionError (layout of another model), InvalidArgumentError (negative samples,
///         tolerances not non-negative and finite, a reduction that fails its identity check).
BaseParameters compute_base_parameters(const Model& model, const ParameterLayout& layout,
                                       const BaseParameterOptions& options = {});

}  // namespace ardl
