// Standard and Slotine-Li regressors (docs/algorithms.md §2, §3.3) and their O(n) products.
//
// Assembly: with K_i the 6 x 10 block giving body i's spatial force f_i = K_i pi_i, the block of
// body i in the row of joint j is S_j^T jX_i^* K_i. Expressing both S_j and K_i in base
// coordinates turns every block into one product Sw_j^T K_i (src/regressors/base_frame_blocks.cpp), and for a run of ancestors with
// consecutive indices (a whole chain) into one (run x 6) (6 x 10) matrix product.
#include "ardl/regressors/regressors.hpp"

#include <cmath>

#include "../algorithms/common.hpp"
#include "../kernels/axis_products.hpp"
#include "../algorithms/multi_dof_dynamics.hpp"
#include "../algorithms/rnea_passes.hpp"
#include "base_frame_blocks.hpp"
#include "regressor_entries.hpp"
#include "regressor_internal.hpp"
#include "../workspace/workspace_results.hpp"

#include <algorithm>
#include <stdexcept>

namespace ardl {

namespace detail {

void rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
          const double* qdd, const double* theta, bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau);
void slotine_li_rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                     const VectorRef& qd_r, const VectorRef& qdd_r, const double* theta,
                     Eigen::Ref<Eigen::VectorXd> tau);

