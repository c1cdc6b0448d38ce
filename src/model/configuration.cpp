#include "ardl/model/configuration.hpp"

#include <cmath>

#include "check_inputs.hpp"
#include "sampling_range.hpp"

namespace ardl {

namespace {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

/// x wrapped into [-pi, pi).
double wrapped_angle(double x) {
  const double turn = 2.0 * M_PI;
  const double w = x - turn * std::floor((x + M_PI) / turn);
  return w >= M_PI ? w - turn : w;  // rounding can land on +pi
}

void check_configuration(const char* fn, const char* name, const VectorRef& q, const Model& model) {
  detail::check_size(fn, name, q.size(), model.nq(), "model.nq()", model);
  detail::check_finite(fn, name, q, model);
}

void check_velocity(const char* fn, const char* name, const VectorRef& v, const Model& model) {
  detail::check_size(fn, name, v.size(), model.nv(), "model.nv()", model);
  detail::check_finite(fn, name, v, model);
}

}  // namespace

Eigen::VectorXd neutral_configuration(const Model& model) { return Eigen::VectorXd::Zero(model.nq()); }

void integrate_into(const Model& model, const VectorRef& q, const VectorRef& v, double dt,
                    Eigen::Ref<Eigen::VectorXd> q_out) {
  const char* fn = "integrate";
  check_configuration(fn, "q", q, model);
  check_velocity(fn, "v", v, model);
  if (!std::isfinite(dt)) detail::throw_invalid_value(fn, "dt", dt, "finite");
  detail::check_size(fn, "q_out", q_out.size(), model.nq(), "model.nq()", model);
  for (const JointModel& joint : model.joint_models()) {
    const int iq = joint.idx_q(), iv = joint.idx_v();
    switch (joint.type()) {
      case JointType::Revolute:
      case JointType::Continuous:
      case JointType::Prismatic:
      case JointType::Fixed:
        q_out[iq] = q[iq] + v[iv] * dt;
        break;
    }
  }
}

Eigen::VectorXd integrate(const Model& model, const VectorRef& q, const VectorRef& v, double dt) {
  Eigen::VectorXd out(model.nq());
  integrate_into(model, q, v, dt, out);
  return out;
}

void difference_into(const Model& model, const VectorRef& q0, const VectorRef& q1,
                     Eigen::Ref<Eigen::VectorXd> v_out) {
  const char* fn = "difference";
  check_configuration(fn, "q0", q0, model);
  check_configuration(fn, "q1", q1, model);
  detail::check_size(fn, "v_out", v_out.size(), model.nv(), "model.nv()", model);
  for (const JointModel& joint : model.joint_models()) {
    const int iq = joint.idx_q(), iv = joint.idx_v();
    switch (joint.type()) {
      case JointType::Continuous:
        v_out[iv] = wrapped_angle(q1[iq] - q0[iq]);
        break;
      case JointType::Revolute:
      case JointType::Prismatic:
      case JointType::Fixed:
        v_out[iv] = q1[iq] - q0[iq];
        break;
    }
  }
}

Eigen::VectorXd difference(const Model& model, const VectorRef& q0, const VectorRef& q1) {
  Eigen::VectorXd out(model.nv());
  difference_into(model, q0, q1, out);
  return out;
}

Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& joint = model.joint_model(i);
    const detail::SamplingRange r = detail::sampling_range(model.body(i));
    std::uniform_real_distribution<double> window(r.lower, r.upper);
    switch (joint.type()) {
      case JointType::Continuous:
      case JointType::Revolute:
      case JointType::Prismatic:
      case JointType::Fixed:
        q[joint.idx_q()] = window(rng);
        break;
    }
  }
  return q;
}

Eigen::VectorXd normalize(const Model& model, const VectorRef& q) {
  check_configuration("normalize", "q", q, model);
  Eigen::VectorXd out = q;
  for (const JointModel& joint : model.joint_models())
    if (joint.type() == JointType::Continuous) out[joint.idx_q()] = wrapped_angle(q[joint.idx_q()]);
  return out;
}

}  // namespace ardl
