#include "ardl/control/controller.hpp"

#include <cmath>
#include <sstream>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/spatial/pose_exp.hpp"
#include "ardl/spatial/rotation.hpp"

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
  detail::check_quaternions(function, "q", q.data(), m);
  detail::check_quaternions(function, "q_d", q_d.data(), m);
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
  q_ = q;
  qd_ = qd;
  if (model_.has_multi_dof_joints()) {
    track_on_joints(q, qd, q_d, qd_d, qdd_d);
  } else {
    const auto lambda = gains_.lambda.array();
    e_ = q - q_d;
    qd_r_ = (qd_d.array() - lambda * e_.array()).matrix();
    qdd_r_ = (qdd_d.array() - lambda * (qd - qd_d).array()).matrix();
  }
  s_ = qd - qd_r_;
  feedback_ = (-gains_.kd.array() * s_.array()).matrix();
}

namespace {

Eigen::Quaterniond quaternion_at(const double* c) {  // (x, y, z, w) at c, normalised
  return Eigen::Quaterniond(c[3], c[0], c[1], c[2]).normalized();
}

}  // namespace

// A multi-coordinate joint's error lives on its group (docs/adaptive_control.md, "Floating and
// spherical joints"). With T_e = T_d^-1 T (R_e = R_d^T R for a spherical joint): e = log(T_e);
// the desired velocity moved into the body's frame, v_d' = Ad(T_e^-1) v_d, with its derivative
// a_d' = Ad(T_e^-1) a_d + v_d' x v (because dT_e/dt = T_e (v - v_d')^); de/dt = J_r(e)^-1 (v - v_d').
// Then qd_r = v_d' - Lambda e and qdd_r = a_d' - Lambda de/dt is its exact time derivative, and
// s = 0 gives de/dt = -Lambda e when Lambda is equal on the joint's coordinates (J_r(e) e = e).
void Controller::track_on_joints(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) {
  const Eigen::VectorXd& lambda = gains_.lambda;
  for (int i = 0; i < model_.num_bodies(); ++i) {
    const JointModel& J = model_.joint_model(i);
    const int iq = J.idx_q(), iv = J.idx_v(), n = J.nv();
    if (J.single_dof()) {
      e_[iv] = q[iq] - q_d[iq];
      qd_r_[iv] = qd_d[iv] - lambda[iv] * e_[iv];
      qdd_r_[iv] = qdd_d[iv] - lambda[iv] * (qd[iv] - qd_d[iv]);
      continue;
    }
    const bool floating = J.type() == JointType::Floating;
    const int rotation_at = iq + (floating ? 3 : 0);
    const Eigen::Quaterniond Q_d = quaternion_at(q_d.data() + rotation_at);
    const Eigen::Quaterniond Q_e = (Q_d.conjugate() * quaternion_at(q.data() + rotation_at)).normalized();
    Pose T_e;
    T_e.rotation = Q_e.toRotationMatrix();
    if (floating) T_e.translation = Q_d.conjugate() * (q.segment<3>(iq) - q_d.segment<3>(iq));
    const Transform to_body = Transform::from_pose(T_e.rotation, T_e.translation);  // Ad(T_e^-1)
    auto motion = [&](const Eigen::Ref<const Eigen::VectorXd>& x) {
      return floating ? Motion{x.segment<3>(iv), x.segment<3>(iv + 3)}
                      : Motion{x.segment<3>(iv), Eigen::Vector3d::Zero()};
    };
    const Motion v = motion(qd);
    const Motion v_d = to_body.apply(motion(qd_d));
    const Motion a_d = to_body.apply(motion(qdd_d)) + cross(v_d, v);
    Eigen::Matrix<double, 6, 1> e, e_rate;
    if (floating) {
      e = pose_log(T_e).vector();
      e_rate = pose_right_jacobian_inverse(Motion::from_vector(e)) * (v - v_d).vector();
    } else {
      e.head<3>() = quaternion_log(Q_e);
      e_rate.head<3>() = rotation_right_jacobian_inverse(e.head<3>()) * (v.angular - v_d.angular);
    }
    const Eigen::Matrix<double, 6, 1> vd = v_d.vector(), ad = a_d.vector();
    for (int k = 0; k < n; ++k) {
      e_[iv + k] = e[k];
      qd_r_[iv + k] = vd[k] - lambda[iv + k] * e[k];
      qdd_r_[iv + k] = ad[k] - lambda[iv + k] * e_rate[k];
    }
  }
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
