#include "ardl/control/computed_torque_controller.hpp"

#include "../model/check_inputs.hpp"
#include "adaptation_options.hpp"

namespace ardl::control {

ComputedTorqueController::ComputedTorqueController(const Model& model, const ParameterLayout& layout,
                                                   const BaseParameters& base,
                                                   const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                                                   const TrackingGains& gains)
    : Controller(model, gains, "ComputedTorqueController"),
      products_(model,
                ardl::detail::fitting_layout("ComputedTorqueController", model, layout, base),
                base),
      theta_b_(theta_b) {
  const char* fn = "ComputedTorqueController";
  detail::check_size(fn, "theta_b", theta_b.size(), base.size(), "base.size()", model);
  detail::check_finite(fn, "theta_b", theta_b, model);
  products_.set_check_finite(false);  // compute() checks its arguments itself
}

void ComputedTorqueController::reset() { clear_tracking(); }

const Eigen::VectorXd& ComputedTorqueController::compute(
    double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
    const Eigen::Ref<const Eigen::VectorXd>& q_d, const Eigen::Ref<const Eigen::VectorXd>& qd_d,
    const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  check_compute_arguments("ComputedTorqueController::compute", t, q, qd, q_d, qd_d, qdd_d);
  track(q, qd, q_d, qd_d, qdd_d);
  feedforward_ = products_.times(q_, qd_, qd_r_, qdd_r_, theta_b_);
  finish_compute();
  return torque_;
}

void ComputedTorqueController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("ComputedTorqueController::learn", tau_measured);
  finish_learn();
}

}  // namespace ardl::control