namespace {

/// Inertial columns of Y: block (j, i) = axes.row(j) K_i for j an ancestor of i (or i), else 0.
/// write_zeros = false leaves the structural zeros as they are (ws.Y: zero since construction).
/// With `columns` (short chains only), standard column c goes to column columns[c] of Y, or
/// nowhere where it is -1.
void assemble_blocks(const Model& model, const AxisMatrix& axes, const BodyForceBlocks& blocks,
                     Eigen::Ref<Eigen::MatrixXd> Y, bool write_zeros = true,
                     const int* columns = nullptr) {
  const auto& bodies = model.bodies();
  const int nv = model.nv();
  if (is_short_chain(model) && short_chain(axes, blocks, nv, Y.data(), Y.outerStride(), columns))
    return;
  if (columns) throw std::logic_error("assemble_blocks: a column selection needs a short chain");
  for (int i = 0; i < model.num_bodies(); ++i) {
    const BodyBlock K(blocks, i);
    if (i < model.chain_prefix()) {  // ancestors of i are exactly 0..i
      chain_block(axes, i + 1, nv, K, Y.col(10 * i).data(), Y.outerStride(), write_zeros);
      continue;
    }
    for (int c = 0; c < 10; ++c) {
      auto y = Y.col(10 * i + c);
      if (write_zeros) y.setZero();
      for (int j = i; j >= 0; j = bodies[j].parent)
        y[model.joint_model(j).idx_v()] = block_entry(axes, model.joint_model(j).idx_v(), K, c);
    }
  }
}

/// A floating root carrying single-coordinate subtrees (Model::floating_base_subtree()): the
/// subtree's blocks in the root's frame from the base-frame pass with the root moving (v_0 =
/// qd[0..5], v_r0 = qd_r[0..5], alpha_0 = X_0 a_world + qdd_r[0..5] + v_0 x v_r0, the textbook
/// recursion's root with S = 1). The root's six rows are the sum of the forces on it, so body
/// i's block there is K_i itself; the root body's own columns are its block in its frame.
void floating_base_assemble(const Model& model, Scratch& s, const double* q, const double* qd,
                            const double* qd_r, const double* qdd_r, Eigen::Ref<Eigen::MatrixXd> Y,
                            bool write_zeros) {
  const Model& sub = *model.floating_base_subtree();
  using Twist = Eigen::Matrix<double, 6, 1>;
  const Motion v0 = Motion::from_vector(Eigen::Map<const Twist>(qd));
  const Motion vr0 = qd_r ? Motion::from_vector(Eigen::Map<const Twist>(qd_r)) : v0;
  MovingBase base;
  base.velocity = v0;
  base.reference_angular = vr0.angular;
  base.acceleration = model.joint_model(0).transform(q).apply(base_acceleration(model)) +
                      Motion::from_vector(Eigen::Map<const Twist>(qdd_r)) + cross(v0, vr0);
  const int nv = model.nv(), nb = model.num_bodies();
  if (write_zeros) Y.block(6, 0, nv - 6, 10).setZero();
  Y.block<6, 10>(0, 0) = slotine_li_force_block(v0, vr0, base.acceleration);
  base_frame_force_blocks(qd_r ? BlockKind::kSlotineLi : BlockKind::kStandard, sub, s, q + 7,
                          qd + 6, qd_r ? qd_r + 6 : nullptr, qdd_r + 6, &base);
  assemble_blocks(sub, s.Sw, s.blocks, Y.block(6, 10, nv - 6, 10 * (nb - 1)), write_zeros);
  for (int i = 0; i < nb - 1; ++i) {
    const BodyBlock K(s.blocks, i);
    for (int c = 0; c < 10; ++c)
      for (int r = 0; r < 6; ++r) Y(r, 10 * (i + 1) + c) = c < 4 || r < 3 ? K(r, c) : 0.0;
  }
}

/// Inertial columns of the standard (qd_r == nullptr) or Slotine-Li regressor.
void assemble(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
              const double* qd_r, const double* qdd_r, Eigen::Ref<Eigen::MatrixXd> Y,
              bool write_zeros) {
  if (model.floating_base_subtree())
    return floating_base_assemble(model, s, q.data(), qd.data(), qd_r, qdd_r, Y, write_zeros);
  if (model.has_multi_dof_joints())
    return multi_dof_slotine_li_regressor(model, s, q.data(), qd.data(), qd_r ? qd_r : qd.data(),
                                          qdd_r, Y);
  base_frame_force_blocks(qd_r ? BlockKind::kSlotineLi : BlockKind::kStandard, model, s, q.data(),
                          qd.data(), qd_r, qdd_r);
  assemble_blocks(model, s.Sw, s.blocks, Y, write_zeros);
}

/// The per-joint columns, one group per velocity coordinate v (row v): Fv x, Fc tanh(x / width),
/// Fo, Ia xdd.
void joint_columns(const Model& model, const ParameterLayout& layout, const double* x,
                   const double* xdd, Eigen::Ref<Eigen::MatrixXd> Y, bool write_zeros) {
  if (layout.per_joint() == 0) return;
  if (write_zeros) Y.rightCols(layout.size() - layout.num_inertial()).setZero();
  for (int v = 0; v < model.nv(); ++v) {
    if (int c = layout.joint_column(v, JointParameter::Viscous); c >= 0) Y(v, c) = x[v];
    if (int c = layout.joint_column(v, JointParameter::Coulomb); c >= 0) Y(v, c) = std::tanh(x[v] / layout.coulomb_width(v));
    if (int c = layout.joint_column(v, JointParameter::Offset); c >= 0) Y(v, c) = 1.0;
    if (int c = layout.joint_column(v, JointParameter::Armature); c >= 0) Y(v, c) = xdd[v];
  }
}

/// f(v, c, y) for every per-joint column c of the layout: joint row v, entry y = Fv x, Fc
/// tanh(x / width), Fo 1, Ia xdd (each tanh once).
template <class F>
void for_each_joint_entry(const Model& model, const ParameterLayout& layout, const double* x,
                          const double* xdd, F&& f) {
  if (layout.per_joint() == 0) return;
  for (int v = 0; v < model.nv(); ++v) {
    if (int c = layout.joint_column(v, JointParameter::Viscous); c >= 0) f(v, c, x[v]);
    if (int c = layout.joint_column(v, JointParameter::Coulomb); c >= 0) f(v, c, std::tanh(x[v] / layout.coulomb_width(v)));
    if (int c = layout.joint_column(v, JointParameter::Offset); c >= 0) f(v, c, 1.0);
    if (int c = layout.joint_column(v, JointParameter::Armature); c >= 0) f(v, c, xdd[v]);
  }
}

/// tau += joint terms for theta.
void add_joint_torques(const Model& model, const ParameterLayout& layout, const double* x,
                       const double* xdd, const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau) {
  for_each_joint_entry(model, layout, x, xdd, [&](int v, int c, double y) { tau[v] += theta[c] * y; });
}

void add_joint_transpose(const Model& model, const ParameterLayout& layout, const double* x,
                         const double* xdd, const VectorRef& s, Eigen::Ref<Eigen::VectorXd> out) {
  for_each_joint_entry(model, layout, x, xdd, [&](int v, int c, double y) { out[c] = y * s[v]; });
}

/// Both in one loop.
void add_joint_torques_and_transpose(const Model& model, const ParameterLayout& layout,
                                     const double* x, const double* xdd, const VectorRef& theta,
                                     const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau,
                                     Eigen::Ref<Eigen::VectorXd> out) {
  for_each_joint_entry(model, layout, x, xdd, [&](int v, int c, double y) {
    tau[v] += theta[c] * y;
    out[c] = y * s[v];
  });
}

void check_layout(const char* fn, const Model& model, const Workspace& ws,
                  const ParameterLayout& layout) {
  check_workspace_any_joints(fn, model, ws);
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  if (ws.num_regressor_columns() != layout.size())
    throw DimensionError(std::string(fn) + "(): the workspace was sized for " +
                         std::to_string(ws.num_regressor_columns()) +
                         " regressor columns, the layout has " + std::to_string(layout.size()) +
                         "; construct it as Workspace(model, layout)");
}

/// The checks every Slotine-Li entry point makes: layout and workspace, q, qd, qd_r, qdd_r.
void check_slotine_li_state(const char* fn, const Model& model, const Workspace& ws,
                            const ParameterLayout& layout, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qd_r, const VectorRef& qdd_r) {
  check_layout(fn, model, ws, layout);
  check_q(fn, q, model, ws);
  check_v(fn, "qd", qd, model, ws);
  check_v(fn, "qd_r", qd_r, model, ws);
  check_v(fn, "qdd_r", qdd_r, model, ws);
}

}  // namespace

