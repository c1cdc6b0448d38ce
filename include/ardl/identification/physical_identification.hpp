// Physically consistent identification: least squares on the full parameters subject to every
// body's pseudo-inertia being positive definite (Wensing, Kim & Slotine 2017) and every joint's
// viscous friction, Coulomb friction and armature being non-negative, solved with log-det and log
// barriers and damped Newton steps (docs/algorithms.md §7.3); no SDP solver needed.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ardl/identification/least_squares.hpp"

namespace ardl {

struct PhysicalIdentificationOptions {
  /// Feasible starting point (full layout vector); empty: 1 kg, COM at the origin and
  /// 0.01 kg m^2 about every axis for each body, joint parameters as below. Joint parameters
  /// that must be positive (Fv, Fc, Ia) and are not (the file's zero friction, say) start at
  /// 1e-3 instead: the problem is convex, the start changes the path, not the answer.
  Eigen::VectorXd initial;
  /// Parameters that the data do not determine (the null space of W) are drawn towards `prior`
  /// (default: the starting point) by
  ///   regularization * mean(diag(W^T W)) / 2 * sum_k prior_weights_k (theta_k - prior_k)^2.
  /// Without it the problem is unbounded: -log det J falls without limit as an unobservable
  /// inertia (say Ixx of a link turning about z) grows.
  Eigen::VectorXd prior;
  double regularization = 1e-8;
  /// Weight of each parameter in the prior term (layout order, each >= 0 and finite); empty:
  /// all 1. A large weight holds a parameter near its prior where the data say little; 0 leaves
  /// it to the data alone.
  Eigen::VectorXd prior_weights;
  /// Parameters held at their starting value (layout indices; e.g. a rotor inertia taken from a
  /// data sheet). The others are identified given them.
  std::vector<int> fixed;
  /// Margin: J_i - epsilon 1 must stay positive definite, and Fv, Fc, Ia at least epsilon.
  double epsilon = 0.0;
  /// Stop when the barrier's duality-gap bound m / t is below this fraction of the squared residual.
  double relative_gap = 1e-10;
  int max_newton_iterations = 400;
};

struct PhysicalIdentificationResult {
  Eigen::VectorXd theta;                 ///< full parameters (layout order), physically consistent
  double residual_rms = 0.0;             ///< rms of T - W theta
  Eigen::VectorXd min_pseudo_inertia_eigenvalue;  ///< per body, > epsilon
  int newton_iterations = 0;
  bool converged = false;
};

/// `problem` must use the full layout (not reduced to base parameters). Physically consistent
/// means: every body's pseudo-inertia positive definite (mass positive, the rotational inertia
/// satisfying the triangle inequalities about the centre of mass) and, for each joint column of
/// the layout, Fv >= 0, Fc >= 0 and Ia >= 0 (Fo, a torque offset, has either sign).
/// @throws DimensionError if W does not have layout.size() columns, T not W.rows() entries or an
///         option has the wrong size, NonFiniteError for NaN or inf in W, T, options.initial or
///         options.prior, InvalidArgumentError for a negative or non-finite prior weight,
///         regularization or epsilon, a relative_gap not positive and finite, a negative
///         max_newton_iterations or an unknown fixed index, PhysicalConsistencyError if
///         options.initial's bodies are not strictly feasible.
PhysicalIdentificationResult identify_physically_consistent(
    const Model& model, const ParameterLayout& layout, const RegressionProblem& problem,
    const PhysicalIdentificationOptions& options = {});

}  // namespace ardl
