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

/// The columns of a Spherical or Floating joint j in world axes about the point p: each column
/// (w_s, v_s) of S_j (body coordinates) gives [z; R_j v_s + z x (p - p_j)] with z = R_j w_s.
void multi_dof_world_columns(const Model& model, const detail::Scratch& s, int j,
                             const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> J) {
  const JointModel& joint = model.joint_model(j);
  const JointSubspace S = joint.subspace();
  const Pose& X = s.world[j];
  for (int k = 0; k < joint.nv(); ++k) {
    const Eigen::Vector3d z = X.rotation * S.col(k).head<3>();
    J.col(joint.idx_v() + k).head<3>() = z;
    J.col(joint.idx_v() + k).tail<3>() = X.rotation * S.col(k).tail<3>() + z.cross(p - X.translation);
  }
}

/// Column of joint j in world axes about the point p: [z; z x (p - p_j)] for rotation,
/// [0; z] for translation, z the joint axis in world axes (several columns for a Spherical or
/// Floating joint).
void world_column(const Model& model, const detail::Scratch& s, int j, const Eigen::Vector3d& p,
                  Eigen::Ref<Eigen::MatrixXd> J) {
  if (!model.joint_model(j).single_dof()) return multi_dof_world_columns(model, s, j, p, J);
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
  detail::check_workspace_any_joints(fn, model, ws);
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
  detail::check_workspace_any_joints(fn, model, ws);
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
    if (!is_single_dof(b.joint_type)) {
      // d/dt of [z; R_j v_s + z x (p - p_j)]: z and R_j v_s turn with the body (w_j x).
      const JointModel& joint = model.joint_model(j);
      const JointSubspace S = joint.subspace();
      for (int k = 0; k < joint.nv(); ++k) {
        const Eigen::Vector3d z = s.world[j].rotation * S.col(k).head<3>();
        const Eigen::Vector3d z_dot = omega(j).cross(z);
        const Eigen::Vector3d u = s.world[j].rotation * S.col(k).tail<3>();
        Jdot.col(joint.idx_v() + k).head<3>() = z_dot;
        Jdot.col(joint.idx_v() + k).tail<3>() = omega(j).cross(u) +
                                                 z_dot.cross(Xf.translation - s.world[j].translation) +
                                                 z.cross(pf_dot - origin_velocity(j));
      }
      continue;
    }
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
      const JointModel& joint = model.joint_model(j);
      for (int c = joint.idx_v(); c < joint.idx_v() + joint.nv(); ++c) {
        Jdot.col(c).head<3>() -= wf.cross(J.col(c).head<3>().eval());
        Jdot.col(c).tail<3>() -= wf.cross(J.col(c).tail<3>().eval());
      }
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
