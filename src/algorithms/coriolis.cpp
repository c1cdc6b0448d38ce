// Coriolis matrix (Echeandia & Wensing 2021, docs/algorithms.md §3.4), C qd and C^T qd (§4.1).
// The entry points run the base-frame pass (coriolis_base_frame.cpp); the body-frame pass here
// is its reference.
#include "../kernels/axis_products.hpp"
#include "../spatial/matrix6.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "common.hpp"
#include "multi_dof_dynamics.hpp"
#include "coriolis_base_frame.hpp"
#include "../workspace/workspace_results.hpp"

namespace ardl {

namespace detail {
void rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
          const double* qdd, const double* theta, bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau);
void velocities(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& qd);

void coriolis_matrix_reference(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                               const VectorRef& theta, Eigen::Ref<Eigen::MatrixXd> C) {
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  update_joint_transforms(model, s, q);
  velocities(model, s, qd);
  s.composite = theta;
  double* IC = s.composite.data();
  for (int i = 0; i < nb; ++i) {
    s.Sd[i] = cross(s.v[i], s.S[i]);
    coriolis_block(theta.data() + 10 * i, s.v[i], s.BCtop[i], s.BCbottom[i]);
  }
  // Composites first (children have larger indices), then the entries. With S_i, v_i x S_i and
  // the three force vectors of j in base coordinates, each entry of the ancestor loop of
  // docs/algorithms.md §3.4 is a dot product: C(i, j) = S_i . f1, C(j, i) = Sd_i . f2 + S_i . f3.
  for (int j = nb - 1; j >= 0; --j) {
    const int p = bodies[j].parent;
    if (p >= 0) {
      add_inertia_to_parent(s.X[j], IC + 10 * j, IC + 10 * p);
      add_coriolis_block_to_parent(s.X[j], s.BCtop[j], s.BCbottom[j], s.BCtop[p], s.BCbottom[p]);
    }
  }
  base_frame_axes(model, s, true);
  double* row = s.row_buffer.data();
  bool prefix_chain = true;
  for (int j = 0; j < nb; ++j) {
    prefix_chain = prefix_chain && bodies[j].parent == j - 1;
    const double* ICj = IC + 10 * j;
    // B S = [top; bottom] S_ang and B^T S = [top^T S_ang + bottom^T S_lin; 0].
    const Force BS(s.BCtop[j] * s.S[j].angular, s.BCbottom[j] * s.S[j].angular);
    const Force f1 = inertia_times(ICj, s.Sd[j]) + BS;
    const Force f2 = inertia_times(ICj, s.S[j]);
    const Force f3(s.BCtop[j].transpose() * s.S[j].angular + s.BCbottom[j].transpose() * s.S[j].linear,
                   Eigen::Vector3d::Zero());
    const int vj = model.joint_model(j).idx_v();
    C(vj, vj) = dot(s.S[j], f1);
    if (bodies[j].parent < 0) continue;
    double F1[6], F2[6], F3[6];
    to_array(s.Xw[j].apply_transpose(f1), F1);
    to_array(s.Xw[j].apply_transpose(f2), F2);
    to_array(s.Xw[j].apply_transpose(f3), F3);
    if (prefix_chain) {
      axis_dot_rows(s.Sw, 0, j, F1, &C(0, vj));
      axis_dot_rows(s.Sdw, 0, j, F2, row);
      double* row3 = row + model.nv();
      axis_dot_rows(s.Sw, 0, j, F3, row3);
      for (int i = 0; i < j; ++i) C(vj, i) = row[i] + row3[i];
    } else {
      for (int i = bodies[j].parent; i >= 0; i = bodies[i].parent) {
        const int vi = model.joint_model(i).idx_v();
        C(vi, vj) = axis_dot(s.Sw, vi, F1);
        C(vj, vi) = axis_dot(s.Sdw, vi, F2) + axis_dot(s.Sw, vi, F3);
      }
    }
  }
  for (int j = 0; j < nb; ++j)
    for (int i = bodies[j].subtree_end; i < nb; ++i)
      C(model.joint_model(i).idx_v(), model.joint_model(j).idx_v()) = C(model.joint_model(j).idx_v(), model.joint_model(i).idx_v()) = 0.0;
}

}  // namespace detail

