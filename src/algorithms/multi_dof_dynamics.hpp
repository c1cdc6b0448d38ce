// The dynamics of models with Spherical and Floating joints (and any single-coordinate joints
// beside them): the textbook recursions over each joint's motion subspace S_i (6 x nv_i,
// JointModel::subspace()), in body coordinates with Eigen spatial types. The public functions
// call these for a model with Model::has_multi_dof_joints(); for single-coordinate models they
// equal the fast passes to rounding, which the tests check. No argument checks; no allocation.
// Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// X^T F for each force column of F (6 x k): the forces in the parent's coordinates.
template <class Columns>
void forces_to_parent(const Transform& X, Columns& F) {
  for (Eigen::Index k = 0; k < F.cols(); ++k)
    F.col(k) = X.apply_transpose(Force::from_vector(F.col(k))).vector();
}

/// The backward pass over any joints: tau_i = S_i^T f_i (s.multi_dof[i].S), f_parent += X_i^T f_i,
/// from the body forces in s.f (consumed) and the transforms in s.X.
void multi_dof_backward_pass(const Model& model, Scratch& s, double* tau);

/// tau = RNEA(q, qd, qdd; theta), with or without gravity; qd or qdd == nullptr means zero. Fills s.X,
/// s.v, s.a and s.f.
void multi_dof_inverse_dynamics(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* qdd, const double* theta, bool with_gravity,
                                double* tau);

/// M(q; theta), both triangles (the composite-rigid-body algorithm). Fills s.X.
void multi_dof_mass_matrix(const Model& model, Scratch& s, const double* q, const double* theta,
                           Eigen::Ref<Eigen::MatrixXd> M);

/// qdd = M^-1 (tau - C qd - g) by the articulated-body algorithm with nv_i x nv_i joint blocks.
/// Throws PhysicalConsistencyError (naming `fn` and the joint) where M is singular to working
/// precision.
void multi_dof_forward_dynamics(const char* fn, const Model& model, Scratch& s, const double* q,
                                const double* qd, const double* tau, const double* theta,
                                double* qdd);

/// The Slotine-Li pass (docs/algorithms.md §3.2, §3.3) from one forward recursion: with theta,
/// tau = M qdd_r + C(q, qd) qd_r + g (the Christoffel C); with u (size nv), ys = Y_SL^T u
/// (10 per body, the inertial columns). Either output may be nullptr. qd_r = qd and qdd_r = qdd
/// give the standard forms. Fills s.X, s.v, s.w, s.a, s.f and (with u) s.Sd.
void multi_dof_slotine_li(const Model& model, Scratch& s, const double* q, const double* qd,
                          const double* qd_r, const double* qdd_r, const double* theta, double* tau,
                          const double* u, double* ys);

/// K with f = K pi the Christoffel-consistent force of one body with velocity v, reference
/// velocity w and reference acceleration alpha (its own coordinates; pi its 10 parameters):
/// K = A(alpha) + [(v x*) A(w) + (w x*) A(v) - A(v x w)] / 2, A(x) pi = I x.
Eigen::Matrix<double, 6, 10> slotine_li_force_block(const Motion& v, const Motion& w,
                                                    const Motion& alpha);

/// The inertial columns (the first 10 nb) of Y_SL(q, qd, qd_r, qdd_r), every entry written.
void multi_dof_slotine_li_regressor(const Model& model, Scratch& s, const double* q,
                                    const double* qd, const double* qd_r, const double* qdd_r,
                                    Eigen::Ref<Eigen::MatrixXd> C);

/// C(q, qd)^T qd (size nv): (C^T qd)_j = (v_j x S_j)^T times the momenta of j's subtree (the
/// joint's S is constant in its body, so v_j x S_j is its rate). Fills s.X, s.v and s.f.
void multi_dof_coriolis_transpose_times_velocity(const Model& model, Scratch& s, const double* q,
                                                 const double* qd, const double* theta, double* out);

/// The inertial columns of Y1 (Y1 theta = M qd), Yg (Yg theta = g) and Y3 (Y3 theta = C^T qd)
/// at (q, qd), the filtered regressor's momentum form (docs/algorithms.md §4.1): only the rows of
/// each body's joint and its ancestors are written. With `columns`, layout column c goes to
/// column columns[c] of the outputs, or nowhere where it is -1.
void multi_dof_momentum_and_gravity_regressors(const Model& model, Scratch& s, const double* q,
                                               const double* qd, Eigen::Ref<Eigen::MatrixXd> Y1,
                                               Eigen::Ref<Eigen::MatrixXd> Yg,
                                               Eigen::Ref<Eigen::MatrixXd> Y3, const int* columns);

/// d tau / d q and d tau / d qd of tau = RNEA(q, qd, qdd; theta) (docs/algorithms.md §3.5, column
/// k of d tau / d q the derivative along velocity coordinate k: q (+) e_k h, the tangent
/// direction of integrate()), every entry written; M, when not null, receives M(q; theta) and
/// tau, when not null, the torque (nv). Fills s.X, s.Xw, s.composite, s.f and s.derivatives'
/// v, a and P.
void multi_dof_rnea_derivatives(const Model& model, Scratch& s, const double* q, const double* qd,
                                const double* qdd, const double* theta,
                                Eigen::Ref<Eigen::MatrixXd> dq, Eigen::Ref<Eigen::MatrixXd> dqd,
                                Eigen::Ref<Eigen::MatrixXd>* M, double* tau);

/// The Christoffel Coriolis matrix C(q, qd) (docs/algorithms.md §3.4 with nv_i-column joint
/// blocks), every entry written.
void multi_dof_coriolis_matrix(const Model& model, Scratch& s, const double* q, const double* qd,
                               const double* theta, Eigen::Ref<Eigen::MatrixXd> C);

}  // namespace ardl::detail
