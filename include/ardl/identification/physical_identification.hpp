// Physically consistent identification: least squares on the full parameters subject to every
// body's pseudo-inertia being positive definite (Wensing, Kim & Slotine 2017), solved with a
// log-det barrier and damped Newton steps (algorithms.md §7.3); no SDP solver needed.
#pragma once

#include <Eigen/Core>

#include "ardl/identification/least_squares.hpp"

namespace ardl {

struct PhysicalIdentificationOptions {
  /// Feasible starting point (full layout vector); empty: 1 kg, COM at the origin and
  /// 0.01 kg m^2 about every axis for each body, zero joint parameters.
  Eigen::VectorXd initial;
  /// Parameters that the data do not determine (the null space of W) are drawn towards `prior`
  /// (default: the starting point) by regularization * mean(diag(W^T W)) / 2 |theta - prior|^2.
  /// Without it the problem is unbounded: -log det J falls without limit as an unobservable
  /// inertia (say Ixx of a link turning about z) grows.
  Eigen::VectorXd prior;
  double regularization = 1e-8;
  /// Margin: J_i - epsilon 1 must stay positive definite.
  double epsilon = 0.0;
  /// Stop when the barrier's duality-gap bound 4 nb / t is below this fraction of the squared residual.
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

/// `problem` must use the full layout (not reduced to base parameters).
/// @throws DimensionError if W does not have layout.size() columns, PhysicalConsistencyError if
///         options.initial is not strictly feasible.
PhysicalIdentificationResult identify_physically_consistent(
    const Model& model, const ParameterLayout& layout, const RegressionProblem& problem,
    const PhysicalIdentificationOptions& options = {});

}  // namespace ardl