/// Inertial columns of Y1 (Y1 theta = M qd) and Y3 (Y3 theta = C^T qd) at (q, qd):
/// block (j, i) = S_j^T jX_i^* A(v_i) and (v_j x S_j)^T jX_i^* A(v_i) (docs/algorithms.md §4.1).
void momentum_regressors(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                         Eigen::Ref<Eigen::MatrixXd> Y1, Eigen::Ref<Eigen::MatrixXd> Y3,
                         bool write_zeros, const int* columns) {
  base_frame_force_blocks(BlockKind::kMomentum, model, s, q.data(), qd.data(), nullptr, nullptr);
  assemble_blocks(model, s.Sw, s.blocks, Y1, write_zeros, columns);
  assemble_blocks(model, s.Sdw, s.blocks, Y3, write_zeros, columns);
}

void momentum_and_gravity_regressors(const Model& model, Scratch& s, const VectorRef& q,
                                     const VectorRef& qd, Eigen::Ref<Eigen::MatrixXd> Y1,
                                     Eigen::Ref<Eigen::MatrixXd> Yg, Eigen::Ref<Eigen::MatrixXd> Y3,
                                     bool write_zeros, const int* columns) {
  if (model.has_multi_dof_joints())  // the callers keep zeros outside the structure
    return multi_dof_momentum_and_gravity_regressors(model, s, q.data(), qd.data(), Y1, Yg, Y3, columns);
  momentum_regressors(model, s, q, qd, Y1, Y3, write_zeros, columns);
  gravity_force_blocks(model, s, s.gravity_blocks);
  assemble_blocks(model, s.Sw, s.gravity_blocks, Yg, write_zeros, columns);
}

}  // namespace detail

