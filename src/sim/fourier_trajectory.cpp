#include "ardl/sim/trajectory.hpp"

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "ardl/core/errors.hpp"
#include "ardl/model/configuration.hpp"
#include "../model/check_inputs.hpp"

namespace ardl::sim {
namespace {

bool positive(double x) { return x > 0.0 && !std::isnan(x); }

/// A joint's quaternion in q: (x, y, z, w), Eigen's coefficient order.
using QuaternionView = Eigen::Map<Eigen::Quaterniond>;
using ConstQuaternionView = Eigen::Map<const Eigen::Quaterniond>;

/// The centre with the quaternions of spherical and floating joints rescaled to unit norm
/// (after check_quaternions: off by at most kQuaternionNormTolerance); angles stay as given.
Eigen::VectorXd unit_quaternions(const Model& model, Eigen::VectorXd c) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    if (J.single_dof()) continue;
    QuaternionView(c.data() + J.idx_q() + (J.type() == JointType::Floating ? 3 : 0)).normalize();
  }
  return c;
}

}  // namespace

FourierTrajectory::FourierTrajectory(const Model& model, const FourierTrajectoryOptions& o) {
  const char* fn = "FourierTrajectory";
  if (!(positive(o.period) && std::isfinite(o.period)) || o.harmonics < 1 ||
      !(positive(o.position_margin) && o.position_margin <= 1.0) ||
      !(positive(o.velocity_margin) && o.velocity_margin <= 1.0) || !positive(o.max_amplitude))
    throw InvalidArgumentError(std::string(fn) + ": period > 0, harmonics >= 1, margins in (0, 1] " +
                               "and max_amplitude > 0 required");
  const int K = o.harmonics;
  const Eigen::VectorXd lower = model.lower_position_limits(), upper = model.upper_position_limits(),
                        vmax = model.velocity_limits();
  if (o.center.size() != 0 && o.center.size() != model.nq())
    throw DimensionError(std::string(fn) + ": center has size " + std::to_string(o.center.size()) +
                         ", expected nq = " + std::to_string(model.nq()));
  if (o.center.size() && !o.center.allFinite())
    throw InvalidArgumentError(std::string(fn) + ": center has a NaN or infinite entry");
  if (o.center.size()) detail::check_quaternions(fn, "center", o.center.data(), model);
  set_joints(model);
  w0_ = 2.0 * M_PI / o.period;
  center_ = o.center.size() ? unit_quaternions(model, o.center) : neutral_configuration(model);
  amplitude_.resize(model.nv(), K);
  phase_.resize(model.nv(), K);
  // With a_k = s / k: sum_k |a_k| = s H_K and w0 sum_k k |a_k| = s w0 K.
  double harmonic_sum = 0.0;
  for (int k = 1; k <= K; ++k) harmonic_sum += 1.0 / k;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 2.0 * M_PI);
  auto set_series = [&](int i, double bound, const std::string& joint) {
    if (!std::isfinite(bound))
      throw InvalidArgumentError(std::string(fn) + ": joint " + joint + " has no position or " +
                                 "velocity limit: set max_amplitude");
    const double s = bound / harmonic_sum;
    for (int k = 0; k < K; ++k) {
      amplitude_(i, k) = s / (k + 1);
      phase_(i, k) = uniform(rng);
    }
  };
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointSlot& J = joints_[i];
    const std::string& joint = model.body(i).joint_name;
    if (!is_single_dof(J.type)) {
      // Three series per group (angular; linear): |rate| <= margin vmax / 3 on each keeps the sum
      // of the three, which bounds each body-frame velocity coordinate, within margin vmax.
      for (int group = 0; group < (J.type == JointType::Floating ? 2 : 1); ++group) {
        const int first = J.idx_v + 3 * group;
        const double v_group = vmax.segment<3>(first).minCoeff();
        const double bound = std::min(o.max_amplitude, o.velocity_margin * v_group * harmonic_sum / (3.0 * w0_ * K));
        for (int c = 0; c < 3; ++c) set_series(first + c, bound, joint);
      }
      continue;
    }
    const int iq = J.idx_q, iv = J.idx_v;
    const bool bounded = std::isfinite(lower[iq]) && std::isfinite(upper[iq]);
    const double c = o.center.size() ? o.center[iq] : (bounded ? 0.5 * (lower[iq] + upper[iq]) : 0.0);
    if (c <= lower[iq] || c >= upper[iq])
      throw InvalidArgumentError(std::string(fn) + ": the centre of joint " + joint +
                                 " is not strictly inside its position limits");
    center_[iq] = c;
    const double room = std::min(c - lower[iq], upper[iq] - c);  // inf for unlimited joints
    double bound = std::min(o.max_amplitude, o.position_margin * room);
    bound = std::min(bound, o.velocity_margin * vmax[iv] * harmonic_sum / (w0_ * K));
    set_series(iv, bound, joint);
  }
}

FourierTrajectory::FourierTrajectory(Eigen::VectorXd center, Eigen::MatrixXd amplitude,
                                     Eigen::MatrixXd phase, double w0)
    : center_(std::move(center)), amplitude_(std::move(amplitude)), phase_(std::move(phase)), w0_(w0) {
  if (amplitude_.rows() != center_.size() || phase_.rows() != center_.size() ||
      phase_.cols() != amplitude_.cols())
    throw DimensionError("FourierTrajectory: amplitude and phase must both be nv x K, nv = " +
                         std::to_string(center_.size()));
  if (!std::isfinite(w0) || !center_.allFinite() || !amplitude_.allFinite() || !phase_.allFinite())
    throw InvalidArgumentError("FourierTrajectory: coefficients and w0 must be finite");
  for (int i = 0; i < center_.size(); ++i) joints_.push_back({JointType::Revolute, i, i});
}

