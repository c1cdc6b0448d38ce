// Direct adaptive control of Slotine & Li (1987), docs/algorithms.md §5.1.
#pragma once

#include "ardl/control/adaptive_controller.hpp"

namespace ardl::control {

/// Settings of DirectAdaptiveController.
struct DirectAdaptiveOptions {
  /// Control period in s (the Euler step of the adaptation law); positive and finite.
  double dt = 1e-3;
  /// Adaptation gain Gamma = gamma 1 when gamma_diagonal is empty (positive and finite).
  double gamma = 1.0;
  /// Gamma = diag(gamma_diagonal), size base.size(), every entry positive. Base parameters have
  /// mixed units (kg m, kg m^2, ...): per-parameter gains balance their convergence rates.
  Eigen::VectorXd gamma_diagonal;
  /// theta_hat at construction and after reset(), size base.size(); empty: zero (as in the
  /// paper's experiments; clipped into the box if zero lies outside it).
  Eigen::VectorXd initial_estimate;
  ///@{
  /// Box projection (docs/algorithms.md §5.1(a)): each empty, or size base.size() with -inf / +inf
  /// for an unbounded side (lower <= upper, no NaN). The estimate is clipped into [lower, upper]
  /// after every step.
  Eigen::VectorXd lower_bound, upper_bound;
  ///@}
};

/// tau = Y_b(q, qd, qd_r, qdd_r) theta_hat - K_D s, and per learn() with learning on
/// @code{.unparsed}
///   theta_hat <- clip(theta_hat - dt Gamma Y_b^T s),
/// @endcode
/// with Y_b^T s at the state and reference of the last compute() (O(n), no Y_b formed). The
/// estimate of compute() k is the one before learn() k: control first, then learning.
///
/// Stability (Slotine & Li 1987): with theta_err = theta_hat - theta_b and
/// V = s^T M s / 2 + theta_err^T Gamma^{-1} theta_err / 2, the continuous law gives
/// dV/dt = -s^T K_D s <= 0. The discrete law keeps V non-increasing up to O(dt) (Euler steps of
/// the adaptation and a torque held over each period). Box projection with a diagonal Gamma keeps
/// this property when the true theta_b lies in the box: clipping a coordinate moves the estimate
/// towards the true value in the Gamma^{-1} norm, so V can only decrease further. Parameters
/// converge only under persistent excitation of Y_b along the trajectory.
///
/// Physical consistency of the estimate (pseudo-inertias positive definite) is not enforced: the
/// estimate is in base coordinates, which have no per-body meaning; a consistent projection needs
/// the full parameters (BaseParameters::full_parameters with a prior) and a per-step semidefinite
/// problem, not provided here.
class DirectAdaptiveController : public AdaptiveController {
 public:
  /// Copies the model, layout and base parameters and sizes every buffer; theta_hat starts at
  /// the initial estimate.
  /// @throws DimensionError if layout or base does not fit the model or an option vector (or
  ///         the gains) has the wrong size; InvalidArgumentError for a dt, adaptation gain or
  ///         tracking gain not positive and finite, a box with lower > upper or NaN, an initial
  ///         estimate outside its box; NonFiniteError for a non-finite initial estimate.
  DirectAdaptiveController(const Model& model, const ParameterLayout& layout,
                           const BaseParameters& base, const TrackingGains& gains,
                           const DirectAdaptiveOptions& options = {});

  /// "direct_adaptive".
  std::string name() const override { return "direct_adaptive"; }
  /// theta_hat back to the initial estimate, outputs and adaptation_direction() zero. No
  /// allocation.
  void reset() override;
  /// The adaptation step; tau_measured is checked but not used (the direct law needs no torque).
  /// With learning off only the checks run. O(n) (O(b) when compute() ran with learning on and
  /// left Y_b^T s), no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity,
  ///         InvalidArgumentError if there was no compute() since the last learn() or reset().
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) override;

  /// diag(Gamma), size base.size().
  const Eigen::VectorXd& adaptation_gain() const { return gamma_; }
  /// Y_b^T s of the last learning step (zero before the first).
  const Eigen::VectorXd& adaptation_direction() const { return direction_; }
  /// The options as given at construction.
  const DirectAdaptiveOptions& options() const { return options_; }

 private:
  DirectAdaptiveOptions options_;
  Eigen::VectorXd gamma_, direction_;
};

}  // namespace ardl::control
