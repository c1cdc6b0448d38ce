// Physically consistent identification: least squares on the full parameters subject to every
// body's pseudo-inertia being positive definite (Wensing, Kim & Slotine 2017) and every joint's
// viscous friction, Coulomb friction and armature being non-negative, solved with log-det and log
// barriers and damped Newton steps (docs/algorithms.md §7.3); no SDP solver needed.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/identification/least_squares.hpp"

namespace ardl {

/// Settings of identify_physically_consistent().
struct PhysicalIdentificationOptions {
  /// Feasible starting point (full layout vector, size layout.size()); empty: 1 kg, COM at the
  /// origin and 0.01 kg m^2 about every axis for each body, joint parameters 0 and as below.
  /// Joint parameters that must be positive (Fv, Fc, Ia), are not held and are not above
  /// epsilon (the file's zero friction, say) start at max(1e-3, epsilon + 1e-3) instead: the
  /// problem is convex, the start changes the path, not the answer.
  Eigen::VectorXd initial;
  /// Parameters that the data do not determine (the null space of W) are drawn towards `prior`
  /// (default: the starting point) by
  /// @code{.unparsed}
  ///   regularization * mean(diag(W^T W)) / 2 * sum_k prior_weights_k (theta_k - prior_k)^2.
  /// @endcode
  /// Without it the problem is unbounded: -log det J falls without limit as an unobservable
  /// inertia (say Ixx of a link turning about z) grows.
  Eigen::VectorXd prior;
  /// The factor of the prior term above; non-negative and finite (0: no prior term).
  double regularization = 1e-8;
  /// Weight of each parameter in the prior term (layout order, each >= 0 and finite); empty:
  /// all 1. A large weight holds a parameter near its prior where the data say little; 0 leaves
  /// it to the data alone.
  Eigen::VectorXd prior_weights;
  /// Parameters held at their starting value (layout indices; say a rotor inertia taken from a
  /// data sheet). The others are identified given them. A held Fv, Fc or Ia must be >= 0.
  std::vector<int> fixed;
  /// Margin: J_i - epsilon 1 must stay positive definite, and Fv, Fc, Ia at least epsilon;
  /// non-negative and finite.
  double epsilon = 0.0;
  /// Stop when the barrier's duality-gap bound m / t is below this fraction of the squared
  /// residual; positive and finite.
  double relative_gap = 1e-10;
  /// Limit on the Newton steps over all barrier stages, >= 0 (0: the starting point is
  /// returned). A run that reaches it is not converged.
  int max_newton_iterations = 2000;
};

/// What identify_physically_consistent() returns.
struct PhysicalIdentificationResult {
  Eigen::VectorXd theta;                 ///< full parameters (layout order), physically consistent
  double residual_rms = 0.0;             ///< rms of T - W theta
  /// Smallest eigenvalue of each body's pseudo-inertia J_i at theta (size nb), > epsilon.
  Eigen::VectorXd min_pseudo_inertia_eigenvalue;
  int newton_iterations = 0;  ///< Newton steps taken, over all barrier stages
  /// True if the last barrier stage was centred (no decrease left that the objective resolves)
  /// and the duality-gap bound was below options.relative_gap; false if the iteration limit
  /// (options.max_newton_iterations, 100 steps in a stage, or 60 stages) ended the search first.
  bool converged = false;
};

/// `problem` must use the full layout (not reduced to base parameters). Physically consistent
/// means: every body's pseudo-inertia positive definite (mass positive, the rotational inertia
/// satisfying the triangle inequalities about the centre of mass) and, for each joint column of
/// the layout, Fv >= 0, Fc >= 0 and Ia >= 0 (Fo, a torque offset, has either sign).
/// O(rows p^2) once for W^T W, then O(p^3) per Newton step (an LDL^T factorisation of the
/// p x p Hessian) plus O(nb) 4x4 work per step and line-search trial; allocates.
/// @throws DimensionError if the layout was made for another model, W does not have
///         layout.size() columns, T not W.rows() entries or an option has the wrong size,
///         NonFiniteError for NaN or inf in W, T, options.initial or options.prior,
///         InvalidArgumentError for a negative or non-finite prior weight, regularization or
///         epsilon, a relative_gap not positive and finite, a negative max_newton_iterations or
///         an unknown fixed index, PhysicalConsistencyError if the starting point is not
///         strictly feasible (a body's J_i - epsilon 1 not positive definite) or a held Fv, Fc
///         or Ia is negative.
PhysicalIdentificationResult identify_physically_consistent(
    const Model& model, const ParameterLayout& layout, const RegressionProblem& problem,
    const PhysicalIdentificationOptions& options = {});

}  // namespace ardl
