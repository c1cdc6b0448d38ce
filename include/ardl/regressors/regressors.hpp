// Regressors: matrices linear in the parameters theta of a ParameterLayout.
//
// Structure: the inertial block of body i in the row of joint j is non-zero only when i is in the
// subtree of j (for a chain: block upper triangular; row j depends on bodies i >= j). The
// per-joint columns (friction, armature) are diagonal. Only these blocks are computed: with the
// joint axes S_j and the body force blocks K_i (f_i = K_i pi_i) both in base coordinates, block
// (j, i) is S_j^T K_i, 42 multiply-adds (the six rotational-inertia columns produce no force),
// so the cost is O(n) for the blocks plus O(n d) for the entries (d: depth).
//
// All functions check sizes (and finiteness, unless ws.set_check_finite(false)), write into the
// workspace (which must be made with the same layout: Workspace(model, layout)) and allocate
// nothing. The *_into variants write every entry of a caller's nv x layout.size() matrix; into
// ws.Y() only the structurally non-zero entries are written (the rest stay zero from construction:
// about half the memory traffic on a chain).
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

///@{
/// Y(q, qd, qdd) with Y theta = inverse_dynamics(q, qd, qdd; theta) + tau_joint, where
/// tau_joint = Fv qd + Fc tanh(qd / width) + Fo + Ia qdd. O(n d) for depth d (the _into form
/// also zeroes the other entries: O(n p)), no allocation. inverse_dynamics_regressor returns
/// ws.Y() (read-only: only its structurally non-zero entries are rewritten);
/// inverse_dynamics_regressor_into writes every entry of Y instead.
///
/// Shapes: q: model.nq(); qd, qdd: model.nv(); the result nv x layout.size().
/// @throws DimensionError if an argument or Y has the wrong size, the layout was made for
///         another model, or ws was made for a model of another shape or not with this layout
///         (Workspace(model, layout)); NonFiniteError for NaN or infinity in q, qd or qdd
///         (unless ws.set_check_finite(false)).
const Eigen::MatrixXd& inverse_dynamics_regressor(const Model& model, Workspace& ws,
                                                  const ParameterLayout& layout, const VectorRef& q,
                                                  const VectorRef& qd, const VectorRef& qdd);
void inverse_dynamics_regressor_into(const Model& model, Workspace& ws, const ParameterLayout& layout,
                                     const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                                     Eigen::Ref<Eigen::MatrixXd> Y);
///@}

///@{
/// Slotine-Li regressor Y(q, qd, qd_r, qdd_r) with Y theta = M qdd_r + C(q, qd) qd_r + g + joint
/// terms on the reference (Fv qd_r + Fc tanh(qd_r / width) + Fo + Ia qdd_r), C the
/// Christoffel-consistent Coriolis matrix of coriolis_matrix(). Equals the standard regressor for
/// qd_r = qd, qdd_r = qdd. O(n d) (the _into form O(n p)), no allocation.
/// slotine_li_regressor returns ws.Y() (read-only, as for inverse_dynamics_regressor);
/// slotine_li_regressor_into writes every entry of Y instead.
///
/// Shapes: q: model.nq(); qd, qd_r, qdd_r: model.nv(); the result nv x layout.size().
/// @throws DimensionError if an argument or Y has the wrong size, the layout was made for
///         another model, or ws was made for a model of another shape or not with this layout;
///         NonFiniteError for NaN or infinity in q, qd, qd_r or qdd_r (unless
///         ws.set_check_finite(false)).
const Eigen::MatrixXd& slotine_li_regressor(const Model& model, Workspace& ws,
                                            const ParameterLayout& layout, const VectorRef& q,
                                            const VectorRef& qd, const VectorRef& qd_r,
                                            const VectorRef& qdd_r);
void slotine_li_regressor_into(const Model& model, Workspace& ws, const ParameterLayout& layout,
                               const VectorRef& q, const VectorRef& qd, const VectorRef& qd_r,
                               const VectorRef& qdd_r, Eigen::Ref<Eigen::MatrixXd> Y);
///@}

///@{
/// Y theta without forming Y, O(n), no allocation (a torque for a parameter estimate): the
/// standard regressor's (inverse_dynamics_regressor_times) or the Slotine-Li regressor's
/// (slotine_li_regressor_times). Result in ws.tau() (size nv); the _into forms write tau (size
/// nv) instead and leave ws.tau() as it was.
///
/// Shapes: q: model.nq(); qd, qdd, qd_r, qdd_r: model.nv(); theta: layout.size() (need not be
/// physical).
/// @throws DimensionError if an argument has the wrong size, the layout was made for another
///         model, or ws was made for a model of another shape or not with this layout;
///         NonFiniteError for NaN or infinity in the state or theta (unless
///         ws.set_check_finite(false)).
const Eigen::VectorXd& inverse_dynamics_regressor_times(const Model& model, Workspace& ws,
                                                        const ParameterLayout& layout,
                                                        const VectorRef& q, const VectorRef& qd,
                                                        const VectorRef& qdd, const VectorRef& theta);
