#include "ardl/control/semi_parametric_controller.hpp"

#include <cmath>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/regressors/regressors.hpp"

namespace ardl::control {

namespace {

constexpr const char* kWho = "SemiParametricController";

[[noreturn]] void throw_invalid(const std::string& what, const Model& model) {
  throw InvalidArgumentError(std::string(kWho) + "(): " + what + " (model \"" + model.name() + "\")");
}

/// The residual model, checked against the robot before anything is built around it.
std::unique_ptr<learning::ResidualModel> checked(std::unique_ptr<learning::ResidualModel> residual,
                                                 const Model& model, const BaseParameters& base) {
  // The learning samples low-pass filter q coordinate by coordinate, which does not keep a
  // quaternion unit (nor q and -q apart).
  if (model.has_multi_dof_joints())
    detail::throw_multi_dof_unsupported(
        kWho, model, "filters its samples' q coordinate by coordinate, which needs single-coordinate joints");
  if (!residual) throw_invalid("the residual model is null", model);
  const auto expect = [&](const char* what, int actual, int expected, const char* formula) {
    if (actual != expected)
      throw_invalid(std::string("the residual model's ") + what + "() is " + std::to_string(actual) +
                        ", expected " + std::to_string(expected) + " (" + formula + ")",
                    model);
  };
  expect("inputs", residual->inputs(), model.nq() + 2 * model.nv(), "nq + 2 nv: x = [q; qd; qdd]");
  expect("outputs", residual->outputs(), model.nv(), "nv");
  expect("parameters", residual->parameters(), base.size(), "base.size()");
  return residual;
}

}  // namespace

SemiParametricController::SemiParametricController(const Model& model, const ParameterLayout& layout,
                                                   const BaseParameters& base, const TrackingGains& gains,
                                                   std::unique_ptr<learning::ResidualModel> residual,
                                                   const SemiParametricOptions& options)
    : Controller(model, gains, kWho),
      parametric_(model, layout, base, gains, options.composite),
      residual_(checked(std::move(residual), model, base)),
      options_(options), layout_(layout), kept_(base.independent_columns()), ws_(model, layout) {
  const int nq = model.nq(), nv = model.nv();
  if (!(options.sample_cutoff_hz >= 0.0 && std::isfinite(options.sample_cutoff_hz)))
    throw_invalid("options.sample_cutoff_hz is " + std::to_string(options.sample_cutoff_hz) +
                      ", expected >= 0 and finite",
                  model);
  sample_pole_ = options.sample_cutoff_hz > 0.0
                     ? std::exp(-2.0 * M_PI * options.sample_cutoff_hz * options.composite.dt) : 0.0;
  tau_sample_ = Eigen::VectorXd::Zero(nv);
  ws_.set_check_finite(false);  // compute() and learn() check their arguments
  residual_torque_ = Eigen::VectorXd::Zero(nv);
  x_ctrl_ = x_sample_ = Eigen::VectorXd::Zero(nq + 2 * nv);
  theta_before_ = pending_dtheta_ = Eigen::VectorXd::Zero(base.size());
  q_previous_ = Eigen::VectorXd::Zero(nq);
  qd_previous_ = Eigen::VectorXd::Zero(nv);
  Y_b_ = Eigen::MatrixXd::Zero(nv, base.size());
  reset();
}

void SemiParametricController::reset() {
  clear_tracking();
  parametric_.reset();
  residual_->reset();
  residual_torque_.setZero();
  pending_dtheta_.setZero();
  have_previous_ = false;
  samples_filtered_ = 0;
}

const Eigen::VectorXd& SemiParametricController::compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                         const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                                         const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  check_compute_arguments("SemiParametricController::compute", t, q, qd, q_d, qd_d, qdd_d);
  track(q, qd, q_d, qd_d, qdd_d);
  parametric_.set_learning(learning_);
  parametric_.compute(t, q, qd, q_d, qd_d, qdd_d);
  const int nq = model_.nq(), nv = model_.nv();
  if (options_.control_input == ResidualInput::Measured) {
    x_ctrl_.head(nq) = q;
    x_ctrl_.segment(nq, nv) = qd;
    x_ctrl_.tail(nv) = qdd_r_;
  } else {
    x_ctrl_.head(nq) = q_d;
    x_ctrl_.segment(nq, nv) = qd_d;
    x_ctrl_.tail(nv) = qdd_d;
  }
  residual_->predict(x_ctrl_, residual_torque_);
  feedforward_ = parametric_.feedforward() + residual_torque_;
  finish_compute();
  return torque_;
}

void SemiParametricController::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("SemiParametricController::learn", tau_measured);
  finish_learn();
  theta_before_ = parametric_.parameters();
  parametric_.learn(tau_measured);
  if (learning_) {
    pending_dtheta_ += parametric_.parameters() - theta_before_;
    if (have_previous_) {
      const int nq = model_.nq(), nv = model_.nv();
      const double dt = options_.composite.dt, a = sample_pole_;
      if (samples_filtered_ == 0 || a == 0.0) {  // the raw sample (or the filter's start)
        x_sample_.head(nq) = q_previous_;
        x_sample_.segment(nq, nv) = qd_previous_;
        x_sample_.tail(nv) = (qd_ - qd_previous_) / dt;
        tau_sample_ = tau_measured;
      } else {
        x_sample_.head(nq) = a * x_sample_.head(nq) + (1.0 - a) * q_previous_;
        x_sample_.segment(nq, nv) = a * x_sample_.segment(nq, nv) + (1.0 - a) * qd_previous_;
        x_sample_.tail(nv) = a * x_sample_.tail(nv) + ((1.0 - a) / dt) * (qd_ - qd_previous_);
        tau_sample_ = a * tau_sample_ + (1.0 - a) * tau_measured;
      }
      ++samples_filtered_;
      const Eigen::MatrixXd& Y = inverse_dynamics_regressor(model_, ws_, layout_, x_sample_.head(nq),
                                                            x_sample_.segment(nq, nv), x_sample_.tail(nv));
      for (std::size_t i = 0; i < kept_.size(); ++i) Y_b_.col(static_cast<Eigen::Index>(i)) = Y.col(kept_[i]);
      residual_->learn(x_sample_, tau_sample_, Y_b_, parametric_.parameters(), pending_dtheta_);
      pending_dtheta_.setZero();
    }
  }
  // The next sample starts at this tick's state; with learning off there is no sample to pair.
  q_previous_ = q_;
  qd_previous_ = qd_;
  have_previous_ = learning_;
  if (!learning_) samples_filtered_ = 0;  // the filter starts again with the next sample
}

}  // namespace ardl::control
