// Gravity torques: RNEA with qd = qdd = 0, where only the linear accelerations are non-zero.
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"
#include "multi_dof_dynamics.hpp"
#include "rnea_passes.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace {

/// gravity_torques_into() with the checks naming `fn`.
void checked_gravity_torques(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> g) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "g", g.size(), 1, model.nv(), 1, model);
  auto& s = ws.scratch();
  if (model.floating_base_subtree())
    return detail::floating_base_rnea(model, s, q.data(), nullptr, nullptr, theta.data(), true,
                                      g.data());
  if (model.has_multi_dof_joints())
    return detail::multi_dof_inverse_dynamics(model, s, q.data(), nullptr, nullptr, theta.data(),
                                              true, g.data());
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  const Eigen::Vector3d a0 = -model.gravity();
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    // libm's sin and cos per joint: for this short pass the lane stage (joint_sines.hpp) costs
    // more than it saves.
    s.X[i] = J.transform(q.data());
    const int p = b.parent;
    // a_i = [0; E_i a_p]; f_i = I_i a_i = [h x a; m a].
    s.a[i].linear = s.X[i].rotation * (p >= 0 ? s.a[p].linear : a0);
    const double* pi = theta.data() + 10 * i;
    s.f[i] = {Eigen::Vector3d(pi[1], pi[2], pi[3]).cross(s.a[i].linear), pi[0] * s.a[i].linear};
  }
  for (int i = nb - 1; i >= 0; --i) {
    g[model.joint_model(i).idx_v()] = dot(model.joint_model(i).motion_subspace(), s.f[i]);
    const int p = bodies[i].parent;
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

}  // namespace

void gravity_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> g) {
  checked_gravity_torques("gravity_torques_into", model, ws, q, theta, g);
}

const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& theta) {
  checked_gravity_torques("gravity_torques", model, ws, q, theta, detail::results(ws).g);
  return ws.g();
}

const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q) {
  return gravity_torques(model, ws, q, model.parameters());
}

void gravity_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                          Eigen::Ref<Eigen::VectorXd> g) {
  checked_gravity_torques("gravity_torques_into", model, ws, q, model.parameters(), g);
}

}  // namespace ardl
