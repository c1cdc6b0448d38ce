// The reference implementation of the recursive Newton-Euler algorithm (docs/algorithms.md §1.2)
// with Eigen spatial types, which the tests compare the fast one (inverse_dynamics.cpp) with
// entry by entry. Internal.
#include "inverse_dynamics_reference.hpp"

#include "common.hpp"

namespace ardl::detail {

void inverse_dynamics_reference(const Model& model, Scratch& s, const VectorRef& q,
                                const VectorRef& qd, const double* qdd, const double* theta,
                                bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau) {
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

}  // namespace ardl::detail
