// What the direct and composite adaptive controllers share: a base-parameter estimate kept in a
// box, the torque Y_b theta_hat - K_D s, and the tracking direction Y_b^T s of the same state.
#pragma once

#include <string>

#include "ardl/control/base_regressor_products.hpp"
#include "ardl/control/controller.hpp"

namespace ardl::control {

/// Base of DirectAdaptiveController and CompositeAdaptiveController: the base-parameter
/// estimate theta_hat (size base.size()) in an optional box, the torque
/// Y_b(q, qd, qd_r, qdd_r) theta_hat - K_D s, and the tracking direction Y_b^T s for learn().
/// Owns copies of the model, layout and base parameters; allocates nothing after construction.
class AdaptiveController : public Controller {
 public:
  /// tau = Y_b(q, qd, qd_r, qdd_r) theta_hat - K_D s. While learning, Y_b^T s of this state comes
  /// from the same forward pass (slotine_li_regressor_times_and_transpose_times) for learn().
  /// Shapes as Controller::compute(); O(n), no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity (nothing is
  ///         written then).
  const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) final;

  /// theta_hat, the base-parameter estimate (size base.size()).
  const Eigen::VectorXd& parameters() const override { return theta_hat_; }
  /// BaseParameters::names() of the base parameters adapted.
  const std::vector<std::string>& parameter_names() const override { return products_.base().names(); }

 protected:
  /// Checks the box (each bound empty or size base.size(), lower <= upper, no NaN) and the
  /// initial estimate (empty: zero, clipped into the box; else inside it and finite), naming `who`.
  /// @throws DimensionError (layout or base parameters of another model or layout, gains, bounds
  ///         or initial estimate of the wrong size), InvalidArgumentError (gains not positive and
  ///         finite, a bad box, an initial estimate outside it), NonFiniteError (a non-finite
  ///         initial estimate).
  AdaptiveController(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                     const TrackingGains& gains, const char* who, const Eigen::VectorXd& initial_estimate,
                     const Eigen::VectorXd& lower_bound, const Eigen::VectorXd& upper_bound);

  /// Y_b^T s (size base.size()) at the state and reference of the last compute(): the product of
  /// that compute()'s forward pass if learning was on then, else computed now (O(n)). No
  /// allocation.
  const Eigen::VectorXd& tracking_direction();
  /// theta_hat back to the initial estimate, outputs and cached state cleared.
  void restart();
  /// The discrete projection after a step (docs/algorithms.md §5.1(a)): clips theta_hat into the
  /// box.
  void clip_estimate() {
    if (box_active_) theta_hat_ = theta_hat_.cwiseMax(lower_).cwiseMin(upper_);
  }

  BaseRegressorProducts products_;  ///< Y_b theta and Y_b^T s (finiteness checked by compute())
  Eigen::VectorXd theta_hat_;       ///< the estimate (size base.size())

 private:
  std::string compute_name_;  // "<who>::compute", for messages
  Eigen::VectorXd theta_initial_, lower_, upper_;
  bool box_active_ = false;
  bool direction_ready_ = false;  // compute() ran while learning: products_.last_transpose() is Y_b^T s
};

}  // namespace ardl::control
