// Recursive Newton-Euler inverse dynamics and its Slotine-Li form (docs/algorithms.md §1.2, §3.2).
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {

/// tau = RNEA(q, qd, qdd; theta), with or without gravity; qdd == nullptr means zero.
void rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
          const double* qdd, const double* theta, bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  const Motion a0 = with_gravity ? base_acceleration(model) : Motion{};
  compute_joint_sines(model, s.sines, q.data());
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    s.X[i] = joint_transform(J, s.sines, i, q.data());
    s.S[i] = J.motion_subspace();
    const Motion vJ = s.S[i] * qd[J.idx_v()];
    const int p = b.parent;
    if (p >= 0) {
      s.v[i] = s.X[i].apply(s.v[p]) + vJ;
      s.a[i] = s.X[i].apply(s.a[p]) + cross(s.v[i], vJ);
    } else {
      s.v[i] = vJ;
      s.a[i] = s.X[i].apply(a0);
    }
    if (qdd) s.a[i] += s.S[i] * qdd[J.idx_v()];
    const double* pi = theta + 10 * i;
    s.f[i] = inertia_times(pi, s.a[i]) + cross(s.v[i], inertia_times(pi, s.v[i]));
  }
  for (int i = nb - 1; i >= 0; --i) {
    tau[model.joint_model(i).idx_v()] = dot(s.S[i], s.f[i]);
    const int p = bodies[i].parent;
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

/// M qdd_r + C(q, qd) qd_r + g with the Christoffel-consistent C:
/// f_i = I alpha_i + B(I, v_i) w_i, B(I, v) w = (v x* I w - I (v x w) + w x* I v) / 2.
void slotine_li_rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                     const VectorRef& qd_r, const VectorRef& qdd_r, const double* theta,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  reference_forward_pass(model, s, q, qd, qd_r.data(), qdd_r.data());
  for (int i = 0; i < nb; ++i) {
    const double* pi = theta + 10 * i;
    const Force Iw = inertia_times(pi, s.w[i]);
    const Force Iv = inertia_times(pi, s.v[i]);
    s.f[i] = inertia_times(pi, s.a[i]) +
             (cross(s.v[i], Iw) - inertia_times(pi, cross(s.v[i], s.w[i])) + cross(s.w[i], Iv)) * 0.5;
  }
  for (int i = nb - 1; i >= 0; --i) {
    tau[model.joint_model(i).idx_v()] = dot(s.S[i], s.f[i]);
    const int p = bodies[i].parent;
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

}  // namespace detail

namespace {

/// inverse_dynamics_into() with the checks naming `fn`.
void checked_inverse_dynamics(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                              const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                              Eigen::Ref<Eigen::VectorXd> tau) {
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "qdd", qdd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::rnea(model, ws.scratch(), q, qd, qdd.data(), theta.data(), true, tau);
}

}  // namespace

void inverse_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  checked_inverse_dynamics("inverse_dynamics_into", model, ws, q, qd, qdd, theta, tau);
}

const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd,
                                        const VectorRef& theta) {
  checked_inverse_dynamics("inverse_dynamics", model, ws, q, qd, qdd, theta, detail::results(ws).tau);
  return ws.tau();
}

const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd) {
  return inverse_dynamics(model, ws, q, qd, qdd, model.parameters());
}

void inverse_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& qdd,
                           Eigen::Ref<Eigen::VectorXd> tau) {
  checked_inverse_dynamics("inverse_dynamics_into", model, ws, q, qd, qdd, model.parameters(), tau);
}

namespace {

/// slotine_li_torques_into() with the checks naming `fn`.
void checked_slotine_li_torques(const char* fn, const Model& model, Workspace& ws,
                                const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                                const VectorRef& qdd_r, const VectorRef& theta,
                                Eigen::Ref<Eigen::VectorXd> tau) {
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "qd_r", qd_r, model, ws);
  detail::check_v(fn, "qdd_r", qdd_r, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::slotine_li_rnea(model, ws.scratch(), q, qd, qd_r, qdd_r, theta.data(), tau);
}

}  // namespace

const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r, const VectorRef& theta) {
  checked_slotine_li_torques("slotine_li_torques", model, ws, q, qd, qd_r, qdd_r, theta,
                             detail::results(ws).tau);
  return ws.tau();
}

void slotine_li_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
                             const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau) {
  checked_slotine_li_torques("slotine_li_torques_into", model, ws, q, qd, qd_r, qdd_r, theta, tau);
}

void slotine_li_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
                             Eigen::Ref<Eigen::VectorXd> tau) {
  checked_slotine_li_torques("slotine_li_torques_into", model, ws, q, qd, qd_r, qdd_r,
                             model.parameters(), tau);
}

const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r) {
  return slotine_li_torques(model, ws, q, qd, qd_r, qdd_r, model.parameters());
}

}  // namespace ardl
