// Composite adaptive control of Slotine & Li (1989) with bounded-gain forgetting,
// docs/algorithms.md §5.2.
#pragma once

#include <limits>

#include <Eigen/Cholesky>

#include "ardl/control/adaptive_controller.hpp"
#include "ardl/regressors/filtered_regressor.hpp"

namespace ardl::control {

/// Which adaptation and gain law CompositeAdaptiveController runs.
enum class CompositeLaw {
  /// The textbook law of Slotine & Li (1989), docs/algorithms.md §5.2 (the default).
  SlotineLi,
  /// Compatibility with the paper's Listing 1 (docs/algorithms.md §5.2, last paragraph): on/off
  /// forgetting (none while the induced 1-norm of P exceeds k0, lambda0 otherwise), W_b^T W_b
  /// without R in the gain update, and the parameter step taken with the updated gain. No
  /// stability proof.
  ArdlListing1,
};

/// Settings of CompositeAdaptiveController.
struct CompositeAdaptiveOptions {
  /// Control period in s: the Euler step of both laws and the sample time of the filters.
  double dt = 1e-3;
  /// Cut-off of the first-order filters of the regressor and the torque, in Hz (FilteredRegressor).
  double cutoff_hz = 5.0;
  FilterStart filter_start = FilterStart::Exact;  ///< how the filters start (FilterStart)
  /// Initial gain P0 = p0 1 when p0_diagonal is empty (p0 positive and finite).
  double p0 = 1.0;
  /// P0 = diag(p0_diagonal) instead (size base.size(), every entry positive and finite).
  Eigen::VectorXd p0_diagonal;
  /// Prediction-error weight R = r 1 when r_diagonal is empty (r positive and finite).
  double r = 1.0;
  /// R = diag(r_diagonal) instead (size nv, every entry positive and finite).
  Eigen::VectorXd r_diagonal;
  /// Bounded-gain forgetting lambda = lambda0 max(0, 1 - ||P|| / k0), in 1/s (non-negative and
  /// finite). The defaults (lambda0 = 0) forget nothing: P only shrinks. Needs ||P0|| < k0 and
  /// lambda0 dt < 1.
  double lambda0 = 0.0;
  /// The bound on ||P|| of the forgetting, positive (+infinity: no bound); the SlotineLi law
  /// needs ||P0|| = max(P0) < k0.
  double k0 = std::numeric_limits<double>::infinity();
  /// As DirectAdaptiveOptions: empty initial estimate = zero; box bounds empty or size base.size().
  Eigen::VectorXd initial_estimate;
  ///@{
  /// Box projection as DirectAdaptiveOptions::lower_bound: each empty or of size base.size()
  /// (-inf / +inf for an unbounded side); the estimate is clipped after every step.
  Eigen::VectorXd lower_bound, upper_bound;
  ///@}
  CompositeLaw law = CompositeLaw::SlotineLi;  ///< the adaptation and gain law
};

/// tau = Y_b(q, qd, qd_r, qdd_r) theta_hat - K_D s, and per learn(tau_measured):
/// @code{.unparsed}
///   W_b, tau_f   <- FilteredRegressor::update(q, qd), filter_torque(tau_measured)
///   e            =  W_b theta_hat - tau_f                       (prediction error)
///   lambda       =  lambda0 max(0, 1 - ||P|| / k0)
///   theta_hat    <- clip(theta_hat - dt P (Y_b^T s + W_b^T R e))
///   P^{-1}       <- alpha P^{-1} + dt W_b^T R W_b,  alpha = 1 - lambda dt
/// @endcode
/// (estimate and gain only with learning on; the filters and e always). The gain is updated
/// through Woodbury, P <- [P - P W_b^T ((c R)^{-1} + W_b P W_b^T)^{-1} W_b P] / alpha with
/// c = dt / alpha: one nv x nv Cholesky factorisation, no b x b inverse, and P is exactly
/// symmetric after every step (each entry is computed by the operations of its mirror image).
/// Cost per step O(nv b^2) (b = base.size()), no allocation.
///
/// ||P|| is the spectral norm, estimated by one warm-started power-iteration step per tick on the
/// slowly changing P (max(||P v||, max_i P_ii) with ||v|| = 1): a lower bound that tracks the
/// norm closely. With ||P0|| < k0 the forgetting keeps ||P|| <= k0 (Slotine & Li 1991, §8.7);
/// an underestimate could let ||P|| pass k0 by about the estimate's error (not seen in the tests:
/// at most 0.998 k0 with lambda0 = 20 / s).
///
/// Stability: with V = s^T M s / 2 + theta_err^T P^{-1} theta_err / 2 the continuous law gives
/// dV/dt = -s^T K_D s - e_w^T R e_w / 2 - lambda theta_err^T P^{-1} theta_err / 2 <= 0
/// (e_w = W_b theta_err), and under persistent excitation exponential convergence. Box
/// projection here clips coordinates: that is the projection in the Euclidean metric, not in
/// the P^{-1} metric that keeps V non-increasing, so with a non-diagonal P it can raise V; use
/// it as a safeguard (it keeps the estimate bounded), not as part of the proof. Physical
/// consistency of the estimate is not enforced (see DirectAdaptiveController).
class CompositeAdaptiveController : public AdaptiveController {
 public:
  /// Copies the model, layout and base parameters and sizes every buffer of a learning step
  /// (O(b^2 + nv^2 + nv b)); then as after reset(): theta_hat = the initial estimate, P = P0.
  /// @throws DimensionError if layout or base does not fit the model or an option vector (or
  ///         the gains) has the wrong size; InvalidArgumentError for gains, dt, cut-off, p0 or r
  ///         (or an entry of their diagonals) not positive and finite, a negative or non-finite
  ///         lambda0, a k0 not positive, lambda0 dt >= 1, ||P0|| >= k0 (SlotineLi law), a bad
  ///         box or initial estimate outside it; NonFiniteError for a non-finite initial
  ///         estimate.
  CompositeAdaptiveController(const Model& model, const ParameterLayout& layout,
                              const BaseParameters& base, const TrackingGains& gains,
                              const CompositeAdaptiveOptions& options = {});

