// Excitation trajectories for identification: a finite Fourier series per joint (Swevers et al.
// 1997) within position and velocity limits, optimised for the condition number of the stacked
// base regressor.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl {

/// q_j(t) = q0_j + sum_l a_jl / (w l) sin(w l t) - b_jl / (w l) cos(w l t), w = 2 pi f.
/// Periodic with period 1 / f. (The identification trajectory of Swevers et al.; the tracking
/// experiments' reference is ardl::sim::FourierTrajectory.)
struct FourierTrajectory {
  double base_frequency_hz = 0.1;  ///< f, Hz (positive and finite for evaluate())
  Eigen::VectorXd q0;  ///< centre of each joint's motion (size n)
  ///@{
  /// Velocity amplitudes of the sine (a) and cosine (b) terms, n x harmonics each: qd_j(t) =
  /// sum_l a_jl cos(w l t) + b_jl sin(w l t).
  Eigen::MatrixXd a, b;
  ///@}

  /// Number of harmonics L (the columns of a).
  int harmonics() const { return static_cast<int>(a.cols()); }
  /// The period 1 / f in s.
  double period() const { return 1.0 / base_frequency_hz; }
  /// q(t), qd(t) and qdd(t) (each of size q0.size(), written into the caller's vectors).
  /// O(n L), no allocation.
  /// @throws DimensionError (a, b not q0.size() x harmonics, q, qd, qdd not q0.size()),
  ///         NonFiniteError (t, q0, a, b), InvalidArgumentError (base_frequency_hz).
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const;
};

/// Settings of optimize_excitation().
struct ExcitationOptions {
  double base_frequency_hz = 0.1;  ///< f of the trajectory, Hz; positive and finite
  int harmonics = 5;               ///< harmonics per joint, >= 1
  /// Fraction of each position range and velocity limit left unused, in [0, 1).
  double margin = 0.1;
  /// Velocity bound for joints without one (rad/s or m/s); positive and finite.
  double default_velocity_limit = 2.0;
  int condition_samples = 100;  ///< states per period used for cond(W_b), >= 1
  int iterations = 200;         ///< random-search iterations, >= 0
  unsigned seed = 1;            ///< of the random search: the result is deterministic for a seed
};

/// Condition number sigma_max / sigma_min of the base regressor W_b stacked over `samples`
/// states of one period (t = k T / samples, k = 0..samples-1: samples nv x b), infinity if W_b
/// is rank deficient. O(samples (n d + nv b^2)) (the regressors and an SVD), allocates.
/// @throws DimensionError (layout, base, trajectory sizes), NonFiniteError (trajectory),
///         InvalidArgumentError (samples < 1, base frequency).
double excitation_condition_number(const Model& model, const ParameterLayout& layout,
                                   const BaseParameters& base, const FourierTrajectory& trajectory,
                                   int samples);

/// A trajectory within limits (positions within the range shrunk by the margin around its middle,
/// velocities within the shrunk limits, checked on a fine grid), found by random search that
/// lowers cond(W_b). The range of each joint is its sampling range (docs/loading_models.md,
/// "Sampling ranges"): q0 is its middle. Deterministic for options.seed. Costs
/// options.iterations + 1 evaluations of excitation_condition_number() with
/// options.condition_samples states, each after scaling the trial into the limits on a grid of
/// 4000 points per period; allocates.
/// @throws InvalidArgumentError for an option outside its range, DimensionError (layout, base),
///         ModelError for a model with spherical or floating joints.
FourierTrajectory optimize_excitation(const Model& model, const ParameterLayout& layout,
                                      const BaseParameters& base, const ExcitationOptions& options = {});

}  // namespace ardl
