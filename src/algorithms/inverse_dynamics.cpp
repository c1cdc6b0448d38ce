// Recursive Newton-Euler inverse dynamics and its Slotine-Li form (docs/algorithms.md §1.2, §3.2).
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"
#include "multi_dof_dynamics.hpp"
#include "../kernels/inertia_products.hpp"
#include "../kernels/joint_motion.hpp"
#include "rnea_passes.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {

namespace {

// The recursive Newton-Euler algorithm on plain scalars (kernels/joint_motion.hpp). Along a chain
// the parent's velocity and acceleration (forward) and the child's force (backward) stay in
// registers; elsewhere they go through s.v, s.a and s.f. X, v and a come from the kernels that
// forward_dynamics() computes them with, to the last bit.

/// The body force f = I a + v x* I v.
__attribute__((always_inline)) inline void body_force(const double* pi, const double* v,
                                                      const double* a, double* f) {
  double h[6], vh[6];
  inertia_times(pi, v, h);
  inertia_times(pi, a, f);
  force_cross(v, h, vh);
  for (int e = 0; e < 6; ++e) f[e] += vh[e];
}

/// Forward step of a body: v = X v_parent + S qd, a = X a_parent + v x S qd + S qdd and the
/// body force f = I a + v x* I v.
template <int kKind>
__attribute__((always_inline)) inline void forward_body(const JointModel& J, const JointFrame& F,
                                                        double qd, double qdd, const double* pi,
                                                        const double* vp, const double* ap,
                                                        double* v, double* a, double* f) {
  velocity_step<kKind>(J, F, vp, qd, v);
  bias_acceleration_step<kKind>(J, F, ap, v, qd, a);
  add_joint_acceleration<kKind>(J, qdd, a);
  body_force(pi, v, a, f);
}

/// RNEA of a model of single-coordinate joints on a base moving with base_v and base_a (6 each,
/// [angular; linear], base coordinates; gravity is whatever base_a holds): tau (nv), and with
/// base_force the forces the bodies pass to the base added there. qd or qdd == nullptr means zero.
/// Fills s.X; s.f, and s.v and s.a off a chain, serve as scratch. Inlined into both callers, so
/// that the fixed base's zero velocity stays a constant.
__attribute__((always_inline)) inline void moving_base_rnea(
    const Model& model, Scratch& s, const double* q, const double* qd, const double* qdd,
    const double* theta, const double* base_v, const double* base_a, double* tau,
    double* base_force) {
  const int nb = model.num_bodies();
  const auto& parents = model.parents();
  const bool chain = model.is_chain();
  compute_joint_sines(model, s.sines, q);
  double v[6], a[6];  // the last body's motion
  for (int e = 0; e < 6; ++e) v[e] = base_v[e], a[e] = base_a[e];
  for (int i = 0; i < nb; ++i) {
    const JointModel& J = model.joint_model(i);
    const int kind = joint_kind(J);
    const int p = parents[i];
    double vp[6], ap[6];
    if (p == i - 1) {
      for (int e = 0; e < 6; ++e) vp[e] = v[e], ap[e] = a[e];
    } else if (p < 0) {
      for (int e = 0; e < 6; ++e) vp[e] = base_v[e], ap[e] = base_a[e];
    } else {
      to_array6(s.v[p], vp), to_array6(s.a[p], ap);
    }
    set_joint_transform(J, kind, s.sines, i, q, s.X[i]);
    const JointFrame F = joint_frame(J, kind, s.X[i]);
    const double qdi = qd ? qd[J.idx_v()] : 0.0, qddi = qdd ? qdd[J.idx_v()] : 0.0;
    const double* pi = theta + 10 * i;
    double f[6];
#define ARDL_RNEA_FORWARD(K) forward_body<K>(J, F, qdi, qddi, pi, vp, ap, v, a, f)
    ARDL_JOINT_KIND_DISPATCH(kind, ARDL_RNEA_FORWARD)
#undef ARDL_RNEA_FORWARD
    from_array6(f, s.f[i]);
    if (!chain) from_array6(v, s.v[i]), from_array6(a, s.a[i]);
  }
  rnea_backward_pass(model, s, tau, base_force);
}

}  // namespace

/// tau = RNEA(q, qd, qdd; theta), with or without gravity; qdd == nullptr means zero. Fills s.X;
/// s.f, and s.v and s.a where the model is not a chain, serve as scratch. Models with
/// multi-coordinate joints go to multi_dof_inverse_dynamics().
void rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
          const double* qdd, const double* theta, bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau) {
  if (model.floating_base_subtree())
    return floating_base_rnea(model, s, q.data(), qd.data(), qdd, theta, with_gravity, tau.data());
  if (model.has_multi_dof_joints())
    return multi_dof_inverse_dynamics(model, s, q.data(), qd.data(), qdd, theta, with_gravity,
                                      tau.data());
  // The base's motion: at rest, accelerating by -a_g in place of gravity.
  const double base_v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double base_a[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (with_gravity)
    for (int e = 0; e < 3; ++e) base_a[3 + e] = -model.gravity()[e];
  moving_base_rnea(model, s, q.data(), qd.data(), qdd, theta, base_v, base_a, tau.data(), nullptr);
}

void floating_base_rnea(const Model& model, Scratch& s, const double* q, const double* qd,
                        const double* qdd, const double* theta, bool with_gravity, double* tau) {
  // The root: X_0 from the world, v_0 = qd[0..5] (its twist), a_0 = X_0 a_world + qdd[0..5]
  // (S = 1 and c_J = v_0 x v_0 = 0); its children run as a fixed-base model on a base moving with
  // (v_0, a_0), and the root's six rows are its own force plus what they pass to it.
  const Transform X0 = model.joint_model(0).transform(q);
  const Motion world_a = with_gravity ? Motion{Eigen::Vector3d::Zero(), -model.gravity()} : Motion{};
  Motion v0, a0 = X0.apply(world_a);
  if (qd) v0 = Motion::from_vector(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(qd));
  if (qdd) a0 += Motion::from_vector(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(qdd));
  const Force f0 = inertia_times(theta, a0) + cross(v0, inertia_times(theta, v0));
  double base_v[6], base_a[6];
  to_array6(v0, base_v), to_array6(a0, base_a);
  double root[6];
  to_array6(f0, root);
  const Model& sub = *model.floating_base_subtree();
  moving_base_rnea(sub, s, q + 7, qd ? qd + 6 : nullptr, qdd ? qdd + 6 : nullptr, theta + 10,
                   base_v, base_a, tau + 6, root);
  for (int e = 0; e < 6; ++e) tau[e] = root[e];
}

/// M qdd_r + C(q, qd) qd_r + g with the Christoffel-consistent C (rnea_passes.hpp).
void slotine_li_rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                     const VectorRef& qd_r, const VectorRef& qdd_r, const double* theta,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  slotine_li_pass(model, s, q.data(), qd.data(), qd_r.data(), qdd_r.data(), theta, tau.data(),
                  nullptr, nullptr);
}

}  // namespace detail

namespace {

/// inverse_dynamics_into() with the checks naming `fn`.
void checked_inverse_dynamics(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                              const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                              Eigen::Ref<Eigen::VectorXd> tau) {
  detail::check_workspace_any_joints(fn, model, ws);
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
  detail::check_workspace_any_joints(fn, model, ws);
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