namespace detail {

// ws.Y keeps the structural zeros written at construction: the regressors write only the
// subtree blocks (and the diagonal of the joint columns) there, which halves the memory traffic
// on a chain. A caller's matrix gets every entry.
void standard_regressor(const Model& model, Workspace& ws, const ParameterLayout& layout,
                        const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                        Eigen::Ref<Eigen::MatrixXd> Y, bool write_zeros) {
  const char* fn = write_zeros ? "inverse_dynamics_regressor_into" : "inverse_dynamics_regressor";
  check_layout(fn, model, ws, layout);
  check_q(fn, q, model, ws);
  check_v(fn, "qd", qd, model, ws);
  check_v(fn, "qdd", qdd, model, ws);
  check_output(fn, "Y", Y.rows(), Y.cols(), model.nv(), layout.size(), model);
  assemble(model, ws.scratch(), q, qd, nullptr, qdd.data(), Y, write_zeros);
  joint_columns(model, layout, qd.data(), qdd.data(), Y, write_zeros);
}

namespace {

void slotine_li(const Model& model, Workspace& ws, const ParameterLayout& layout,
                const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                const VectorRef& qdd_r, Eigen::Ref<Eigen::MatrixXd> Y, bool write_zeros) {
  const char* fn = write_zeros ? "slotine_li_regressor_into" : "slotine_li_regressor";
  check_layout(fn, model, ws, layout);
  check_q(fn, q, model, ws);
  check_v(fn, "qd", qd, model, ws);
  check_v(fn, "qd_r", qd_r, model, ws);
  check_v(fn, "qdd_r", qdd_r, model, ws);
  check_output(fn, "Y", Y.rows(), Y.cols(), model.nv(), layout.size(), model);
  assemble(model, ws.scratch(), q, qd, qd_r.data(), qdd_r.data(), Y, write_zeros);
  joint_columns(model, layout, qd_r.data(), qdd_r.data(), Y, write_zeros);
}

}  // namespace
}  // namespace detail

void inverse_dynamics_regressor_into(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                     const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                     Eigen::Ref<Eigen::MatrixXd> Y) {
  detail::standard_regressor(model, ws, layout, q, qd, qdd, Y, true);
}

const Eigen::MatrixXd& inverse_dynamics_regressor(const Model& model, Workspace& ws,
                                                  const ParameterLayout& layout, const VectorRef& q,
                                                  const VectorRef& qd, const VectorRef& qdd) {
  detail::standard_regressor(model, ws, layout, q, qd, qdd, detail::results(ws).Y, false);
  return ws.Y();
}

void slotine_li_regressor_into(const Model& model, Workspace& ws, const ParameterLayout& layout,
                               const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                               const VectorRef& qdd_r, Eigen::Ref<Eigen::MatrixXd> Y) {
  detail::slotine_li(model, ws, layout, q, qd, qd_r, qdd_r, Y, true);
}

const Eigen::MatrixXd& slotine_li_regressor(const Model& model, Workspace& ws,
                                            const ParameterLayout& layout, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& qd_r,
                                            const VectorRef& qdd_r) {
  detail::slotine_li(model, ws, layout, q, qd, qd_r, qdd_r, detail::results(ws).Y, false);
  return ws.Y();
}

namespace {

/// The standard regressor's Y theta into tau, with the checks naming `fn`.
void checked_regressor_times(const char* fn, const Model& model, Workspace& ws,
                             const ParameterLayout& layout, const VectorRef& q, const VectorRef& qd,
                             const VectorRef& qdd, const VectorRef& theta,
                             Eigen::Ref<Eigen::VectorXd> tau) {
  detail::check_layout(fn, model, ws, layout);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "qdd", qdd, model, ws);
  detail::check_arg(fn, "theta", theta, layout.size(), "layout.size()", model, ws);
  detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::rnea(model, ws.scratch(), q, qd, qdd.data(), theta.data(), true, tau);
  detail::add_joint_torques(model, layout, qd.data(), qdd.data(), theta, tau);
}

/// The standard regressor's Y^T s into ys, with the checks naming `fn`.
void checked_regressor_transpose_times(const char* fn, const Model& model, Workspace& ws,
                                       const ParameterLayout& layout, const VectorRef& q,
                                       const VectorRef& qd, const VectorRef& qdd,
                                       const VectorRef& s, Eigen::Ref<Eigen::VectorXd> ys) {
  detail::check_layout(fn, model, ws, layout);
  detail::check_q(fn, q, model, ws);
  detail::check_v(fn, "qd", qd, model, ws);
  detail::check_v(fn, "qdd", qdd, model, ws);
  detail::check_v(fn, "s", s, model, ws);
  detail::check_output(fn, "ys", ys.size(), 1, layout.size(), 1, model);
  // The standard form is the Slotine-Li one at qd_r = qd, qdd_r = qdd.
  detail::slotine_li_pass(model, ws.scratch(), q.data(), qd.data(), qd.data(), qdd.data(), nullptr,
                          nullptr, s.data(), ys.data());
  detail::add_joint_transpose(model, layout, qd.data(), qdd.data(), s, ys);
}

