#include "ardl/control/base_regressor_products.hpp"

#include <string>

#include "../algorithms/common.hpp"
#include "ardl/core/errors.hpp"
#include "../workspace/workspace_results.hpp"
#include "../regressors/regressor_internal.hpp"

namespace ardl::control {

namespace {

/// The state of every product, checked once under the product's own name (the full-layout
/// products are then called without their own checks).
void check_state(const char* fn, const Model& model, const Workspace& ws,
                 const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                 const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                 const Eigen::Ref<const Eigen::VectorXd>& qdd_r) {
  ardl::detail::check_q(fn, q, model, ws);
  ardl::detail::check_v(fn, "qd", qd, model, ws);
  ardl::detail::check_v(fn, "qd_r", qd_r, model, ws);
  ardl::detail::check_v(fn, "qdd_r", qdd_r, model, ws);
}

}  // namespace

BaseRegressorProducts::BaseRegressorProducts(const Model& model, const ParameterLayout& layout,
                                             const BaseParameters& base)
    : model_(model), layout_(layout), base_(base), ws_(model_, layout_),
      kept_(base.independent_columns()) {
  if (!layout.fits(model))
    throw DimensionError("BaseRegressorProducts(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  if (base.full_size() != layout.size())
    throw DimensionError("BaseRegressorProducts(): the base parameters were computed for a layout "
                         "with " + std::to_string(base.full_size()) + " columns, this one has " +
                         std::to_string(layout.size()) + " (model \"" + model.name() + "\")");
  theta_full_ = Eigen::VectorXd::Zero(layout.size());
  transpose_b_ = Eigen::VectorXd::Zero(base.size());
}

const Eigen::VectorXd& BaseRegressorProducts::times(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                    const Eigen::Ref<const Eigen::VectorXd>& qd_r,
                                                    const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
                                                    const Eigen::Ref<const Eigen::VectorXd>& theta_b) {
  const char* fn = "BaseRegressorProducts::times";
  check_state(fn, model_, ws_, q, qd, qd_r, qdd_r);
  detail::check_size(fn, "theta_b", theta_b.size(), base_.size(), "base.size()", model_);
  if (ws_.check_finite()) detail::check_finite(fn, "theta_b", theta_b, model_);
  for (std::size_t k = 0; k < kept_.size(); ++k) theta_full_[kept_[k]] = theta_b[static_cast<Eigen::Index>(k)];
  ardl::detail::slotine_li_times_unchecked(model_, ws_, layout_, q, qd, qd_r, qdd_r, theta_full_,
                                           ardl::detail::results(ws_).tau);
  return ws_.tau();
}

const Eigen::VectorXd& BaseRegressorProducts::transpose_times(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& qd_r, const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
    const Eigen::Ref<const Eigen::VectorXd>& s) {
  const char* fn = "BaseRegressorProducts::transpose_times";
  check_state(fn, model_, ws_, q, qd, qd_r, qdd_r);
  ardl::detail::check_v(fn, "s", s, model_, ws_);
  ardl::detail::slotine_li_transpose_times_unchecked(model_, ws_, layout_, q, qd, qd_r, qdd_r, s,
                                                     ardl::detail::results(ws_).regressor_product);
  const Eigen::VectorXd& full = ws_.regressor_product();
  for (std::size_t k = 0; k < kept_.size(); ++k) transpose_b_[static_cast<Eigen::Index>(k)] = full[kept_[k]];
  return transpose_b_;
}

const Eigen::VectorXd& BaseRegressorProducts::times_and_transpose_times(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& qd_r, const Eigen::Ref<const Eigen::VectorXd>& qdd_r,
    const Eigen::Ref<const Eigen::VectorXd>& theta_b, const Eigen::Ref<const Eigen::VectorXd>& s) {
  const char* fn = "BaseRegressorProducts::times_and_transpose_times";
  check_state(fn, model_, ws_, q, qd, qd_r, qdd_r);
  detail::check_size(fn, "theta_b", theta_b.size(), base_.size(), "base.size()", model_);
  if (ws_.check_finite()) detail::check_finite(fn, "theta_b", theta_b, model_);
  ardl::detail::check_v(fn, "s", s, model_, ws_);
  for (std::size_t k = 0; k < kept_.size(); ++k) theta_full_[kept_[k]] = theta_b[static_cast<Eigen::Index>(k)];
  ardl::detail::slotine_li_times_and_transpose_times_unchecked(model_, ws_, layout_, q, qd, qd_r, qdd_r,
                                                               theta_full_, s,
                                                               ardl::detail::results(ws_).tau,
                                                               ardl::detail::results(ws_).regressor_product);
  const Eigen::VectorXd& full = ws_.regressor_product();
  for (std::size_t k = 0; k < kept_.size(); ++k) transpose_b_[static_cast<Eigen::Index>(k)] = full[kept_[k]];
  return ws_.tau();
}

}  // namespace ardl::control
