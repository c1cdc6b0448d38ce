#include "ardl/algorithms/jacobian.hpp"

#include "common.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {
void world_poses(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q);
void velocities(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& qd);
Pose frame_world_pose(const Model& model, const Scratch& s, int frame);
}  // namespace detail

namespace {

/// Column of joint j in world axes about the point p: [z; z x (p - p_j)] for rotation,
/// [0; z] for translation, z the joint axis in world axes.
void world_column(const Model& model, const detail::Scratch& s, int j, const Eigen::Vector3d& p,
                  Eigen::Ref<Eigen::MatrixXd> J) {
  const Body& b = model.bodies()[j];
  const Eigen::Vector3d z = s.world[j].rotation * b.axis;
  const int c = model.joint_model(j).idx_v();
  if (b.joint_type == JointType::Prismatic) {
    J.col(c).head<3>().setZero();
    J.col(c).tail<3>() = z;
  } else {
    J.col(c).head<3>() = z;
    J.col(c).tail<3>() = z.cross(p - s.world[j].translation);
  }
}

/// Rotates both halves of every column by R^T (world-aligned -> local axes).
void to_local(const Eigen::Matrix3d& R, Eigen::Ref<Eigen::MatrixXd> J) {
  for (Eigen::Index c = 0; c < J.cols(); ++c) {
    J.col(c).head<3>() = R.transpose() * J.col(c).head<3>().eval();
    J.col(c).tail<3>() = R.transpose() * J.col(c).tail<3>().eval();
  }
}

}  // namespace

namespace {

/// frame_jacobian_into() with the checks naming `fn`.
void checked_frame_jacobian(const char* fn, const Model& model, Workspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                            ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> J) {
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_frame(fn, model, frame);
  detail::check_output(fn, "J", J.rows(), J.cols(), 6, model.nv(), model);
  auto& s = ws.scratch();
  detail::world_poses(model, s, q);
  const Pose Xf = detail::frame_world_pose(model, s, frame);
  J.setZero();
  for (int j = model.frames()[frame].body; j >= 0; j = model.bodies()[j].parent)
    world_column(model, s, j, Xf.translation, J);
  if (reference == ReferenceFrame::Local) to_local(Xf.rotation, J);
}

}  // namespace

void frame_jacobian_into(const Model& model, Workspace& ws,
                         const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                         ReferenceFrame reference, Eigen::Ref<Eigen::MatrixXd> J) {
  checked_frame_jacobian("frame_jacobian_into", model, ws, q, frame, reference, J);
}

const Eigen::MatrixXd& frame_jacobian(const Model& model, Workspace& ws,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, int frame,
                                      ReferenceFrame reference) {
  checked_frame_jacobian("frame_jacobian", model, ws, q, frame, reference, detail::results(ws).jacobian);
  return ws.jacobian();
}

namespace {

/// frame_jacobian_time_derivative_into() with the checks naming `fn`.
void checked_frame_jacobian_time_derivative(const char* fn, const Model& model, Workspace& ws,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                                            ReferenceFrame reference,
                                            Eigen::Ref<Eigen::MatrixXd> Jdot) {
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_frame(fn, model, frame);
  detail::check_output(fn, "Jdot", Jdot.rows(), Jdot.cols(), 6, model.nv(), model);
  auto& s = ws.scratch();
  detail::world_poses(model, s, q);
  detail::velocities(model, s, qd);
  const Frame& f = model.frames()[frame];
  const Pose Xf = detail::frame_world_pose(model, s, frame);
  Jdot.setZero();
  if (f.body < 0) return;
  // World angular velocity and origin velocity of a body.
  auto omega = [&](int i) -> Eigen::Vector3d { return s.world[i].rotation * s.v[i].angular; };
  auto origin_velocity = [&](int i) -> Eigen::Vector3d {
    return s.world[i].rotation * s.v[i].linear;
  };
  const Eigen::Vector3d wf = omega(f.body);
  const Eigen::Vector3d pf_dot =
      origin_velocity(f.body) + wf.cross(Xf.translation - s.world[f.body].translation);
  for (int j = f.body; j >= 0; j = model.bodies()[j].parent) {
    const Body& b = model.bodies()[j];
    const Eigen::Vector3d z = s.world[j].rotation * b.axis;
    const Eigen::Vector3d z_dot = omega(j).cross(z);
    const int c = model.joint_model(j).idx_v();
    if (b.joint_type == JointType::Prismatic) {
      Jdot.col(c).tail<3>() = z_dot;
    } else {
      Jdot.col(c).head<3>() = z_dot;
      Jdot.col(c).tail<3>() = z_dot.cross(Xf.translation - s.world[j].translation) +
                              z.cross(pf_dot - origin_velocity(j));
    }
  }
  if (reference == ReferenceFrame::Local) {
    // J_L = R^T J_W, so Jdot_L = R^T (Jdot_W - [w_f]x J_W) per 3-row block.
    Eigen::MatrixXd& J = detail::results(ws).jacobian;
    J.setZero();
    for (int j = f.body; j >= 0; j = model.bodies()[j].parent)
      world_column(model, s, j, Xf.translation, J);
    for (int j = f.body; j >= 0; j = model.bodies()[j].parent) {
      const int c = model.joint_model(j).idx_v();
      Jdot.col(c).head<3>() -= wf.cross(J.col(c).head<3>().eval());
      Jdot.col(c).tail<3>() -= wf.cross(J.col(c).tail<3>().eval());
    }
    to_local(Xf.rotation, Jdot);
  }
}

}  // namespace

void frame_jacobian_time_derivative_into(const Model& model, Workspace& ws,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                                         ReferenceFrame reference,
                                         Eigen::Ref<Eigen::MatrixXd> Jdot) {
  checked_frame_jacobian_time_derivative("frame_jacobian_time_derivative_into", model, ws, q, qd,
                                         frame, reference, Jdot);
}

const Eigen::MatrixXd& frame_jacobian_time_derivative(const Model& model, Workspace& ws,
                                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                      int frame, ReferenceFrame reference) {
  checked_frame_jacobian_time_derivative("frame_jacobian_time_derivative", model, ws, q, qd, frame,
                                         reference, detail::results(ws).jacobian_dot);
  return ws.jacobian_dot();
}

}  // namespace ardl