/// The Slotine-Li regressor's Y theta into tau, with the checks naming `fn`.
void checked_slotine_li_times(const char* fn, const Model& model, Workspace& ws,
                              const ParameterLayout& layout, const VectorRef& q,
                              const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
                              const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau) {
  detail::check_slotine_li_state(fn, model, ws, layout, q, qd, qd_r, qdd_r);
  detail::check_arg(fn, "theta", theta, layout.size(), "layout.size()", model, ws);
  detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::slotine_li_times_unchecked(model, ws, layout, q, qd, qd_r, qdd_r, theta, tau);
}

/// The Slotine-Li regressor's Y^T s into ys, with the checks naming `fn`.
void checked_slotine_li_transpose_times(const char* fn, const Model& model, Workspace& ws,
                                        const ParameterLayout& layout, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qd_r,
                                        const VectorRef& qdd_r, const VectorRef& s,
                                        Eigen::Ref<Eigen::VectorXd> ys) {
  detail::check_slotine_li_state(fn, model, ws, layout, q, qd, qd_r, qdd_r);
  detail::check_v(fn, "s", s, model, ws);
  detail::check_output(fn, "ys", ys.size(), 1, layout.size(), 1, model);
  detail::slotine_li_transpose_times_unchecked(model, ws, layout, q, qd, qd_r, qdd_r, s, ys);
}

/// Both Slotine-Li products from one forward pass, with the checks naming `fn`.
void checked_slotine_li_times_and_transpose_times(
    const char* fn, const Model& model, Workspace& ws, const ParameterLayout& layout,
    const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
    const VectorRef& theta, const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau,
    Eigen::Ref<Eigen::VectorXd> ys) {
  detail::check_slotine_li_state(fn, model, ws, layout, q, qd, qd_r, qdd_r);
  detail::check_arg(fn, "theta", theta, layout.size(), "layout.size()", model, ws);
  detail::check_v(fn, "s", s, model, ws);
  detail::check_output(fn, "tau", tau.size(), 1, model.nv(), 1, model);
  detail::check_output(fn, "ys", ys.size(), 1, layout.size(), 1, model);
  detail::slotine_li_times_and_transpose_times_unchecked(model, ws, layout, q, qd, qd_r, qdd_r,
                                                         theta, s, tau, ys);
}

}  // namespace

const Eigen::VectorXd& inverse_dynamics_regressor_times(const Model& model, Workspace& ws,
                                                        const ParameterLayout& layout,
                                                        const VectorRef& q, const VectorRef& qd,
                                                        const VectorRef& qdd, const VectorRef& theta) {
  checked_regressor_times("inverse_dynamics_regressor_times", model, ws, layout, q, qd, qdd, theta,
                          detail::results(ws).tau);
  return ws.tau();
}

void inverse_dynamics_regressor_times_into(const Model& model, Workspace& ws,
                                           const ParameterLayout& layout, const VectorRef& q,
                                           const VectorRef& qd, const VectorRef& qdd,
                                           const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau) {
  checked_regressor_times("inverse_dynamics_regressor_times_into", model, ws, layout, q, qd, qdd,
                          theta, tau);
}

const Eigen::VectorXd& slotine_li_regressor_times(const Model& model, Workspace& ws,
                                                  const ParameterLayout& layout, const VectorRef& q,
                                                  const VectorRef& qd, const VectorRef& qd_r,
                                                  const VectorRef& qdd_r, const VectorRef& theta) {
  checked_slotine_li_times("slotine_li_regressor_times", model, ws, layout, q, qd, qd_r, qdd_r,
                           theta, detail::results(ws).tau);
  return ws.tau();
}

void slotine_li_regressor_times_into(const Model& model, Workspace& ws,
                                     const ParameterLayout& layout, const VectorRef& q,
                                     const VectorRef& qd, const VectorRef& qd_r,
                                     const VectorRef& qdd_r, const VectorRef& theta,
                                     Eigen::Ref<Eigen::VectorXd> tau) {
  checked_slotine_li_times("slotine_li_regressor_times_into", model, ws, layout, q, qd, qd_r, qdd_r,
                           theta, tau);
}

