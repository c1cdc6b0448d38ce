#include "ardl/model/configuration.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "ardl/spatial/pose_exp.hpp"
#include "ardl/spatial/rotation.hpp"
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
  detail::check_quaternions(fn, name, q.data(), model);
}

/// The joint's quaternion in q (x, y, z, w at q[at..at + 3]), normalised.
Eigen::Quaterniond quaternion_at(const VectorRef& q, int at) {
  return Eigen::Quaterniond(q[at + 3], q[at], q[at + 1], q[at + 2]).normalized();
}

void store_quaternion(const Eigen::Quaterniond& r, Eigen::Ref<Eigen::VectorXd> q, int at) {
  q.segment<4>(at) = r.coeffs();  // Eigen's coefficient order is (x, y, z, w)
}

/// A floating joint's pose in q: rotation and position of the body frame in the joint frame.
Pose pose_at(const VectorRef& q, int at) {
  return {quaternion_at(q, at + 3).toRotationMatrix(), q.segment<3>(at)};
}

/// The joint's velocity coordinates as a body twist (Spherical: angular only).
Motion twist_at(const JointModel& joint, const VectorRef& v, double dt) {
  const int iv = joint.idx_v();
  if (joint.type() == JointType::Spherical) return {v.segment<3>(iv) * dt, Eigen::Vector3d::Zero()};
  return {v.segment<3>(iv) * dt, v.segment<3>(iv + 3) * dt};
}

void check_velocity(const char* fn, const char* name, const VectorRef& v, const Model& model) {
  detail::check_size(fn, name, v.size(), model.nv(), "model.nv()", model);
  detail::check_finite(fn, name, v, model);
}

}  // namespace

Eigen::VectorXd neutral_configuration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  for (const JointModel& joint : model.joint_models())
    if (!joint.single_dof()) q[joint.idx_q() + joint.nq() - 1] = 1.0;  // the identity quaternion's w
  return q;
}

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
      case JointType::Spherical:
        // R exp(w dt): the body-frame angular velocity turns the body about its own axes.
        store_quaternion((quaternion_at(q, iq) * quaternion_exp(v.segment<3>(iv) * dt)).normalized(),
                         q_out, iq);
        break;
      case JointType::Floating: {
        // T exp(xi dt): the body twist moves the body along its own axes (docs/conventions.md).
        // The rotation part of exp(xi dt) is exp(w dt), composed as quaternions so that the
        // quaternion moves continuously (no sign jump).
        const Eigen::Quaterniond r = quaternion_at(q, iq + 3);
        const Pose step = pose_exp(twist_at(joint, v, dt));
        q_out.segment<3>(iq) = q.segment<3>(iq) + r.toRotationMatrix() * step.translation;
        store_quaternion((r * quaternion_exp(v.segment<3>(iv) * dt)).normalized(), q_out, iq + 3);
        break;
      }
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
      case JointType::Spherical:
        v_out.segment<3>(iv) = quaternion_log(quaternion_at(q0, iq).conjugate() * quaternion_at(q1, iq));
        break;
      case JointType::Floating: {
        const Motion xi = pose_log(pose_at(q0, iq).inverse() * pose_at(q1, iq));
        v_out.segment<3>(iv) = xi.angular;
        v_out.segment<3>(iv + 3) = xi.linear;
        break;
      }
    }
  }
}

Eigen::VectorXd difference(const Model& model, const VectorRef& q0, const VectorRef& q1) {
  Eigen::VectorXd out(model.nv());
  difference_into(model, q0, q1, out);
  return out;
}

namespace {

void check_jacobian(const char* fn, const char* name, const Eigen::Ref<Eigen::MatrixXd>& J,
                    const Model& model) {
  if (J.rows() != model.nv() || J.cols() != model.nv())
    throw DimensionError(std::string(fn) + "(): " + name + " is " + std::to_string(J.rows()) + " x " +
                         std::to_string(J.cols()) + ", expected nv x nv = " + std::to_string(model.nv()) +
                         " x " + std::to_string(model.nv()) + " (model \"" + model.name() + "\")");
}

/// Ad(exp(xi)^-1), the motion transform into the frame moved by exp(xi) (6 x 6).
Eigen::Matrix<double, 6, 6> adjoint_of_inverse_exp(const Motion& xi) {
  const Pose E = pose_exp(xi);
  return Transform::from_pose(E.rotation, E.translation).matrix();
}

}  // namespace

void integrate_jacobians(const Model& model, const VectorRef& q, const VectorRef& v, double dt,
                         Eigen::Ref<Eigen::MatrixXd> J_q, Eigen::Ref<Eigen::MatrixXd> J_v) {
  const char* fn = "integrate_jacobians";
  check_configuration(fn, "q", q, model);
  check_velocity(fn, "v", v, model);
  if (!std::isfinite(dt)) detail::throw_invalid_value(fn, "dt", dt, "finite");
  check_jacobian(fn, "J_q", J_q, model);
  check_jacobian(fn, "J_v", J_v, model);
  J_q.setZero();
  J_v.setZero();
  for (const JointModel& joint : model.joint_models()) {
    const int iv = joint.idx_v();
    switch (joint.type()) {
      case JointType::Spherical: {
        // R exp(d) exp(w dt) = R exp(w dt) exp(exp(w dt)^T d); exp((w + dw) dt) = exp(w dt)
        // exp(J_r(w dt) dw dt).
        const Eigen::Vector3d w = v.segment<3>(iv) * dt;
        J_q.block<3, 3>(iv, iv) = rotation_exp(w).transpose();
        J_v.block<3, 3>(iv, iv) = rotation_right_jacobian(w) * dt;
        break;
      }
      case JointType::Floating: {
        const Motion xi = twist_at(joint, v, dt);
        J_q.block<6, 6>(iv, iv) = adjoint_of_inverse_exp(xi);
        J_v.block<6, 6>(iv, iv) = pose_right_jacobian(xi) * dt;
        break;
      }
      default:
        J_q(iv, iv) = 1.0;
        J_v(iv, iv) = dt;
    }
  }
}

