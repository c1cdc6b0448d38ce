// Composite rigid-body algorithm (Featherstone 2008, §6.2).
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"

namespace ardl {

void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& theta,
                      Eigen::Ref<Eigen::MatrixXd> M) {
  const char* fn = "mass_matrix";
  detail::check_workspace(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "M", M.rows(), M.cols(), model.nv(), model.nv(), model);
  auto& s = ws.scratch();
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  detail::update_joint_transforms(model, s, q);
  s.composite = theta;
  double* Ic = s.composite.data();
  for (int i = nb - 1; i >= 0; --i) {
    // All children of i have larger indices, so Ic_i is complete here.
    Force F = detail::inertia_times(Ic + 10 * i, s.S[i]);
    const int vi = bodies[i].v_index;
    M(vi, vi) = dot(s.S[i], F);
    for (int j = i; bodies[j].parent >= 0;) {
      F = s.X[j].apply_transpose(F);
      j = bodies[j].parent;
      const int vj = bodies[j].v_index;
      M(vj, vi) = M(vi, vj) = dot(s.S[j], F);
    }
    const int p = bodies[i].parent;
    if (p >= 0) detail::add_inertia_to_parent(s.X[i], Ic + 10 * i, Ic + 10 * p);
  }
  // Entries of bodies in different branches are zero. Bodies are numbered depth-first, so the
  // subtree of j is [j, subtree_end); for a chain there is nothing to do.
  for (int j = 0; j < nb; ++j)
    for (int i = bodies[j].subtree_end; i < nb; ++i)
      M(bodies[i].v_index, bodies[j].v_index) = M(bodies[j].v_index, bodies[i].v_index) = 0.0;
}

const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                   const VectorRef& theta) {
  mass_matrix_into(model, ws, q, theta, ws.M);
  return ws.M;
}

const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q) {
  return mass_matrix(model, ws, q, model.parameters());
}

}  // namespace ardl
