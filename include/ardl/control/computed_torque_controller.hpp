// Computed torque in Slotine-Li form with fixed base parameters.
#pragma once

#include "ardl/control/base_regressor_products.hpp"
#include "ardl/control/controller.hpp"

namespace ardl::control {

/// tau = Y_b(q, qd, qd_r, qdd_r) theta_b - K_D s with a fixed theta_b, computed in O(n) without
/// forming Y_b (BaseRegressorProducts). With the true parameters, theta_b =
/// base.project(layout.parameters(model)), the closed loop is M sdot + (C + K_D) s = 0: s -> 0
/// exponentially and e -> 0 (up to the discretisation of the control loop).
class ComputedTorqueController : public Controller {
 public:
  /// Copies the model, layout, base parameters and theta_b.
  /// @throws DimensionError if layout, base and theta_b (size base.size()) do not fit the model,
  ///         NonFiniteError if theta_b is not finite, and as Controller for the gains.
  ComputedTorqueController(const Model& model, const ParameterLayout& layout,
                           const BaseParameters& base, const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                           const TrackingGains& gains);

  /// "computed_torque".
  std::string name() const override { return "computed_torque"; }
  /// Outputs and cached state back to zero (theta_b is a setting: it stays).
  void reset() override;
  /// tau = Y_b(q, qd, qd_r, qdd_r) theta_b - K_D s: feedforward() is Y_b theta_b. Shapes as
  /// Controller::compute(); O(n), no allocation.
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

  /// The fixed theta_b (size base.size()).
  const Eigen::VectorXd& parameters() const override { return theta_b_; }
  /// BaseParameters::names() of the base parameters.
  const std::vector<std::string>& parameter_names() const override {
    return products_.base().names();
  }

 private:
  BaseRegressorProducts products_;
  Eigen::VectorXd theta_b_;
};

}  // namespace ardl::control
