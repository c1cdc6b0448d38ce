// Coriolis matrix (Echeandia & Wensing 2021, algorithms.md §3.4), C qd and C^T qd (§4.1).
#include "../detail/matrix6.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"

namespace ardl {

namespace detail {
void rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
          const double* qdd, const double* theta, bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau);
void velocities(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& qd);
}  // namespace detail

void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, const VectorRef& theta,
                          Eigen::Ref<Eigen::MatrixXd> C) {
  const char* fn = "coriolis_matrix";
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "C", C.rows(), C.cols(), model.nv(), model.nv(), model);
  auto& s = ws.scratch();
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  detail::update_joint_transforms(model, s, q);
  detail::velocities(model, s, qd);
  s.composite = theta;
  double* IC = s.composite.data();
  for (int i = 0; i < nb; ++i) {
    s.Sd[i] = cross(s.v[i], s.S[i]);
    // B(I, v) = ((v x*) I - I (v x) + (I v) bar x*) / 2
    const detail::Matrix6d I = spatial_inertia_matrix(theta.segment<10>(10 * i));
    s.BC[i] = 0.5 * (detail::cross_force_matrix(s.v[i]) * I - I * detail::cross_motion_matrix(s.v[i]) +
                     detail::bar_cross_force(detail::inertia_times(theta.data() + 10 * i, s.v[i])));
  }
  for (int j = nb - 1; j >= 0; --j) {
    const double* ICj = IC + 10 * j;
    Force f1 = detail::inertia_times(ICj, s.Sd[j]) + detail::times(s.BC[j], s.S[j]);
    Force f2 = detail::inertia_times(ICj, s.S[j]);
    Force f3 = detail::transpose_times(s.BC[j], s.S[j]);
    const int vj = bodies[j].v_index;
    C(vj, vj) = dot(s.S[j], f1);
    for (int k = j; bodies[k].parent >= 0;) {
      f1 = s.X[k].apply_transpose(f1);
      f2 = s.X[k].apply_transpose(f2);
      f3 = s.X[k].apply_transpose(f3);
      k = bodies[k].parent;
      const int vk = bodies[k].v_index;
      C(vk, vj) = dot(s.S[k], f1);
      C(vj, vk) = dot(s.Sd[k], f2) + dot(s.S[k], f3);
    }
    const int p = bodies[j].parent;
    if (p >= 0) {
      detail::add_inertia_to_parent(s.X[j], ICj, IC + 10 * p);
      detail::add_congruence(s.X[j], s.BC[j], s.BC[p]);
    }
  }
  for (int j = 0; j < nb; ++j)
    for (int i = bodies[j].subtree_end; i < nb; ++i)
      C(bodies[i].v_index, bodies[j].v_index) = C(bodies[j].v_index, bodies[i].v_index) = 0.0;
}

const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd, const VectorRef& theta) {
  coriolis_matrix_into(model, ws, q, qd, theta, ws.C);
  return ws.C;
}

const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd) {
  return coriolis_matrix(model, ws, q, qd, model.parameters());
}

const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd,
                                               const VectorRef& theta) {
  const char* fn = "coriolis_times_velocity";
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::rnea(model, ws.scratch(), q, qd, nullptr, theta.data(), false, ws.tau);
  return ws.tau;
}

const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd) {
  return coriolis_times_velocity(model, ws, q, qd, model.parameters());
}

const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd,
                                                         const VectorRef& theta) {
  // (C^T qd)_j = (v_j x S_j) . sum over the subtree of j of the momenta I_k v_k.
  const char* fn = "coriolis_transpose_times_velocity";
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  auto& s = ws.scratch();
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  detail::update_joint_transforms(model, s, q);
  detail::velocities(model, s, qd);
  for (int i = 0; i < nb; ++i) s.f[i] = detail::inertia_times(theta.data() + 10 * i, s.v[i]);
  for (int i = nb - 1; i >= 0; --i) {
    ws.ctqd[bodies[i].v_index] = dot(cross(s.v[i], s.S[i]), s.f[i]);
    const int p = bodies[i].parent;
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
  return ws.ctqd;
}

const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd) {
  return coriolis_transpose_times_velocity(model, ws, q, qd, model.parameters());
}

}  // namespace ardl
