// Rigid-body dynamics  M(q) qdd + C(q, qd) qd + g(q) = tau.
//
// Every function takes the state it needs (no hidden "call X first"), checks sizes (always) and
// finiteness (unless ws.set_check_finite(false)), writes its result into the workspace and returns
// a reference to it; the *_into variants write into a caller's buffer instead. None allocates.
// Each has an overload taking `theta`, a caller's inertial parameter vector (10 per body, the
// order of Model::parameters(); need not be physical), used instead of the model's.
// Joint damping and friction of the model are not part of these functions.
#pragma once

#include <Eigen/Core>

#include "ardl/core/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl {

/// A read-only view of a double column vector: binds an Eigen::VectorXd, a segment or a matrix
/// column without a copy (other expressions are evaluated into a temporary, which allocates).
using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

///@{
/// Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q) by the recursive Newton-Euler algorithm
/// (docs/algorithms.md §1.2, §2): equal to Y(q, qd, qdd) theta for the inertial columns of the
/// regressor. O(n), no allocation.
///
/// Shapes: q: model.nq(); qd, qdd: model.nv(); theta (model.parameters() in the first form):
/// 10 * model.num_bodies(). The first two forms return ws.tau() (size nv); the _into forms
/// write tau (size nv) instead and leave ws.tau() as it was.
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd, qdd or a caller's theta
///         (unless ws.set_check_finite(false)).
const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd);
const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd,
                                        const VectorRef& theta);
void inverse_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& qdd,
                           Eigen::Ref<Eigen::VectorXd> tau);
void inverse_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> tau);
///@}

///@{
/// Joint-space mass matrix M(q), composite rigid-body algorithm, O(n d) for depth d (O(n^2) on
/// a chain), no allocation. M is symmetric; it is positive definite for physical parameters
/// except where a joint moves no inertia about itself (a massless subtree: its row and column
/// are zero; two coaxial joints around a massless body; docs/numerical_behaviour.md). Every
/// entry is written (zero for bodies on different branches).
///
/// Shapes: q: model.nq(); theta: 10 * model.num_bodies(). The first two forms return ws.M()
/// (nv x nv); the _into forms write M (nv x nv) instead.
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q or a caller's theta (unless
///         ws.set_check_finite(false)).
const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q);
const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                   const VectorRef& theta);
void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                      Eigen::Ref<Eigen::MatrixXd> M);
void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& theta,
                      Eigen::Ref<Eigen::MatrixXd> M);
///@}

///@{
/// The Christoffel-consistent Coriolis matrix C(q, qd): C_ij = sum_k Gamma_ijk qd_k, so that
/// dM/dt - 2C is skew-symmetric and C(q, u) w = C(q, w) u (with spherical or floating joints,
/// whose velocities are body-frame quasi-velocities, dM/dt = C + C^T still holds and the symmetry
/// does not: docs/conventions.md, "Dynamics"). Recursive algorithm of Echeandia & Wensing (2021,
/// docs/algorithms.md §3.4), O(n d) for depth d, no allocation.
///
/// Shapes: q: model.nq(); qd: model.nv(); theta: 10 * model.num_bodies(). The first two forms
/// return ws.C() (nv x nv); the _into forms write C (nv x nv) instead.
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd or a caller's theta
///         (unless ws.set_check_finite(false)).
const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd);
const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd, const VectorRef& theta);
void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, Eigen::Ref<Eigen::MatrixXd> C);
void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, const VectorRef& theta,
                          Eigen::Ref<Eigen::MatrixXd> C);
///@}

///@{
/// C(q, qd) qd (Coriolis and centrifugal torques: Newton-Euler without gravity and with
/// qdd = 0), O(n), no allocation. Result in ws.tau() (size nv); the _into forms write out (size
/// nv) instead and leave ws.tau() as it was.
///
/// Shapes: q: model.nq(); qd: model.nv(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd or a caller's theta
///         (unless ws.set_check_finite(false)).
const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd);
const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd,
                                               const VectorRef& theta);
void coriolis_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> out);
void coriolis_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                  const VectorRef& qd, const VectorRef& theta,
                                  Eigen::Ref<Eigen::VectorXd> out);
