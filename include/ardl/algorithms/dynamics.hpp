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

#include "ardl/algorithms/workspace.hpp"
#include "ardl/model/model.hpp"

namespace ardl {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

/// tau = M qdd + C qd + g by the recursive Newton-Euler algorithm, O(n). Result in ws.tau.
const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd);
const Eigen::VectorXd& inverse_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& qdd,
                                        const VectorRef& theta);
void inverse_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& qdd, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> tau);

/// Joint-space mass matrix M(q) (symmetric positive definite), composite rigid-body algorithm,
/// O(n d) for depth d. Result in ws.M.
const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q);
const Eigen::MatrixXd& mass_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                   const VectorRef& theta);
void mass_matrix_into(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& theta,
                      Eigen::Ref<Eigen::MatrixXd> M);

/// The Christoffel-consistent Coriolis matrix C(q, qd): C_ij = sum_k Gamma_ijk qd_k, so that
/// dM/dt - 2C is skew-symmetric and C(q, u) w = C(q, w) u. Recursive algorithm of Echeandia &
/// Wensing (2021), O(n d). Result in ws.C.
const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd);
const Eigen::MatrixXd& coriolis_matrix(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& qd, const VectorRef& theta);
void coriolis_matrix_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& qd, const VectorRef& theta,
                          Eigen::Ref<Eigen::MatrixXd> C);

/// C(q, qd) qd (Coriolis and centrifugal torques), O(n). Result in ws.tau.
const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd);
const Eigen::VectorXd& coriolis_times_velocity(const Model& model, Workspace& ws,
                                               const VectorRef& q, const VectorRef& qd,
                                               const VectorRef& theta);

/// C(q, qd)^T qd = d/dq (qd^T M qd / 2), O(n); the same for every C with dM/dt = C + C^T.
/// Result in ws.ctqd.
const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd);
const Eigen::VectorXd& coriolis_transpose_times_velocity(const Model& model, Workspace& ws,
                                                         const VectorRef& q, const VectorRef& qd,
                                                         const VectorRef& theta);

/// Gravity torques g(q), O(n). Result in ws.g.
const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q);
const Eigen::VectorXd& gravity_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                       const VectorRef& theta);
void gravity_torques_into(const Model& model, Workspace& ws, const VectorRef& q,
                          const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> g);

/// M qdd_r + C(q, qd) qd_r + g with the Christoffel C, O(n) (recursive Slotine-Li form;
/// equals inverse_dynamics when qd_r = qd, qdd_r = qdd). Result in ws.tau.
const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r);
const Eigen::VectorXd& slotine_li_torques(const Model& model, Workspace& ws, const VectorRef& q,
                                          const VectorRef& qd, const VectorRef& qd_r,
                                          const VectorRef& qdd_r, const VectorRef& theta);

/// qdd = M^{-1} (tau - C qd - g) by the articulated-body algorithm, O(n). Result in ws.qdd.
/// @throws PhysicalConsistencyError if M is singular to working precision (a joint that moves no
///         mass, two joints that move the same bodies about one line: an articulated inertia
///         at or below 1e-12 of its value before projection) or theta is not physical.
const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau);
const Eigen::VectorXd& forward_dynamics(const Model& model, Workspace& ws, const VectorRef& q,
                                        const VectorRef& qd, const VectorRef& tau,
                                        const VectorRef& theta);
void forward_dynamics_into(const Model& model, Workspace& ws, const VectorRef& q,
                           const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                           Eigen::Ref<Eigen::VectorXd> qdd);

/// Kinetic energy qd^T M qd / 2 and potential energy -sum_i m_i gravity . c_i (zero at the base
/// origin), O(n).
double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd);
double kinetic_energy(const Model& model, Workspace& ws, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& theta);
double potential_energy(const Model& model, Workspace& ws, const VectorRef& q);
double potential_energy(const Model& model, Workspace& ws, const VectorRef& q,
                        const VectorRef& theta);

}  // namespace ardl
