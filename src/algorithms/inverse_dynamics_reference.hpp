// The reference implementation of inverse dynamics (the recursive Newton-Euler algorithm with
// Eigen spatial types), which the tests compare the fast one (inverse_dynamics.cpp) with entry by
// entry. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// tau = RNEA(q, qd, qdd; theta), with or without gravity; qdd == nullptr means zero. No
/// argument checks. Fills s.X, s.S, s.v, s.a and s.f.
void inverse_dynamics_reference(const Model& model, Scratch& s, const VectorRef& q,
                                const VectorRef& qd, const double* qdd, const double* theta,
                                bool with_gravity, Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace ardl::detail