const Eigen::VectorXd& inverse_dynamics_regressor_transpose_times(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qdd, const VectorRef& s) {
  checked_regressor_transpose_times("inverse_dynamics_regressor_transpose_times", model, ws, layout,
                                    q, qd, qdd, s, detail::results(ws).regressor_product);
  return ws.regressor_product();
}

void inverse_dynamics_regressor_transpose_times_into(const Model& model, Workspace& ws,
                                                     const ParameterLayout& layout,
                                                     const VectorRef& q, const VectorRef& qd,
                                                     const VectorRef& qdd, const VectorRef& s,
                                                     Eigen::Ref<Eigen::VectorXd> ys) {
  checked_regressor_transpose_times("inverse_dynamics_regressor_transpose_times_into", model, ws,
                                    layout, q, qd, qdd, s, ys);
}

const Eigen::VectorXd& slotine_li_regressor_transpose_times(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r, const VectorRef& s) {
  checked_slotine_li_transpose_times("slotine_li_regressor_transpose_times", model, ws, layout, q,
                                     qd, qd_r, qdd_r, s, detail::results(ws).regressor_product);
  return ws.regressor_product();
}

void slotine_li_regressor_transpose_times_into(const Model& model, Workspace& ws,
                                               const ParameterLayout& layout, const VectorRef& q,
                                               const VectorRef& qd, const VectorRef& qd_r,
                                               const VectorRef& qdd_r, const VectorRef& s,
                                               Eigen::Ref<Eigen::VectorXd> ys) {
  checked_slotine_li_transpose_times("slotine_li_regressor_transpose_times_into", model, ws, layout,
                                     q, qd, qd_r, qdd_r, s, ys);
}

void slotine_li_regressor_times_and_transpose_times(const Model& model, Workspace& ws,
                                                    const ParameterLayout& layout, const VectorRef& q,
                                                    const VectorRef& qd, const VectorRef& qd_r,
                                                    const VectorRef& qdd_r, const VectorRef& theta,
                                                    const VectorRef& s) {
  checked_slotine_li_times_and_transpose_times(
      "slotine_li_regressor_times_and_transpose_times", model, ws, layout, q, qd, qd_r, qdd_r,
      theta, s, detail::results(ws).tau, detail::results(ws).regressor_product);
}

void slotine_li_regressor_times_and_transpose_times_into(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r, const VectorRef& theta,
    const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau, Eigen::Ref<Eigen::VectorXd> ys) {
  checked_slotine_li_times_and_transpose_times(
      "slotine_li_regressor_times_and_transpose_times_into", model, ws, layout, q, qd, qd_r, qdd_r,
      theta, s, tau, ys);
}

namespace detail {

void slotine_li_times_unchecked(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                                const VectorRef& qdd_r, const VectorRef& theta,
                                Eigen::Ref<Eigen::VectorXd> tau) {
  slotine_li_rnea(model, ws.scratch(), q, qd, qd_r, qdd_r, theta.data(), tau);
  add_joint_torques(model, layout, qd_r.data(), qdd_r.data(), theta, tau);
}

void slotine_li_transpose_times_unchecked(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                          const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r, const VectorRef& s,
                                          Eigen::Ref<Eigen::VectorXd> ys) {
  slotine_li_pass(model, ws.scratch(), q.data(), qd.data(), qd_r.data(), qdd_r.data(), nullptr,
                  nullptr, s.data(), ys.data());
  add_joint_transpose(model, layout, qd_r.data(), qdd_r.data(), s, ys);
}

void slotine_li_times_and_transpose_times_unchecked(const Model& model, Workspace& ws,
                                                    const ParameterLayout& layout, const VectorRef& q,
                                                    const VectorRef& qd, const VectorRef& qd_r,
                                                    const VectorRef& qdd_r, const VectorRef& theta,
                                                    const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau,
                                                    Eigen::Ref<Eigen::VectorXd> ys) {
  // One pass: the virtual velocity u of the transpose product rides along the torque's forward
  // recursion.
  slotine_li_pass(model, ws.scratch(), q.data(), qd.data(), qd_r.data(), qdd_r.data(), theta.data(),
                  tau.data(), s.data(), ys.data());
  add_joint_torques_and_transpose(model, layout, qd_r.data(), qdd_r.data(), theta, s, tau, ys);
}

}  // namespace detail

}  // namespace ardl
