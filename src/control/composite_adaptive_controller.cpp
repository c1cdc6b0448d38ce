#include "ardl/control/composite_adaptive_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "adaptation_options.hpp"
#include "gain_kernels.hpp"
#include "ardl/core/errors.hpp"

namespace ardl::control {

namespace {

constexpr const char* kWho = "CompositeAdaptiveController";

/// The largest diagonal entry (0 for the empty matrix of a model without base parameters).
double largest_diagonal(const Eigen::MatrixXd& P) {
  return P.rows() > 0 ? P.diagonal().maxCoeff() : 0.0;
}

/// dt and the cut-off, checked before the filter is built from them.
const CompositeAdaptiveOptions& with_checked_periods(const CompositeAdaptiveOptions& o,
                                                     const Model& model) {
  ardl::detail::check_positive(kWho, "options.dt", o.dt, model);
  ardl::detail::check_positive(kWho, "options.cutoff_hz", o.cutoff_hz, model);
  return o;
}

[[noreturn]] void throw_invalid(const std::string& what, const Model& model) {
  throw InvalidArgumentError(std::string(kWho) + "(): " + what + " (model \"" + model.name() + "\")");
}

}  // namespace

CompositeAdaptiveController::CompositeAdaptiveController(const Model& model,
                                                         const ParameterLayout& layout,
                                                         const BaseParameters& base,
                                                         const TrackingGains& gains,
                                                         const CompositeAdaptiveOptions& options)
    : AdaptiveController(model, layout, base, gains, kWho, options.initial_estimate,
                         options.lower_bound, options.upper_bound),
      filter_(model, layout, base, with_checked_periods(options, model).cutoff_hz, options.dt,
              options.filter_start),
      options_(options), llt_(model.nv()) {
  const Eigen::Index b = base.size(), n = model.nv();
  p0_ = ardl::detail::positive_diagonal(kWho, "options.p0", options.p0, "options.p0_diagonal",
                                        options.p0_diagonal, b, "base.size()", model);
  r_ = ardl::detail::positive_diagonal(kWho, "options.r", options.r, "options.r_diagonal",
                                       options.r_diagonal, n, "model.nv()", model);
  if (!(options.lambda0 >= 0.0 && std::isfinite(options.lambda0)))
    throw_invalid("options.lambda0 is " + std::to_string(options.lambda0) +
                      ", expected non-negative and finite", model);
  if (!(options.k0 > 0.0))  // +inf allowed: no bound
    throw_invalid("options.k0 is " + std::to_string(options.k0) + ", expected positive", model);
  if (!(1.0 - options.lambda0 * options.dt > 0.0)) {
    std::ostringstream s;
    s << "alpha = 1 - options.lambda0 * options.dt = " << 1.0 - options.lambda0 * options.dt
      << ", expected positive (lambda0 < 1 / dt)";
    throw_invalid(s.str(), model);
  }
  // ||P0|| of the diagonal P0 is its largest entry; the bound k0 holds only if it starts below.
  const double p0_norm = b > 0 ? p0_.maxCoeff() : 0.0;
  if (options.law == CompositeLaw::SlotineLi && !(p0_norm < options.k0)) {
    std::ostringstream s;
    s << "||P0|| = " << p0_norm << " is not below options.k0 = " << options.k0;
    throw_invalid(s.str(), model);
  }

  prediction_error_ = weighted_error_ = Eigen::VectorXd::Zero(n);
  gradient_ = step_ = power_v_ = Eigen::VectorXd::Zero(b);
  P_ = Eigen::MatrixXd::Zero(b, b);
  X_ = PX_ = Eigen::MatrixXd::Zero(b, n + 2);
  U_ = Eigen::MatrixXd::Zero(b, n);
  S_ = Eigen::MatrixXd::Zero(n, n);
  inverse_diagonal_ = Eigen::VectorXd::Zero(n);
  llt_.compute(Eigen::MatrixXd::Identity(n, n));  // sizes the factor's storage once
  reset();
}

void CompositeAdaptiveController::reset() {
  restart();
  filter_.reset();
  P_.setZero();
  P_.diagonal() = p0_;
  pending_ = false;
  // Power iteration starts on the largest diagonal entry's axis: exact for the diagonal P0.
  Eigen::Index top = 0;
  gain_norm_ = p0_.size() > 0 ? p0_.maxCoeff(&top) : 0.0;
  power_v_.setZero();
  if (p0_.size() > 0) power_v_[top] = 1.0;
  lambda_ = 0.0;
  prediction_error_.setZero();
}

double CompositeAdaptiveController::induced_one_norm() const {
  return P_.rows() > 0 ? P_.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
}

/// P <- [P - U U^T] / alpha with U U^T = P W^T S^{-1} W P, S = (c R)^{-1} + W P W^T = L L^T,
/// U = (P W^T) L^{-T}, from X_ = [W^T ...] and PX_ = P X_ of the step. P stays exactly symmetric
/// (see scaled_downdate). R = 1 when `weighted` is false. With `defer`, the downdate is left
/// pending in U_ (fused into the next step's product, see learn()) when nv is small enough for
/// the fused kernel.
void CompositeAdaptiveController::update_gain(double alpha, bool weighted, bool defer) {
  const int n = static_cast<int>(S_.rows()), b = static_cast<int>(P_.rows());
  const double c = options_.dt / alpha;
  // S = W (P W^T) + (c R)^{-1}
  ardl::detail::symmetric_cross_product(b, n, X_.data(), X_.rows(), PX_.data(), PX_.rows(), S_);
  if (weighted)
    S_.diagonal().array() += 1.0 / (c * r_.array());
  else
    S_.diagonal().array() += 1.0 / c;
  llt_.compute(S_);
  // S is positive definite while P is; a failed factorisation (P degraded by rounding) leaves P
  // as it was rather than writing a non-finite gain.
  if (llt_.info() != Eigen::Success) return;
  ardl::detail::solve_transposed_lower_from_right(b, n, llt_.matrixLLT(), PX_.data(), PX_.rows(),
                                                  U_.data(), U_.rows(), inverse_diagonal_.data());
  if (defer && n <= ardl::detail::kFusedDowndateColumns) {
    pending_scale_ = 1.0 / alpha;
    pending_ = true;
  } else {
    ardl::detail::scaled_downdate(P_, U_, 1.0 / alpha);
  }
}

void CompositeAdaptiveController::apply_pending_downdate(Eigen::MatrixXd& P) const {
  if (pending_) ardl::detail::scaled_downdate(P, U_, pending_scale_);
}

Eigen::MatrixXd CompositeAdaptiveController::gain() const {
  Eigen::MatrixXd P = P_;
  apply_pending_downdate(P);
  return P;
}

void CompositeAdaptiveController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("CompositeAdaptiveController::learn", tau_measured);
  finish_learn();
  const Eigen::MatrixXd& W = filter_.update(q_, qd_);
  const Eigen::VectorXd& tau_f = filter_.filter_torque(tau_measured);
  const int n = static_cast<int>(W.rows()), b = static_cast<int>(W.cols());
  // X = [W^T, ...]: the columns every product of the step reads W from.
  X_.leftCols(n) = W.transpose();
  ardl::detail::columns_dot(b, n, X_.data(), b, theta_hat_.data(), prediction_error_.data());
  prediction_error_ -= tau_f;
  if (!learning_) return;