namespace {

/// coriolis_matrix_into() with the checks naming `fn`.
void checked_coriolis_matrix(const char* fn, const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& theta,
                             Eigen::Ref<Eigen::MatrixXd> C) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "C", C.rows(), C.cols(), model.nv(), model.nv(), model);
  if (model.has_multi_dof_joints())
    detail::multi_dof_coriolis_matrix(model, ws.scratch(), q.data(), qd.data(), theta.data(), C);
  else
    detail::coriolis_matrix_base_frame(model, ws.scratch(), q.data(), qd.data(), theta.data(), C);
}

}  // namespace

void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, const VectorRef& theta,
                          Eigen::Ref<Eigen::MatrixXd> C) {
  checked_coriolis_matrix("coriolis_matrix_into", model, ws, q, qd, theta, C);
}

const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd, const VectorRef& theta) {
  checked_coriolis_matrix("coriolis_matrix", model, ws, q, qd, theta, detail::results(ws).C);
  return ws.C();
}

const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd) {
  return coriolis_matrix(model, ws, q, qd, model.parameters());
}

void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, Eigen::Ref<Eigen::MatrixXd> C) {
  checked_coriolis_matrix("coriolis_matrix_into", model, ws, q, qd, model.parameters(), C);
}

namespace {

/// coriolis_times_velocity_into() with the checks naming `fn`.
void checked_coriolis_times_velocity(const char* fn, const Model& model, Workspace& ws,
                                     const VectorRef& q, const VectorRef& qd,
                                     const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> out) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "out", out.size(), 1, model.nv(), 1, model);
  detail::rnea(model, ws.scratch(), q, qd, nullptr, theta.data(), false, out);
}

/// coriolis_transpose_times_velocity_into() with the checks naming `fn`:
/// (C^T qd)_j = (v_j x S_j) . sum over the subtree of j of the momenta I_k v_k.
void checked_coriolis_transpose_times_velocity(const char* fn, const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd,
                                               const VectorRef& theta,
                                               Eigen::Ref<Eigen::VectorXd> out) {
  detail::check_workspace_any_joints(fn, model, ws);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_theta(fn, theta, model, ws);
  detail::check_output(fn, "out", out.size(), 1, model.nv(), 1, model);
  auto& s = ws.scratch();
  if (model.has_multi_dof_joints())
    return detail::multi_dof_coriolis_transpose_times_velocity(model, s, q.data(), qd.data(),
                                                               theta.data(), out.data());
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  detail::update_joint_transforms(model, s, q);
  detail::velocities(model, s, qd);
  for (int i = 0; i < nb; ++i) s.f[i] = detail::inertia_times(theta.data() + 10 * i, s.v[i]);
  for (int i = nb - 1; i >= 0; --i) {
    out[model.joint_model(i).idx_v()] = dot(cross(s.v[i], s.S[i]), s.f[i]);
    const int p = bodies[i].parent;
    if (p >= 0) s.f[p] += s.X[i].apply_transpose(s.f[i]);
  }
}

}  // namespace

const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd,
                                               const VectorRef& theta) {
  checked_coriolis_times_velocity("coriolis_times_velocity", model, ws, q, qd, theta,
                                  detail::results(ws).tau);
  return ws.tau();
}

void coriolis_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& theta,
                                  Eigen::Ref<Eigen::VectorXd> out) {
  checked_coriolis_times_velocity("coriolis_times_velocity_into", model, ws, q, qd, theta, out);
}

void coriolis_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> out) {
  checked_coriolis_times_velocity("coriolis_times_velocity_into", model, ws, q, qd,
                                  model.parameters(), out);
}

const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd) {
  return coriolis_times_velocity(model, ws, q, qd, model.parameters());
}

const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd,
                                                         const VectorRef& theta) {
  checked_coriolis_transpose_times_velocity("coriolis_transpose_times_velocity", model, ws, q, qd,
                                            theta, detail::results(ws).ctqd);
  return ws.ctqd();
}

void coriolis_transpose_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& theta,
                                            Eigen::Ref<Eigen::VectorXd> out) {
  checked_coriolis_transpose_times_velocity("coriolis_transpose_times_velocity_into", model, ws,
                                            q, qd, theta, out);
}

void coriolis_transpose_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                            const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> out) {
  checked_coriolis_transpose_times_velocity("coriolis_transpose_times_velocity_into", model, ws,
                                            q, qd, model.parameters(), out);
}

const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd) {
  return coriolis_transpose_times_velocity(model, ws, q, qd, model.parameters());
}

}  // namespace ardl
