// Checks and resolves what the model-based controllers share (layout, gains, initial estimate,
// box).
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::detail {

/// `diagonal` if it is non-empty (size `size`), else `scalar` repeated; every entry positive and
/// finite. DimensionError / InvalidArgumentError name `who` and the option.
Eigen::VectorXd positive_diagonal(const char* who, const char* scalar_name, double scalar,
                                  const char* diagonal_name, const Eigen::VectorXd& diagonal,
                                  Eigen::Index size, const char* size_name, const Model& model);

/// `layout` if it fits the model and `base` was computed for it; DimensionError naming `who`.
const ParameterLayout& fitting_layout(const char* who, const Model& model,
                                      const ParameterLayout& layout, const BaseParameters& base);

/// A positive finite scalar option (dt, cut-off); InvalidArgumentError otherwise.
void check_positive(const char* who, const char* name, double value, const Model& model);

/// The box [lower, upper] (empty vectors: -inf / +inf) of size b, with lower <= upper and no NaN,
/// and the initial estimate (empty: zero) inside it and finite.
struct ParameterBox {
  Eigen::VectorXd lower, upper;
  bool active = false;  ///< some bound is finite
  /// Clips theta into the box (the discrete projection, docs/algorithms.md §5.1(a)).
  void clip(Eigen::VectorXd& theta) const {
    if (active) theta = theta.cwiseMax(lower).cwiseMin(upper);
  }
};
ParameterBox parameter_box(const char* who, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           Eigen::Index b, const Model& model);
Eigen::VectorXd initial_estimate(const char* who, const Eigen::VectorXd& initial, const ParameterBox& box,
                                 Eigen::Index b, const Model& model);

}  // namespace ardl::detail
