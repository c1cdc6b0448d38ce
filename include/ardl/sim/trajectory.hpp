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
  virtual int size() const = 0;
  /// q_d, qd_d, qdd_d at time t (each of size size()). Must not allocate.
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                        Eigen::Ref<Eigen::VectorXd> qdd) const = 0;
};

struct FourierTrajectoryOptions {
  double period = 10.0;  ///< s, fundamental period T (w0 = 2 pi / T)
  int harmonics = 3;     ///< K
  /// |q_d - c| stays within position_margin times the distance from c to the nearer limit.
  double position_margin = 0.8;
  /// |qd_d| stays within velocity_margin times the velocity limit.
  double velocity_margin = 0.8;
  /// An upper bound on |q_d - c| on every joint (rad or m), needed for joints without limits.
  double max_amplitude = std::numeric_limits<double>::infinity();
  unsigned seed = 1;  ///< of the phases
  /// Centre c per joint; empty: the middle of each joint's range (0 where unlimited).
  Eigen::VectorXd center;
};

/// A finite Fourier series per joint,
///   q_d,i(t) = c_i + sum_{k=1..K} a_ik sin(k w0 t + phi_ik),  a_ik = s_i / k,
/// with phases phi_ik drawn uniformly from [0, 2 pi) (seeded) and the scale s_i the largest
/// for which the bounds sum_k |a_ik| on |q_d,i - c_i| and w0 sum_k k |a_ik| on |qd_d,i| respect
/// the margins and max_amplitude. Every harmonic moves every joint, so the motion is smooth,
/// periodic (period T) and exciting; qd_d and qdd_d are its exact derivatives.
class FourierTrajectory : public Trajectory {
 public:
  /// @throws InvalidArgumentError (options out of range, a centre outside the limits, a joint
  ///         with neither limits nor max_amplitude), DimensionError (center size).
  explicit FourierTrajectory(const Model& model, const FourierTrajectoryOptions& options = {});
  /// Explicit coefficients: amplitude and phase are nv x K, w0 in rad/s.
  FourierTrajectory(Eigen::VectorXd center, Eigen::MatrixXd amplitude, Eigen::MatrixXd phase, double w0);

  int size() const override { return static_cast<int>(center_.size()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const override;

  const Eigen::VectorXd& center() const { return center_; }
  const Eigen::MatrixXd& amplitude() const { return amplitude_; }
  const Eigen::MatrixXd& phase() const { return phase_; }
  double frequency() const { return w0_; }
  /// Guaranteed bounds on |q_d - c| and |qd_d| per joint (sums of the harmonics' magnitudes).
  Eigen::VectorXd position_bound() const;
  Eigen::VectorXd velocity_bound() const;

 private:
  Eigen::VectorXd center_;
  Eigen::MatrixXd amplitude_, phase_;
  double w0_ = 0.0;
};

}  // namespace ardl::sim
