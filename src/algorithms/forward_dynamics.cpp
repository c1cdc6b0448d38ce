// Articulated-body algorithm (Featherstone 2008, §7.3).
#include <string>

#include "../detail/matrix6.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"

namespace ardl {

namespace {

/// forward_dynamics_into() with the checks naming `fn`.
void checked_forward_dynamics(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                              const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                              Eigen::Ref<Eigen::VectorXd> qdd) {
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "tau", tau, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "qdd", qdd.size(), 1, model.nv(), 1, model);
  auto& s = ws.scratch();
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  // Pass 1: velocities, velocity-product accelerations c_i (in s.a), bias forces p_i (in s.f).
  for (int i = 0; i < nb; ++i) {
    const Body& b = bodies[i];
    s.X[i] = detail::joint_transform(b, q[b.q_index]);
    s.S[i] = detail::motion_subspace(b);
    const Motion vJ = s.S[i] * qd[b.v_index];
    const int p = b.parent;
    s.v[i] = p >= 0 ? s.X[i].apply(s.v[p]) + vJ : vJ;
    s.a[i] = cross(s.v[i], vJ);
    const double* pi = theta.data() + 10 * i;
    s.IA[i] = spatial_inertia_matrix(theta.segment<10>(10 * i));
    s.f[i] = cross(s.v[i], detail::inertia_times(pi, s.v[i]));
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (int i = nb - 1; i >= 0; --i) {
    s.U[i] = detail::times(s.IA[i], s.S[i]);
    s.D[i] = dot(s.S[i], s.U[i]);
    if (!(s.D[i] > 0.0))
      throw PhysicalConsistencyError(std::string(fn) + "(): the articulated inertia about joint '" +
                                     bodies[i].joint_name +
                                     "' is not positive (the inertial parameters are not physical)");
    s.u[i] = tau[bodies[i].v_index] - dot(s.S[i], s.f[i]);
    const int p = bodies[i].parent;
    if (p < 0) continue;
    const Eigen::Matrix<double, 6, 1> U = s.U[i].vector();
    const detail::Matrix6d Ia = s.IA[i] - U * U.transpose() / s.D[i];
    const Force pa = s.f[i] + detail::times(Ia, s.a[i]) + s.U[i] * (s.u[i] / s.D[i]);
    detail::add_symmetric_congruence(s.X[i], Ia, s.IA[p]);
    s.f[p] += s.X[i].apply_transpose(pa);
  }
  // Pass 3: accelerations, root to leaves.
  const Motion a0 = detail::base_acceleration(model);
  for (int i = 0; i < nb; ++i) {
    const int p = bodies[i].parent;
    const Motion a = s.X[i].apply(p >= 0 ? s.a[p] : a0) + s.a[i];
    const double qddi = (s.u[i] - dot(a, s.U[i])) / s.D[i];
    qdd[bodies[i].v_index] = qddi;
    s.a[i] = a + s.S[i] * qddi;
  }
}

}  // namespace

void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> qdd) {
  checked_forward_dynamics("forward_dynamics_into", model, ws, q, qd, tau, theta, qdd);
}

const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau,
                                        const VectorRef& theta) {
  checked_forward_dynamics("forward_dynamics", model, ws, q, qd, tau, theta, ws.qdd);
  return ws.qdd;
}

const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau) {
  return forward_dynamics(model, ws, q, qd, tau, model.parameters());
}

}  // namespace ardl
