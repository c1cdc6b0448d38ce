#include "ardl/control/controller.hpp"

#include <cmath>
#include <sstream>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"

namespace ardl::control {

TrackingGains TrackingGains::uniform(int nv, double lambda, double kd) {
  if (nv < 0) throw InvalidArgumentError("TrackingGains::uniform(): nv is " + std::to_string(nv));
  ardl::detail::check_positive_finite("TrackingGains::uniform", "lambda", lambda);
  ardl::detail::check_positive_finite("TrackingGains::uniform", "kd", kd);
  return {Eigen::VectorXd::Constant(nv, lambda), Eigen::VectorXd::Constant(nv, kd)};
}

namespace {

void check_positive_gains(const char* who, const char* argument, const Eigen::VectorXd& x,
                          const Model& model) {
  detail::check_size(who, argument, x.size(), model.nv(), "model.nv()", model);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0 && std::isfinite(x[i]))) {
      std::ostringstream s;
      s << who << "(): " << argument << "[" << i << "] is " << x[i]
        << ", expected positive and finite (model \"" << model.name() << "\")";
      throw InvalidArgumentError(s.str());
    }
  }
}

}  // namespace

Controller::Controller(const Model& model, const TrackingGains& gains, const char* who)
    : model_(model), gains_(gains) {
  // The tracking errors q_d - q and the laws built on them are those of single-coordinate joints.
  if (model.has_multi_dof_joints()) detail::throw_multi_dof_unsupported(who, model);
  check_positive_gains(who, "gains.lambda", gains.lambda, model);
  check_positive_gains(who, "gains.kd", gains.kd, model);
  const int n = model.nv();
  torque_ = feedforward_ = feedback_ = s_ = e_ = Eigen::VectorXd::Zero(n);
  q_ = Eigen::VectorXd::Zero(model.nq());
  qd_ = qd_r_ = qdd_r_ = Eigen::VectorXd::Zero(n);
}

void Controller::check_compute_arguments(const char* function, double t,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_d) const {
  const Model& m = model_;
  detail::check_size(function, "q", q.size(), m.nq(), "model.nq()", m);
  detail::check_size(function, "qd", qd.size(), m.nv(), "model.nv()", m);
  detail::check_size(function, "q_d", q_d.size(), m.nq(), "model.nq()", m);
  detail::check_size(function, "qd_d", qd_d.size(), m.nv(), "model.nv()", m);
  detail::check_size(function, "qdd_d", qdd_d.size(), m.nv(), "model.nv()", m);
  if (!std::isfinite(t)) {
    std::ostringstream s;
    s << function << "(): t is " << t << " (model \"" << m.name() << "\")";
    throw NonFiniteError(s.str());
  }
  detail::check_finite(function, "q", q, m);
  detail::check_finite(function, "qd", qd, m);
  detail::check_finite(function, "q_d", q_d, m);
  detail::check_finite(function, "qd_d", qd_d, m);
  detail::check_finite(function, "qdd_d", qdd_d, m);
}

void Controller::check_learn_argument(const char* function,
                                      const Eigen::Ref<const Eigen::VectorXd>& tau_measured) const {
  detail::check_size(function, "tau_measured", tau_measured.size(), model_.nv(), "model.nv()",
                     model_);
  detail::check_finite(function, "tau_measured", tau_measured, model_);
  if (!awaiting_learn_)
    throw InvalidArgumentError(std::string(function) +
                               "(): no compute() since the last learn() or reset(): each learning "
                               "step needs the state of a new compute() (model \"" +
                               model_.name() + "\")");
}

void Controller::track(const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                       const Eigen::Ref<const Eigen::VectorXd>& q_d,
                       const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                       const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  const auto lambda = gains_.lambda.array();
  q_ = q;
  qd_ = qd;
  e_ = q - q_d;
  qd_r_ = (qd_d.array() - lambda * e_.array()).matrix();
  qdd_r_ = (qdd_d.array() - lambda * (qd - qd_d).array()).matrix();
  s_ = qd - qd_r_;
  feedback_ = (-gains_.kd.array() * s_.array()).matrix();
}

void Controller::finish_compute() {
  torque_ = feedforward_ + feedback_;
  awaiting_learn_ = true;
}

void Controller::clear_tracking() {
  for (Eigen::VectorXd* x : {&torque_, &feedforward_, &feedback_, &s_, &e_, &q_, &qd_, &qd_r_, &qdd_r_})
    x->setZero();
  awaiting_learn_ = false;
}

void Controller::learn(const Eigen::Ref<const Eigen::VectorXd>& tau_measured) {
  check_learn_argument("Controller::learn", tau_measured);
  finish_learn();
}

}  // namespace ardl::control
