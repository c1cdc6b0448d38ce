#include "ardl/control/direct_adaptive_controller.hpp"

#include "adaptation_options.hpp"

namespace ardl::control {

DirectAdaptiveController::DirectAdaptiveController(const Model& model, const ParameterLayout& layout,
                                                   const BaseParameters& base,
                                                   const TrackingGains& gains,
                                                   const DirectAdaptiveOptions& options)
    : AdaptiveController(model, layout, base, gains, "DirectAdaptiveController",
                         options.initial_estimate, options.lower_bound, options.upper_bound),
      options_(options) {
  const char* who = "DirectAdaptiveController";
  ardl::detail::check_positive(who, "options.dt", options.dt, model);
  gamma_ = ardl::detail::positive_diagonal(who, "options.gamma", options.gamma,
                                           "options.gamma_diagonal", options.gamma_diagonal,
                                           base.size(), "base.size()", model);
  direction_ = Eigen::VectorXd::Zero(base.size());
}

void DirectAdaptiveController::reset() {
  restart();
  direction_.setZero();
}

void DirectAdaptiveController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("DirectAdaptiveController::learn", tau_measured);
  finish_learn();
  if (!learning_) return;
  direction_ = tracking_direction();
  theta_hat_.array() -= options_.dt * gamma_.array() * direction_.array();
  clip_estimate();
}

}  // namespace ardl::control
