// Products with the Slotine-Li regressor in base coordinates, Y_b = Y E_b, without forming it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::control {

/// Y_b(q, qd, qd_r, qdd_r) theta_b and Y_b^T s in O(n), from the full-layout products of
/// regressors.hpp: E_b is a column selection (docs/algorithms.md §6), so
/// @code{.unparsed}
///   Y_b theta_b = Y (E_b theta_b)   (theta_b scattered to the kept columns, zero elsewhere),
///   Y_b^T s     = E_b^T (Y^T s)     (Y^T s gathered at the kept columns).
/// @endcode
/// Owns copies of the model, layout and base parameters and a workspace; allocates nothing after
/// construction. Sizes are always checked; finiteness unless set_check_finite(false) (for callers
/// that validated their inputs already).
///
/// Every product costs O(n); its result lives in this object until the next call that writes it
/// (times() and times_and_transpose_times() share one buffer).
/// Shapes: q: model.nq(); qd, qd_r, qdd_r, s: model.nv(); theta_b: base.size().
class BaseRegressorProducts {
 public:
  /// Copies the model, layout and base parameters; allocates the workspace.
  /// @throws DimensionError if the layout was made for another model or the base parameters for
  ///         a layout of another size.
  BaseRegressorProducts(const Model& model, const ParameterLayout& layout, const BaseParameters& base);

  /// Y_b theta_b (size nv).
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in an argument
  ///         (unless set_check_finite(false)).
  const Eigen::VectorXd& times(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                               const Eigen::Ref<const Eigen::VectorXd>& theta_b);
  /// Y_b^T s (size b), also kept as last_transpose().
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in an argument
  ///         (unless set_check_finite(false)).
  const Eigen::VectorXd& transpose_times(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                                         const Eigen::Ref<const Eigen::VectorXd>& s);

  /// Both at one state with one forward pass: returns Y_b theta_b; Y_b^T s is then
  /// last_transpose(). What a step of an adaptive controller needs.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity in an argument
  ///         (unless set_check_finite(false)).
  const Eigen::VectorXd& times_and_transpose_times(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                                                   const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                                                   const Eigen::Ref<const Eigen::VectorXd>& s);
  /// Y_b^T s of the last transpose_times() or times_and_transpose_times().
  const Eigen::VectorXd& last_transpose() const { return transpose_b_; }

  /// Finiteness checks of the arguments on (the default) or off; sizes are always checked.
  void set_check_finite(bool on) { ws_.set_check_finite(on); }
  /// The object's copy of the model.
  const Model& model() const { return model_; }
  /// The object's copy of the full layout.
  const ParameterLayout& layout() const { return layout_; }
  /// The object's copy of the base parameters (E_b: BaseParameters::independent_columns()).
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
