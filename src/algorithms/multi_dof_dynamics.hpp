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

}  // namespace ardl::detail
