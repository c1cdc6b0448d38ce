// Composite rigid-body algorithm (Featherstone 2008, §6.2): the entry points, which run the
// base-frame pass (mass_matrix_base_frame.cpp), and the reference with composites in body
// coordinates, which the tests compare it with.
#include "ardl/algorithms/dynamics.hpp"
#include "../kernels/axis_products.hpp"
#include "common.hpp"
#include "multi_dof_dynamics.hpp"
#include "mass_matrix_base_frame.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {

void mass_matrix_reference(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& theta,
                           Eigen::Ref<Eigen::MatrixXd> M) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  update_joint_transforms(model, s, q);
  s.composite = theta;
  double* Ic = s.composite.data();
  for (int i = nb - 1; i >= 0; --i) {
    const int p = bodies[i].parent;
    if (p >= 0) add_inertia_to_parent(s.X[i], Ic + 10 * i, Ic + 10 * p);
  }
  // M(j, i) = S_j . (Ic_i S_i) for j an ancestor of i (or i): one dot product per entry with
  // both in base coordinates; for a chain, one vectorised loop per column.
  base_frame_axes(model, s, false);
  bool prefix_chain = true;
  for (int i = 0; i < nb; ++i) {
    prefix_chain = prefix_chain && bodies[i].parent == i - 1;
    double F[6];
    to_array(s.Xw[i].apply_transpose(inertia_times(Ic + 10 * i, s.S[i])), F);
    const int vi = model.joint_model(i).idx_v();
    if (prefix_chain) {
      double* col = &M(0, vi);
      axis_dot_rows(s.Sw, 0, i + 1, F, col);
      for (int j = 0; j < i; ++j) M(vi, j) = col[j];
    } else {
      for (int j = i; j >= 0; j = bodies[j].parent)
        M(model.joint_model(j).idx_v(), vi) = M(vi, model.joint_model(j).idx_v()) = axis_dot(s.Sw, model.joint_model(j).idx_v(), F);
    }
  }
  // Entries of bodies in different branches are zero. Bodies are numbered depth-first, so the
  // subtree of j is [j, subtree_end); for a chain there is nothing to do.
  for (int j = 0; j < nb; ++j)
    for (int i = bodies[j].subtree_end; i < nb; ++i)
      M(model.joint_model(i).idx_v(), model.joint_model(j).idx_v()) = M(model.joint_model(j).idx_v(), model.joint_model(i).idx_v()) = 0.0;
}

}  // namespace detail

namespace {

/// mass_matrix_into() with the checks naming `fn`.
void checked_mass_matrix(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                         const VectorRef& theta, Eigen::Ref<Eigen::MatrixXd> M) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "M", M.rows(), M.cols(), model.nv(), model.nv(), model);
  if (model.floating_base_subtree())
    detail::floating_base_mass_matrix(model, ws.scratch(), q.data(), theta.data(), M);
  else if (model.has_multi_dof_joints())
    detail::multi_dof_mass_matrix(model, ws.scratch(), q.data(), theta.data(), M);
  else
    detail::mass_matrix_base_frame(model, ws.scratch(), q.data(), theta.data(), M);
}

}  // namespace

void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& theta,
                      Eigen::Ref<Eigen::MatrixXd> M) {
  checked_mass_matrix("mass_matrix_into", model, ws, q, theta, M);
}

const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                   const VectorRef& theta) {
  checked_mass_matrix("mass_matrix", model, ws, q, theta, detail::results(ws).M);
  return ws.M();
}

const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q) {
  return mass_matrix(model, ws, q, model.parameters());
}

void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                      Eigen::Ref<Eigen::MatrixXd> M) {
  checked_mass_matrix("mass_matrix_into", model, ws, q, model.parameters(), M);
}

}  // namespace ardl