  /// "composite_adaptive".
  std::string name() const override { return "composite_adaptive"; }
  /// theta_hat back to the initial estimate, P = P0, the filters emptied, outputs and the
  /// prediction error zero, ||P|| estimate = max(P0), lambda = 0. No allocation.
  void reset() override;
  /// One step of the law above with the torque measured over the interval that ended at the
  /// last compute()'s state (size nv): the filters always, the estimate and P only while
  /// learning. O(nv b^2), no allocation.
  /// @throws DimensionError for a wrong size, NonFiniteError for NaN or infinity,
  ///         InvalidArgumentError if there was no compute() since the last learn() or reset().
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) override;

  /// The gain P (b x b, symmetric positive definite), a copy: at nv <= 8 the SlotineLi law
  /// leaves each step's downdate of P pending and applies it in the next step's pass over P,
  /// which this applies to the copy.
  Eigen::MatrixXd gain() const;
  /// The estimate of ||P|| used by the last learning step (the spectral-norm estimate for
  /// SlotineLi, the induced 1-norm for ArdlListing1; max(P0) after reset()).
  double gain_norm() const { return gain_norm_; }
  /// The forgetting rate lambda (1/s) used by the last learning step (0 after reset()).
  double forgetting_rate() const { return lambda_; }
  /// e = W_b theta_hat - tau_f of the last learn() (with the estimate before its step; size nv).
  const Eigen::VectorXd& prediction_error() const { return prediction_error_; }
  /// The filters of W_b and tau_f (in base coordinates).
  const FilteredRegressor& filtered_regressor() const { return filter_; }
  /// The options as given at construction.
  const CompositeAdaptiveOptions& options() const { return options_; }

 private:
  FilteredRegressor filter_;
  CompositeAdaptiveOptions options_;
  Eigen::VectorXd p0_, r_;
  Eigen::MatrixXd P_;  // the gain, or the gain before the pending downdate
  bool pending_ = false;  // P = pending_scale_ (P_ - U_ U_^T)
  double pending_scale_ = 1.0;
  double gain_norm_ = 0.0, lambda_ = 0.0;
  // Scratch of a learning step, sized at construction.
  Eigen::VectorXd prediction_error_, weighted_error_, gradient_, step_, power_v_, inverse_diagonal_;
  Eigen::MatrixXd X_, PX_, U_, S_;
  Eigen::LLT<Eigen::MatrixXd> llt_;

  double induced_one_norm() const;
  void update_gain(double alpha, bool weighted, bool defer);
  void apply_pending_downdate(Eigen::MatrixXd& P) const;
};

}  // namespace ardl::control
