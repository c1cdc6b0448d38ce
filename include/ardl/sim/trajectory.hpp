// Reference trajectories for tracking experiments.
#pragma once

#include <limits>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::sim {

/// A desired joint trajectory q_d(t) with its first two time derivatives.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Number of joints n of q_d.
  virtual int size() const = 0;
  /// q_d, qd_d, qdd_d at time t (each of size size()). Must not allocate.
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                        Eigen::Ref<Eigen::VectorXd> qdd) const = 0;
};

/// Settings of FourierTrajectory(model, options).
struct FourierTrajectoryOptions {
  double period = 10.0;  ///< s, fundamental period T (w0 = 2 pi / T); positive and finite
  int harmonics = 3;     ///< K, >= 1
  /// |q_d - c| stays within position_margin times the distance from c to the nearer limit; in
  /// (0, 1].
  double position_margin = 0.8;
  /// |qd_d| stays within velocity_margin times the velocity limit; in (0, 1].
  double velocity_margin = 0.8;
  /// An upper bound on |q_d - c| on every joint (rad or m), needed for joints without limits;
  /// positive.
  double max_amplitude = std::numeric_limits<double>::infinity();
  unsigned seed = 1;  ///< of the phases
  /// Centre c per joint; empty: the middle of each joint's range (0 where unlimited).
  Eigen::VectorXd center;
};

/// A finite Fourier series per joint,
/// @code{.unparsed}
///   q_d,i(t) = c_i + sum_{k=1..K} a_ik sin(k w0 t + phi_ik),  a_ik = s_i / k,
/// @endcode
/// with phases phi_ik drawn uniformly from [0, 2 pi) (seeded) and the scale s_i the largest
/// for which the bounds sum_k |a_ik| on |q_d,i - c_i| and w0 sum_k k |a_ik| on |qd_d,i| respect
/// the margins and max_amplitude. Every harmonic moves every joint, so the motion is smooth,
/// periodic (period T) and exciting; qd_d and qdd_d are its exact derivatives.
class FourierTrajectory : public Trajectory {
 public:
  /// The series for `model` (size nv) with the options' period, harmonics, margins and seed.
  /// @throws InvalidArgumentError (options out of range, a centre outside the limits, a joint
  ///         with neither limits nor max_amplitude), DimensionError (center size).
  explicit FourierTrajectory(const Model& model, const FourierTrajectoryOptions& options = {});
  /// Explicit coefficients: center of size nv, amplitude and phase nv x K, w0 in rad/s.
  /// @throws DimensionError if amplitude and phase are not both nv x K, InvalidArgumentError if
  ///         a coefficient or w0 is not finite.
  FourierTrajectory(Eigen::VectorXd center, Eigen::MatrixXd amplitude, Eigen::MatrixXd phase, double w0);

  /// nv, the size of center().
  int size() const override { return static_cast<int>(center_.size()); }
  /// q_d, qd_d, qdd_d at time t (each of size size()). O(nv K), no allocation; t is not checked
  /// (a non-finite t gives non-finite outputs).
  /// @throws DimensionError if an output does not have size() entries.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const override;

  /// The centres c (size nv).
  const Eigen::VectorXd& center() const { return center_; }
  /// The amplitudes a_ik (nv x K).
  const Eigen::MatrixXd& amplitude() const { return amplitude_; }
  /// The phases phi_ik in rad (nv x K).
  const Eigen::MatrixXd& phase() const { return phase_; }
  /// The fundamental angular frequency w0 in rad/s.
  double frequency() const { return w0_; }
  ///@{
  /// Guaranteed bounds on |q_d - c| and |qd_d| per joint (sums of the harmonics' magnitudes:
  /// sum_k |a_ik| and w0 sum_k k |a_ik|), size nv; allocates the result.
  Eigen::VectorXd position_bound() const;
  Eigen::VectorXd velocity_bound() const;
  ///@}

 private:
  Eigen::VectorXd center_;
  Eigen::MatrixXd amplitude_, phase_;
  double w0_ = 0.0;
};

}  // namespace ardl::sim
