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
/// Periodic with period 1 / f.
struct FourierTrajectory {
  double base_frequency_hz = 0.1;
  Eigen::VectorXd q0;  ///< n
  Eigen::MatrixXd a, b;  ///< n x harmonics

  int harmonics() const { return static_cast<int>(a.cols()); }
  double period() const { return 1.0 / base_frequency_hz; }
  /// @throws DimensionError (a, b not q0.size() x harmonics, q, qd, qdd not q0.size()),
  ///         NonFiniteError (t, q0, a, b), InvalidArgumentError (base_frequency_hz).
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const;
};

struct ExcitationOptions {
  double base_frequency_hz = 0.1;
  int harmonics = 5;
  /// Fraction of each position range and velocity limit left unused.
  double margin = 0.1;
  /// Velocity bound for joints without one (rad/s or m/s).
  double default_velocity_limit = 2.0;
  int condition_samples = 100;  ///< states per period used for cond(W_b)
  int iterations = 200;         ///< random-search iterations
  unsigned seed = 1;
};

/// Condition number of the base regressor stacked over `samples` states of one period.
/// @throws DimensionError (layout, base, trajectory sizes), NonFiniteError (trajectory),
///         InvalidArgumentError (samples < 1, base frequency).
double excitation_condition_number(const Model& model, const ParameterLayout& layout,
                                   const BaseParameters& base, const FourierTrajectory& trajectory,
                                   int samples);

/// A trajectory within limits (positions within the range shrunk by the margin around its middle,
/// velocities within the shrunk limits, checked on a fine grid), found by random search that
/// lowers cond(W_b).
/// @throws InvalidArgumentError for an option outside its range, DimensionError (layout, base).
FourierTrajectory optimize_excitation(const Model& model, const ParameterLayout& layout,
                                      const BaseParameters& base, const ExcitationOptions& options = {});

}  // namespace ardl
