#include "ardl/algorithms/kinematics.hpp"

#include "common.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {

/// World poses of all bodies into s.world (also needs s.X).
void world_poses(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q) {
  update_joint_transforms(model, s, q);
  const auto& bodies = model.bodies();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const int p = bodies[i].parent;
    const Eigen::Matrix3d Et = s.X[i].rotation.transpose();  // body axes in parent axes
    if (p < 0) {
      s.world[i] = {Et, s.X[i].translation};
    } else {
      s.world[i] = {s.world[p].rotation * Et,
                    s.world[p].translation + s.world[p].rotation * s.X[i].translation};
    }
  }
}

/// Body velocities into s.v (also needs s.X, s.S).
void velocities(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& qd) {
  const auto& bodies = model.bodies();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const int p = bodies[i].parent;
    s.v[i] = model.joint_model(i).velocity(qd.data());
    if (p >= 0) s.v[i] += s.X[i].apply(s.v[p]);
  }
}

Pose frame_world_pose(const Model& model, const Scratch& s, int frame) {
  const Frame& f = model.frames()[frame];
  if (f.body < 0) return f.placement;
  return s.world[f.body] * f.placement;
}

}  // namespace detail

const std::vector<Pose>& forward_kinematics(const Model& model, Workspace& ws,
                                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::check_workspace_any_joints("forward_kinematics", model, ws);
  detail::check_q("forward_kinematics", q, model, ws);
  detail::world_poses(model, ws.scratch(), q);
  detail::results(ws).body_poses = ws.scratch().world;
  return ws.body_poses();
}

Pose frame_pose(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                int frame) {
  detail::check_workspace_any_joints("frame_pose", model, ws);
  detail::check_q("frame_pose", q, model, ws);
  detail::check_frame("frame_pose", model, frame);
  detail::world_poses(model, ws.scratch(), q);
  return detail::frame_world_pose(model, ws.scratch(), frame);
}

const std::vector<Motion>& body_velocities(const Model& model, Workspace& ws,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  detail::check_workspace_any_joints("body_velocities", model, ws);
  detail::check_q("body_velocities", q, model, ws);
  detail::check_v("body_velocities", "qd", qd, model, ws);
  detail::update_joint_transforms(model, ws.scratch(), q);
  detail::velocities(model, ws.scratch(), qd);
  detail::results(ws).body_velocities = ws.scratch().v;
  return ws.body_velocities();
}

Motion frame_velocity(const Model& model, Workspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, int frame,
                      ReferenceFrame reference) {
  detail::check_workspace_any_joints("frame_velocity", model, ws);
  detail::check_q("frame_velocity", q, model, ws);
  detail::check_v("frame_velocity", "qd", qd, model, ws);
  detail::check_frame("frame_velocity", model, frame);
  auto& s = ws.scratch();
  detail::world_poses(model, s, q);
  detail::velocities(model, s, qd);
  const Frame& f = model.frames()[frame];
  if (f.body < 0) return {};
  const Motion local =
      Transform::from_pose(f.placement.rotation, f.placement.translation).apply(s.v[f.body]);
  if (reference == ReferenceFrame::Local) return local;
  const Eigen::Matrix3d R = s.world[f.body].rotation * f.placement.rotation;
  return {R * local.angular, R * local.linear};
}

}  // namespace ardl
