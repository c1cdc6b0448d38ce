// Sliding-variable feedback alone: the baseline and the non-learning windows of an experiment.
#pragma once

#include "ardl/control/controller.hpp"

namespace ardl::control {

/// tau = -K_D s (feedforward zero), s = qd - qd_r of TrackingGains. Under gravity it leaves a
/// steady tracking error of about K_D^{-1} g(q) / Lambda.
class FeedbackController : public Controller {
 public:
  /// Copies the model. @throws DimensionError / InvalidArgumentError for gains not of size nv,
  /// or not positive and finite.
  FeedbackController(const Model& model, const TrackingGains& gains);

  /// "feedback".
  std::string name() const override { return "feedback"; }
  /// Outputs and cached state back to zero.
  void reset() override;
  /// tau = -K_D s, feedforward() zero. Shapes as Controller::compute(); O(nv), no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity (nothing is
  ///         written then).
  const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) override;
  /// Checks the argument and the call order only: nothing is learned.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity,
  ///         InvalidArgumentError if there was no compute() since the last learn() or reset().
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) override;
};

}  // namespace ardl::control
