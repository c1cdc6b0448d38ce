#include "ardl/control/feedback_controller.hpp"

namespace ardl::control {

FeedbackController::FeedbackController(const Model& model, const TrackingGains& gains)
    : Controller(model, gains, "FeedbackController") {}

void FeedbackController::reset() { clear_tracking(); }

const Eigen::VectorXd& FeedbackController::compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                   const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  check_compute_arguments("FeedbackController::compute", t, q, qd, q_d, qd_d, qdd_d);
  track(q, qd, q_d, qd_d, qdd_d);
  feedforward_.setZero();
  finish_compute();
  return torque_;
}

void FeedbackController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("FeedbackController::learn", tau_measured);
  finish_learn();
}

}  // namespace ardl::control
