#include "ardl/control/direct_adaptive_controller.hpp"

#include "adaptation_options.hpp"

namespace ardl::control {

DirectAdaptiveController::DirectAdaptiveController(const Model& model, const ParameterLayout& layout,
                                                   const BaseParameters& base,
                                                   const TrackingGains& gains,
                                                   const DirectAdaptiveOptions& options)
    : Controller(model, gains, "DirectAdaptiveController"), products_(model, layout, base),
      options_(options) {
  const char* who = "DirectAdaptiveController";
  const Eigen::Index b = base.size();
  ardl::detail::check_positive(who, "options.dt", options.dt, model);
  gamma_ = ardl::detail::positive_diagonal(who, "options.gamma", options.gamma,
                                           "options.gamma_diagonal", options.gamma_diagonal, b,
                                           "base.size()", model);
  const ardl::detail::ParameterBox box =
      ardl::detail::parameter_box(who, options.lower_bound, options.upper_bound, b, model);
  lower_ = box.lower;
  upper_ = box.upper;
  box_ = box.active;
  theta_initial_ = ardl::detail::initial_estimate(who, options.initial_estimate, box, b, model);
  theta_hat_ = theta_initial_;
  direction_ = Eigen::VectorXd::Zero(b);
  products_.set_check_finite(false);  // compute() and learn() check their arguments themselves
}

void DirectAdaptiveController::reset() {
  clear_tracking();
  theta_hat_ = theta_initial_;
  direction_.setZero();
}

const Eigen::VectorXd& DirectAdaptiveController::compute(
    double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& q_d, const Eigen::Ref<const Eigen::VectorXd>& qd_d,
    const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  check_compute_arguments("DirectAdaptiveController::compute", t, q, qd, q_d, qd_d, qdd_d);
  track(q, qd, q_d, qd_d, qdd_d);
  // While learning, the adaptation direction Y_b^T s of this state comes from the same forward
  // pass as the torque (learn() uses it).
  feedforward_ = learning_ ? products_.times_and_transpose_times(q_, qd_, qd_r_, qdd_r_, theta_hat_, s_)
                           : products_.times(q_, qd_, qd_r_, qdd_r_, theta_hat_);
  direction_ready_ = learning_;
  finish_compute();
  return torque_;
}

void DirectAdaptiveController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("DirectAdaptiveController::learn", tau_measured);
  finish_learn();
  if (!learning_) return;
  direction_ = direction_ready_ ? products_.last_transpose()
                                : products_.transpose_times(q_, qd_, qd_r_, qdd_r_, s_);
  theta_hat_.array() -= options_.dt * gamma_.array() * direction_.array();
  if (box_) theta_hat_ = theta_hat_.cwiseMax(lower_).cwiseMin(upper_);
}

}  // namespace ardl::control
