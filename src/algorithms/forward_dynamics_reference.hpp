// The reference implementation of forward dynamics (the articulated-body algorithm with Eigen
// spatial types and a 6 x 6 articulated inertia per body), which the tests compare the fast one
// with entry by entry, and which decides whether M is singular when the fast pass finds an
// articulated inertia too small to trust. Internal.
#pragma once

#include <Eigen/Core>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

struct Scratch;

/// Relative size below which an articulated inertia is rounding noise.
constexpr double kSingularRatio = 1e-12;

/// qdd = M^-1 (tau - h) for the parameters theta; no argument checks. Throws
/// PhysicalConsistencyError (naming `fn`) where M is singular to working precision or the
/// parameters are not physical.
void forward_dynamics_reference(const char* fn, const Model& model, Scratch& s, const VectorRef& q,
                                const VectorRef& qd, const VectorRef& tau, const VectorRef& theta,
                                Eigen::Ref<Eigen::VectorXd> qdd);

}  // namespace ardl::detail
