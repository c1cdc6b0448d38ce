// The scalar passes of the recursive Newton-Euler algorithm (kernels/joint_motion.hpp) that
// several entry points share: the Slotine-Li forward pass, with the forward recursion of the
// transpose product Y_SL^T s in the same pass (docs/algorithms.md §3.2, §3.3), and the backward
// pass.
#pragma once

#include <Eigen/Core>

#include "../workspace/scratch.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

/// One Slotine-Li pass at (q, qd, qd_r, qdd_r) with v from qd, the reference velocity w from
/// qd_r and alpha = X alpha_parent + v x S qd_r + S qdd_r (from the base acceleration -a_g):
/// - theta != nullptr: tau = M qdd_r + C(q, qd) qd_r + g with the Christoffel-consistent C
///   (body forces f = I alpha + B(I, v) w, B(I, v) w = (v x* I w - I (v x w) + w x* I v) / 2);
/// - sv != nullptr: the inertial part of Y_SL^T sv into ys[0, 10 nb), from the virtual velocity
///   u = X u_parent + S sv: per body A(alpha - v x w / 2)^T u - (A(w)^T (v x u) + A(v)^T (w x u)) / 2,
///   A(x) pi = I(pi) x.
/// qd_r = qd and qdd_r = qdd give the standard forms (RNEA and Y^T s). Uses s.X, s.f and, off a
/// chain, s.v, s.w, s.a and s.Sd as scratch; no checks.
void slotine_li_pass(const Model& model, Scratch& s, const double* q, const double* qd,
                     const double* qd_r, const double* qdd_r, const double* theta,
                     double* tau, const double* sv, double* ys);

/// RNEA of a model with Model::floating_base_subtree(): the root's six rows from its own force and
/// what the subtree (moving_base_rnea on it) passes to it. qd or qdd == nullptr means zero.
void floating_base_rnea(const Model& model, Scratch& s, const double* q, const double* qd,
                        const double* qdd, const double* theta, bool with_gravity, double* tau);

/// The backward pass of inverse dynamics: tau_i = S_i . f_i with f_parent += X_i^T f_i, from the
/// body forces in s.f and the transforms in s.X (s.f is consumed). With base_force (6 entries,
/// [moment; force]), the forces the bodies on the base pass to it are added there, in base
/// coordinates.
void rnea_backward_pass(const Model& model, Scratch& s, double* tau, double* base_force = nullptr);

}  // namespace ardl::detail
