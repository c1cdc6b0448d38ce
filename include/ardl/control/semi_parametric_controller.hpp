// Semi-parametric adaptive control (the ARDL paper §3.1, eq. 11): composite adaptation of the
// base parameters plus a non-parametric model of what the rigid-body model leaves, learned
// online at the control rate and kept consistent with the moving parameter estimate.
#pragma once

#include <memory>
#include <string>

#include "ardl/control/composite_adaptive_controller.hpp"
#include "ardl/learning/residual_model.hpp"

namespace ardl::control {

/// The state the residual model is evaluated at when the torque is computed.
enum class ResidualInput {
  /// x = [q; qd; qdd_r]: the measured state and the reference acceleration, as the Slotine-Li
  /// feed-forward Y_b(q, qd, qd_r, qdd_r) theta uses them.
  Measured,
  /// x = [q_d; qd_d; qdd_d]: the desired trajectory (a feed-forward free of sensor noise).
  Desired,
};

/// Settings of SemiParametricController.
struct SemiParametricOptions {
  /// The parametric part: composite adaptation (dt is also the learning samples' period).
  CompositeAdaptiveOptions composite;
  /// Where the residual model is evaluated for the torque (ResidualInput).
  ResidualInput control_input = ResidualInput::Measured;
  /// Cut-off [Hz] of a first-order low-pass applied alike to every signal of the learning
  /// samples (q, qd, the velocity's difference quotient and the torque), against sensor noise,
  /// which the difference quotient amplifies by 1/dt; 0 (the default): none, the exact pairing.
  double sample_cutoff_hz = 0.0;
};

/// tau = Y_b(q, qd, qd_r, qdd_r) theta_hat + f(x_ctrl) - K_D s, where theta_hat follows the
/// composite law (CompositeAdaptiveController) and f is a ResidualModel learning
/// tau - Y_b(x) theta_hat.
///
/// Each learn() pairs the measured torque with the period it was applied over: the sample is
/// x = [q_{k-1}; qd_{k-1}; (qd_k - qd_{k-1}) / dt] with the torque of that period (exact for a
/// simulator's explicit velocity step; with velocity noise the difference quotient amplifies
/// it by 1/dt). The parametric step comes first; the residual model then receives the change of
/// theta_hat since its last sample (its consistency transform) and the sample with the target
/// computed from the new estimate, the order of docs/algorithms.md §8. With
/// options.sample_cutoff_hz > 0 the sample's signals are low-pass filtered first (each with the
/// same filter, so that their lags agree). The first learning tick
/// after reset() or after learning was off has no previous state: only the parametric part
/// learns, and its change is handed on with the next sample.
class SemiParametricController : public Controller {
 public:
  /// Takes ownership of `residual`, whose inputs() must be nq + 2 nv (x = [q; qd; qdd]),
  /// outputs() nv and parameters() base.size().
  /// @throws InvalidArgumentError for a null or mismatched residual model, and everything
  ///         CompositeAdaptiveController's constructor throws.
  SemiParametricController(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                           const TrackingGains& gains, std::unique_ptr<learning::ResidualModel> residual,
                           const SemiParametricOptions& options = {});

  /// "semi_parametric_" followed by the residual model's name.
  std::string name() const override { return "semi_parametric_" + residual_->name(); }
  /// The parametric estimate back to its start, the residual model untrained.
  void reset() override;
  /// The torque of the class comment. Shapes as Controller::compute(); no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity.
  const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) override;
  /// One learning step (parametric, then the residual model), or with learning off only the
  /// filters and the previous state advance. No allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity,
  ///         InvalidArgumentError if there was no compute() since the last learn() or reset().
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) override;

  /// The base-parameter estimate theta_hat.
  const Eigen::VectorXd& parameters() const override { return parametric_.parameters(); }
  /// The base parameters' names.
  const std::vector<std::string>& parameter_names() const override { return parametric_.parameter_names(); }

  /// The parametric part (its gain, prediction error, filters).
  const CompositeAdaptiveController& parametric() const { return parametric_; }
  /// The residual model.
  const learning::ResidualModel& residual_model() const { return *residual_; }
  /// f(x_ctrl) of the last compute() (size nv).
  const Eigen::VectorXd& residual_prediction() const { return residual_torque_; }
  /// The settings.
  const SemiParametricOptions& options() const { return options_; }

 private:
  CompositeAdaptiveController parametric_;
  std::unique_ptr<learning::ResidualModel> residual_;
  SemiParametricOptions options_;
  ParameterLayout layout_;
  std::vector<int> kept_;  // base.independent_columns(): Y_b = Y[:, kept_]
  Workspace ws_;
  Eigen::VectorXd residual_torque_, x_ctrl_, x_sample_, theta_before_, pending_dtheta_;
  Eigen::VectorXd q_previous_, qd_previous_;
  Eigen::VectorXd tau_sample_;  // the sample's torque (filtered with the sample)
  double sample_pole_ = 0.0;    // a of y <- a y + (1 - a) u; 0 without the filter
  Eigen::MatrixXd Y_b_;
  bool have_previous_ = false;
  long samples_filtered_ = 0;  // samples since the filter started
};

}  // namespace ardl::control