  // The adaptation direction Y_b^T s + W_b^T R e: its tracking and its prediction part.
  weighted_error_ = (r_.array() * prediction_error_.array()).matrix();
  const double dt = options_.dt;
  if (options_.law == CompositeLaw::SlotineLi) {
    // One pass over P_{k-1} for everything the step needs from it: X = [W^T, v, Y_b^T s], P X =
    // [P W^T (the gain update), P v (one power-iteration step from the last direction v),
    // P Y_b^T s]; the parameter step P (Y_b^T s + W^T R e) is the last column plus (P W^T) R e.
    X_.col(n) = power_v_;
    X_.col(n + 1) = tracking_direction();
    // The last step's downdate of P and the product in one pass over P when it is pending.
    if (pending_)
      ardl::detail::downdate_then_multiply(P_, U_, n, pending_scale_, X_, PX_);
    else
      ardl::detail::thin_product(P_, X_, n + 2, PX_);
    pending_ = false;
    // ||P v|| <= ||P|| for ||v|| = 1, and so is every diagonal entry of the positive definite
    // P: the larger of the two is the estimate, a lower bound that tracks the slowly moving P.
    const double pv = PX_.col(n).norm();
    if (pv > 0.0) power_v_ = PX_.col(n) / pv;
    gain_norm_ = std::max(pv, largest_diagonal(P_));
    lambda_ = options_.lambda0 * std::max(0.0, 1.0 - gain_norm_ / options_.k0);
    ardl::detail::add_columns_times(b, n, PX_.data(), b, weighted_error_.data(), PX_.col(n + 1).data(),
                                    step_.data());
    theta_hat_ -= dt * step_;
    update_gain(1.0 - lambda_ * dt, true, true);
  } else {
    ardl::detail::add_columns_times(b, n, X_.data(), b, weighted_error_.data(),
                                    tracking_direction().data(), gradient_.data());
    gain_norm_ = induced_one_norm();
    lambda_ = gain_norm_ > options_.k0 ? 0.0 : options_.lambda0;
    ardl::detail::thin_product(P_, X_, n, PX_);
    update_gain(1.0 - lambda_ * dt, false, false);
    step_.noalias() = P_ * gradient_;  // with the updated gain, as Listing 1
    theta_hat_ -= dt * step_;
  }
  clip_estimate();
}

}  // namespace ardl::control
