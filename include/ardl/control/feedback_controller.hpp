// Sliding-variable feedback alone: the baseline and the non-learning windows of an experiment.
#pragma once

#include "ardl/control/controller.hpp"

namespace ardl::control {

/// tau = -K_D s (feedforward zero), s = qd - qd_r of TrackingGains. Under gravity it leaves a
/// steady tracking error of about K_D^{-1} g(q) / Lambda.
class FeedbackController : public Controller {
 public:
  FeedbackController(const Model& model, const TrackingGains& gains);

  std::string name() const override { return "feedback"; }
  void reset() override;
  const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) override;
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) override;
};

}  // namespace ardl::control