FourierTrajectory::FourierTrajectory(const Model& model, Eigen::VectorXd center, Eigen::MatrixXd amplitude,
                                     Eigen::MatrixXd phase, double w0)
    : center_(std::move(center)), amplitude_(std::move(amplitude)), phase_(std::move(phase)), w0_(w0) {
  const char* fn = "FourierTrajectory";
  if (center_.size() != model.nq() || amplitude_.rows() != model.nv() || phase_.rows() != model.nv() ||
      phase_.cols() != amplitude_.cols())
    throw DimensionError(std::string(fn) + ": center has size " + std::to_string(center_.size()) +
                         ", amplitude " + std::to_string(amplitude_.rows()) + " x " +
                         std::to_string(amplitude_.cols()) + ", phase " + std::to_string(phase_.rows()) +
                         " x " + std::to_string(phase_.cols()) + "; expected nq = " +
                         std::to_string(model.nq()) + " and nv x K with nv = " + std::to_string(model.nv()));
  if (!std::isfinite(w0) || !center_.allFinite() || !amplitude_.allFinite() || !phase_.allFinite())
    throw InvalidArgumentError(std::string(fn) + ": coefficients and w0 must be finite");
  detail::check_quaternions(fn, "center", center_.data(), model);
  center_ = unit_quaternions(model, std::move(center_));
  set_joints(model);
}

void FourierTrajectory::set_joints(const Model& model) {
  joints_.clear();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    joints_.push_back({J.type(), J.idx_q(), J.idx_v()});
  }
}

void FourierTrajectory::series(int i, double t, double& theta, double& rate, double& acceleration) const {
  theta = rate = acceleration = 0.0;
  for (int k = 0; k < amplitude_.cols(); ++k) {
    const double w = (k + 1) * w0_, arg = w * t + phase_(i, k);
    const double s = std::sin(arg), c = std::cos(arg), A = amplitude_(i, k);
    theta += A * s;
    rate += A * w * c;
    acceleration -= A * w * w * s;
  }
}

void FourierTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                                 Eigen::Ref<Eigen::VectorXd> qdd) const {
  if (q.size() != configuration_size() || qd.size() != size() || qdd.size() != size())
    throw DimensionError("FourierTrajectory::evaluate: q must have size " + std::to_string(configuration_size()) +
                         ", qd and qdd size " + std::to_string(size()));
  if (!std::isfinite(t)) throw NonFiniteError("FourierTrajectory::evaluate: t is " + std::to_string(t));
  for (const JointSlot& J : joints_) {
    if (is_single_dof(J.type)) {
      double p, v, a;
      series(J.idx_v, t, p, v, a);
      q[J.idx_q] = center_[J.idx_q] + p;
      qd[J.idx_v] = v;
      qdd[J.idx_v] = a;
      continue;
    }
    // R = exp(theta_x e_x) exp(theta_y e_y) exp(theta_z e_z), one factor at a time: with R' = R
    // R_k, the body velocity is w' = R_k^T w + e_k theta_k' and, as d(R_k^T)/dt = -[e_k
    // theta_k']x R_k^T, its rate is dw' = R_k^T dw - (e_k theta_k') x (R_k^T w) + e_k theta_k''.
    Eigen::Quaterniond Q = Eigen::Quaterniond::Identity();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      double theta, rate, acceleration;
      series(J.idx_v + k, t, theta, rate, acceleration);
      const Eigen::AngleAxisd turn(theta, Eigen::Vector3d::Unit(k));
      const Eigen::Matrix3d Rk = turn.toRotationMatrix();
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d w_turned = Rk.transpose() * w;
      dw = Rk.transpose() * dw - (rate * e).cross(w_turned) + acceleration * e;
      w = w_turned + rate * e;
      Q = Q * Eigen::Quaterniond(turn);
      R = R * Rk;
    }
    const bool floating = J.type == JointType::Floating;
    const int rotation_at = J.idx_q + (floating ? 3 : 0);
    const Eigen::Quaterniond Q_c = ConstQuaternionView(center_.data() + rotation_at);
    QuaternionView(q.data() + rotation_at) = (Q_c * Q).normalized();
    qd.segment<3>(J.idx_v) = w;
    qdd.segment<3>(J.idx_v) = dw;
    if (!floating) continue;
    // The origin moves by p in the centre's frame: position p_c + R_c p, linear body velocity
    // R^T p', whose rate is R^T p'' - w x (R^T p').
    Eigen::Vector3d p, dp, ddp;
    for (int k = 0; k < 3; ++k) series(J.idx_v + 3 + k, t, p[k], dp[k], ddp[k]);
    q.segment<3>(J.idx_q) = center_.segment<3>(J.idx_q) + Q_c * p;
    const Eigen::Vector3d v = R.transpose() * dp;
    qd.segment<3>(J.idx_v + 3) = v;
    qdd.segment<3>(J.idx_v + 3) = R.transpose() * ddp - w.cross(v);
  }
}

Eigen::VectorXd FourierTrajectory::position_bound() const { return amplitude_.cwiseAbs().rowwise().sum(); }

Eigen::VectorXd FourierTrajectory::velocity_bound() const {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(size());
  for (int k = 0; k < amplitude_.cols(); ++k) b += (k + 1) * w0_ * amplitude_.col(k).cwiseAbs();
  for (const JointSlot& J : joints_) {
    if (is_single_dof(J.type)) continue;
    for (int group = 0; group < (J.type == JointType::Floating ? 2 : 1); ++group) {
      const int first = J.idx_v + 3 * group;
      b.segment<3>(first).setConstant(b.segment<3>(first).sum());
    }
  }
  return b;
}

}  // namespace ardl::sim
