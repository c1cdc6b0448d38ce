// Products with the Slotine-Li regressor in base coordinates, Y_b = Y E_b, without forming it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/algorithms/workspace.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::control {

/// Y_b(q, qd, qd_r, qdd_r) theta_b and Y_b^T s in O(n), from the full-layout products of
/// regressors.hpp: E_b is a column selection (docs/algorithms.md §6), so
///   Y_b theta_b = Y (E_b theta_b)   (theta_b scattered to the kept columns, zero elsewhere),
///   Y_b^T s     = E_b^T (Y^T s)     (Y^T s gathered at the kept columns).
/// Owns copies of the model, layout and base parameters and a workspace; allocates nothing after
/// construction. Sizes are always checked; finiteness unless set_check_finite(false) (for callers
/// that validated their inputs already).
class BaseRegressorProducts {
 public:
  BaseRegressorProducts(const Model& model, const ParameterLayout& layout, const BaseParameters& base);

  /// Y_b theta_b (size nv).
  const Eigen::VectorXd& times(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                               const Eigen::Ref<const Eigen::VectorXd>& theta_b);
  /// Y_b^T s (size b).
  const Eigen::VectorXd& transpose_times(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                                         const Eigen::Ref<const Eigen::VectorXd>& s);

  /// Both at one state with one forward pass: returns Y_b theta_b; Y_b^T s is then
  /// last_transpose(). What a step of an adaptive controller needs.
  const Eigen::VectorXd& times_and_transpose_times(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                                                   const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                                                   const Eigen::Ref<const Eigen::VectorXd>& s);
  /// Y_b^T s of the last transpose_times() or times_and_transpose_times().
  const Eigen::VectorXd& last_transpose() const { return transpose_b_; }

  void set_check_finite(bool on) { ws_.set_check_finite(on); }
  const Model& model() const { return model_; }
  const ParameterLayout& layout() const { return layout_; }
  const BaseParameters& base() const { return base_; }

 private:
  Model model_;
  ParameterLayout layout_;
  BaseParameters base_;
  Workspace ws_;
  std::vector<int> kept_;         // base.independent_columns()
  Eigen::VectorXd theta_full_;    // E_b theta_b: zero outside the kept columns
  Eigen::VectorXd transpose_b_;   // E_b^T (Y^T s)
};

}  // namespace ardl::control