const Eigen::VectorXd& slotine_li_regressor_times(const Model& model, Workspace& ws,
                                                  const ParameterLayout& layout, const VectorRef& q,
                                                  const VectorRef& qd, const VectorRef& qd_r,
                                                  const VectorRef& qdd_r, const VectorRef& theta);
void inverse_dynamics_regressor_times_into(const Model& model, Workspace& ws,
                                           const ParameterLayout& layout, const VectorRef& q,
                                           const VectorRef& qd, const VectorRef& qdd,
                                           const VectorRef& theta, Eigen::Ref<Eigen::VectorXd> tau);
void slotine_li_regressor_times_into(const Model& model, Workspace& ws,
                                     const ParameterLayout& layout, const VectorRef& q,
                                     const VectorRef& qd, const VectorRef& qd_r,
                                     const VectorRef& qdd_r, const VectorRef& theta,
                                     Eigen::Ref<Eigen::VectorXd> tau);
///@}

///@{
/// Y^T s without forming Y, O(n), no allocation (the adaptation direction): the standard
/// regressor's or the Slotine-Li regressor's. Result in ws.regressor_product() (size
/// layout.size()); the _into forms write ys (size layout.size()) instead. Uses (Y^T s)_i = K_i^T u_i with u_i = X_i u_parent + S_i s_i
/// (docs/algorithms.md §2).
///
/// Shapes: q: model.nq(); qd, qdd, qd_r, qdd_r, s: model.nv().
/// @throws DimensionError if an argument has the wrong size, the layout was made for another
///         model, or ws was made for a model of another shape or not with this layout;
///         NonFiniteError for NaN or infinity in the state or s (unless
///         ws.set_check_finite(false)).
const Eigen::VectorXd& inverse_dynamics_regressor_transpose_times(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qdd, const VectorRef& s);
const Eigen::VectorXd& slotine_li_regressor_transpose_times(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r, const VectorRef& s);
void inverse_dynamics_regressor_transpose_times_into(const Model& model, Workspace& ws,
                                                     const ParameterLayout& layout,
                                                     const VectorRef& q, const VectorRef& qd,
                                                     const VectorRef& qdd, const VectorRef& s,
                                                     Eigen::Ref<Eigen::VectorXd> ys);
void slotine_li_regressor_transpose_times_into(const Model& model, Workspace& ws,
                                               const ParameterLayout& layout, const VectorRef& q,
                                               const VectorRef& qd, const VectorRef& qd_r,
                                               const VectorRef& qdd_r, const VectorRef& s,
                                               Eigen::Ref<Eigen::VectorXd> ys);
///@}

///@{
/// Y theta (into ws.tau(), size nv) and Y^T s (into ws.regressor_product(), size layout.size()) of
/// the Slotine-Li regressor at one state, sharing one forward pass: what each step of an
/// adaptive controller needs (the torque and the adaptation direction). Equal to the two calls
/// above, about 40 % cheaper. O(n), no allocation. The _into form writes tau (size nv) and ys
/// (size layout.size()) instead.
///
/// Shapes: q: model.nq(); qd, qd_r, qdd_r, s: model.nv(); theta: layout.size().
/// @throws DimensionError if an argument has the wrong size, the layout was made for another
///         model, or ws was made for a model of another shape or not with this layout;
///         NonFiniteError for NaN or infinity in the state, theta or s (unless
///         ws.set_check_finite(false)).
void slotine_li_regressor_times_and_transpose_times(const Model& model, Workspace& ws,
                                                    const ParameterLayout& layout, const VectorRef& q,
                                                    const VectorRef& qd, const VectorRef& qd_r,
                                                    const VectorRef& qdd_r, const VectorRef& theta,
                                                    const VectorRef& s);
void slotine_li_regressor_times_and_transpose_times_into(
    const Model& model, Workspace& ws, const ParameterLayout& layout, const VectorRef& q,
    const VectorRef& qd, const VectorRef& qd_r, const VectorRef& qdd_r, const VectorRef& theta,
    const VectorRef& s, Eigen::Ref<Eigen::VectorXd> tau, Eigen::Ref<Eigen::VectorXd> ys);
///@}

}  // namespace ardl