///@}

///@{
/// C(q, qd)^T qd = d/dq (qd^T M qd / 2), O(n), no allocation; the same for every C with
/// dM/dt = C + C^T. Result in ws.ctqd() (size nv); the _into forms write out (size nv) instead
/// and leave ws.ctqd() as it was.
///
/// Shapes: q: model.nq(); qd: model.nv(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd or a caller's theta
///         (unless ws.set_check_finite(false)).
const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd);
const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd,
                                                         const VectorRef& theta);
void coriolis_transpose_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                            const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> out);
void coriolis_transpose_times_velocity_into(const Model& model, Workspace& ws, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& theta,
                                            Eigen::Ref<Eigen::VectorXd> out);
///@}

///@{
/// Gravity torques g(q) = inverse dynamics at qd = qdd = 0, O(n), no allocation.
///
/// Shapes: q: model.nq(); theta: 10 * model.num_bodies(). The first two forms return ws.g()
/// (size nv); the _into forms write g (size nv) instead.
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q or a caller's theta (unless
///         ws.set_check_finite(false)).
const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q);
const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& theta);
void gravity_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                          Eigen::Ref<Eigen::VectorXd> g);
void gravity_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> g);
///@}

///@{
/// M qdd_r + C(q, qd) qd_r + g with the Christoffel C, O(n) (recursive Slotine-Li form,
/// docs/algorithms.md §3.2; equals inverse_dynamics when qd_r = qd, qdd_r = qdd, and
/// Y_SL(q, qd, qd_r, qdd_r) theta for the inertial columns). No allocation. Result in ws.tau()
/// (size nv); the _into forms write tau (size nv) instead and leave ws.tau() as it was.
///
/// Shapes: q: model.nq(); qd, qd_r, qdd_r: model.nv(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd, qd_r, qdd_r or a caller's
///         theta (unless ws.set_check_finite(false)).
const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r);
const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r, const VectorRef& theta);
void slotine_li_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
                             Eigen::Ref<Eigen::VectorXd> tau);
void slotine_li_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                             const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r,
                             const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau);
///@}

///@{
/// qdd = M^{-1} (tau - C qd - g) by the articulated-body algorithm, O(n), no allocation (the
/// error path builds its message). The first two forms return ws.qdd() (size nv);
/// the _into forms write qdd (size nv) instead.
///
/// Shapes: q: model.nq(); qd, tau: model.nv(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd, tau or a caller's theta
///         (unless ws.set_check_finite(false)).
/// @throws PhysicalConsistencyError if M is singular to working precision (a joint that moves no
///         mass, two joints that move the same bodies about one line: an articulated inertia
///         at or below 1e-12 of its value before projection) or an articulated inertia is
///         clearly negative (theta is not physical; a non-physical theta that keeps every
///         articulated inertia positive is not detected).
const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau);
const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau,
                                        const VectorRef& theta);
void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau,
                           Eigen::Ref<Eigen::VectorXd> qdd);
void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> qdd);
///@}

///@{
/// Kinetic energy qd^T M(q) qd / 2 = sum_i v_i^T I_i v_i / 2, O(n), no allocation; no
/// workspace result member is written.
///
/// Shapes: q: model.nq(); qd: model.nv(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q, qd or a caller's theta
///         (unless ws.set_check_finite(false)).
double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd);
double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& theta);
///@}
///@{
/// Potential energy -sum_i m_i gravity . c_i (c_i the centre of mass of body i in the base
/// frame; zero at the base origin), so that its gradient is g(q). O(n), no allocation; no
/// workspace result member is written.
///
/// Shapes: q: model.nq(); theta: 10 * model.num_bodies().
/// @throws DimensionError if an argument has the wrong size or ws was made for a model of
///         another shape; NonFiniteError for NaN or infinity in q or a caller's theta (unless
///         ws.set_check_finite(false)).
double potential_energy(const Model& model, Workspace& ws, const VectorRef& q);
double potential_energy(const Model& model, Workspace& ws, const VectorRef& q,
                        const VectorRef& theta);
///@}

}  // namespace ardl
