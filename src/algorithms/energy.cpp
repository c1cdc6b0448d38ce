// Kinetic and potential energy.
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"

namespace ardl {

namespace detail {
void world_poses(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q);
void velocities(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& qd);
}  // namespace detail

double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& theta) {
  const char* fn = "kinetic_energy";
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  auto& s = ws.scratch();
  detail::update_joint_transforms(model, s, q);
  detail::velocities(model, s, qd);
  double T = 0.0;
  for (int i = 0; i < model.num_bodies(); ++i)
    T += dot(s.v[i], detail::inertia_times(theta.data() + 10 * i, s.v[i]));
  return 0.5 * T;
}

double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd) {
  return kinetic_energy(model, ws, q, qd, model.parameters());
}

double potential_energy(const Model& model, Workspace& ws, const VectorRef& q,
                        const VectorRef& theta) {
  const char* fn = "potential_energy";
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_theta(fn, theta, model, ws);
  auto& s = ws.scratch();
  detail::world_poses(model, s, q);
  // V = -g . sum_i m_i c_i with m_i c_i = m_i p_i + R_i h_i (linear in theta).
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const double* pi = theta.data() + 10 * i;
    mc += pi[0] * s.world[i].translation + s.world[i].rotation * Eigen::Vector3d(pi[1], pi[2], pi[3]);
  }
  return -model.gravity().dot(mc);
}

double potential_energy(const Model& model, Workspace& ws, const VectorRef& q) {
  return potential_energy(model, ws, q, model.parameters());
}

}  // namespace ardl