void difference_jacobians(const Model& model, const VectorRef& q0, const VectorRef& q1,
                          Eigen::Ref<Eigen::MatrixXd> J_q0, Eigen::Ref<Eigen::MatrixXd> J_q1) {
  const char* fn = "difference_jacobians";
  check_configuration(fn, "q0", q0, model);
  check_configuration(fn, "q1", q1, model);
  check_jacobian(fn, "J_q0", J_q0, model);
  check_jacobian(fn, "J_q1", J_q1, model);
  J_q0.setZero();
  J_q1.setZero();
  for (const JointModel& joint : model.joint_models()) {
    const int iq = joint.idx_q(), iv = joint.idx_v();
    switch (joint.type()) {
      case JointType::Spherical: {
        // log(exp(u) exp(d)) = u + J_r(u)^-1 d; log(exp(-d) exp(u)) = u - J_r(u)^-1 exp(u)^T d.
        const Eigen::Vector3d u =
            quaternion_log(quaternion_at(q0, iq).conjugate() * quaternion_at(q1, iq));
        const Eigen::Matrix3d Jr_inv = rotation_right_jacobian_inverse(u);
        J_q1.block<3, 3>(iv, iv) = Jr_inv;
        J_q0.block<3, 3>(iv, iv) = -Jr_inv * rotation_exp(u).transpose();
        break;
      }
      case JointType::Floating: {
        const Motion u = pose_log(pose_at(q0, iq).inverse() * pose_at(q1, iq));
        const Eigen::Matrix<double, 6, 6> Jr_inv = pose_right_jacobian_inverse(u);
        J_q1.block<6, 6>(iv, iv) = Jr_inv;
        J_q0.block<6, 6>(iv, iv) = -Jr_inv * adjoint_of_inverse_exp(u);
        break;
      }
      default:
        J_q0(iv, iv) = -1.0;
        J_q1(iv, iv) = 1.0;
    }
  }
}

namespace {

/// A rotation drawn uniformly (Haar measure on SO(3)): a normalised 4-vector of independent
/// standard normal entries.
Eigen::Quaterniond uniform_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector4d x;
  do {
    for (int k = 0; k < 4; ++k) x[k] = normal(rng);
  } while (x.norm() < 1e-6);
  x.normalize();
  return Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
}

}  // namespace

Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng) {
  Eigen::VectorXd q(model.nq());
  // A floating joint's position: within 1 m of its joint frame's origin on each axis (the 2 m
  // window of translations).
  std::uniform_real_distribution<double> position(-1.0, 1.0);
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
      case JointType::Floating:
        for (int k = 0; k < 3; ++k) q[joint.idx_q() + k] = position(rng);
        store_quaternion(uniform_rotation(rng), q, joint.idx_q() + 3);
        break;
      case JointType::Spherical:
        store_quaternion(uniform_rotation(rng), q, joint.idx_q());
        break;
    }
  }
  return q;
}

Eigen::VectorXd normalize(const Model& model, const VectorRef& q) {
  const char* fn = "normalize";
  detail::check_size(fn, "q", q.size(), model.nq(), "model.nq()", model);
  detail::check_finite(fn, "q", q, model);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& joint = model.joint_model(i);
    if (joint.single_dof()) continue;
    const double norm = q.segment<4>(joint.idx_q() + joint.nq() - 4).norm();
    if (!(norm > 1e-6))
      throw InvalidArgumentError("normalize(): the quaternion of " +
                                 std::string(to_string(joint.type())) + " joint '" +
                                 model.body(i).joint_name + "' has norm " + std::to_string(norm) +
                                 ": it gives no rotation (model \"" + model.name() + "\")");
  }
  Eigen::VectorXd out = q;
  for (const JointModel& joint : model.joint_models()) {
    if (joint.type() == JointType::Continuous) out[joint.idx_q()] = wrapped_angle(q[joint.idx_q()]);
    if (!joint.single_dof()) {
      // The quaternion with unit norm and w >= 0 (q and -q are the same rotation).
      const int at = joint.idx_q() + joint.nq() - 4;
      Eigen::Quaterniond r = quaternion_at(q, at);
      if (r.w() < 0.0) r.coeffs() = -r.coeffs();
      store_quaternion(r, out, at);
    }
  }
  return out;
}

std::vector<std::string> velocity_coordinate_names(const Model& model) {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(model.nv()));
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    for (int c = 0; c < J.nv(); ++c) names.push_back(model.body(i).joint_name + detail::coordinate_suffix(J, c));
  }
  return names;
}

}  // namespace ardl
