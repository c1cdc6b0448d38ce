#include "ardl/control/adaptive_controller.hpp"

#include "adaptation_options.hpp"

namespace ardl::control {

AdaptiveController::AdaptiveController(const Model& model, const ParameterLayout& layout,
                                       const BaseParameters& base, const TrackingGains& gains,
                                       const char* who, const Eigen::VectorXd& initial_estimate,
                                       const Eigen::VectorXd& lower_bound,
                                       const Eigen::VectorXd& upper_bound)
    : Controller(model, gains, who),
      products_(model, ardl::detail::fitting_layout(who, model, layout, base), base),
      compute_name_(std::string(who) + "::compute") {
  const Eigen::Index b = base.size();
  const ardl::detail::ParameterBox box = ardl::detail::parameter_box(who, lower_bound, upper_bound, b, model);
  lower_ = box.lower;
  upper_ = box.upper;
  box_active_ = box.active;
  theta_initial_ = ardl::detail::initial_estimate(who, initial_estimate, box, b, model);
  theta_hat_ = theta_initial_;
  products_.set_check_finite(false);  // compute() and learn() check their arguments themselves
}

const Eigen::VectorXd& AdaptiveController::compute(
    double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& q_d, const Eigen::Ref<const Eigen::VectorXd>& qd_d,
    const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  check_compute_arguments(compute_name_.c_str(), t, q, qd, q_d, qd_d, qdd_d);
  track(q, qd, q_d, qd_d, qdd_d);
  feedforward_ = learning_ ? products_.times_and_transpose_times(q_, qd_, qd_r_, qdd_r_, theta_hat_, s_)
                           : products_.times(q_, qd_, qd_r_, qdd_r_, theta_hat_);
  direction_ready_ = learning_;
  finish_compute();
  return torque_;
}

const Eigen::VectorXd& AdaptiveController::tracking_direction() {
  return direction_ready_ ? products_.last_transpose()
                          : products_.transpose_times(q_, qd_, qd_r_, qdd_r_, s_);
}

void AdaptiveController::restart() {
  clear_tracking();
  theta_hat_ = theta_initial_;
  direction_ready_ = false;
}

}  // namespace ardl::control
