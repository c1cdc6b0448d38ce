// Reference trajectories for tracking experiments.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::sim {

/// A desired joint trajectory q_d(t) with its first two time derivatives.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Number of velocity coordinates (the robot's nv): the size of qd_d and qdd_d.
  virtual int size() const = 0;
  /// The size of q_d, the robot's nq: size() unless the robot has spherical or floating joints
  /// (a unit quaternion per such joint).
  virtual int configuration_size() const { return size(); }
  /// q_d (size configuration_size()), qd_d and qdd_d (size size()) at time t. On spherical and
  /// floating joints qd_d is the body velocity (Model's convention) and qdd_d its time
  /// derivative. Must not allocate.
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
  /// An upper bound on |q_d - c| on every joint (rad or m), and on each series of a spherical
  /// or floating joint; needed for joints without position limits; positive.
  double max_amplitude = std::numeric_limits<double>::infinity();
  unsigned seed = 1;  ///< of the phases
  /// Centre c, a configuration (size nq); empty: the middle of each joint's range (0 where
  /// unlimited), the identity rotation and zero position on spherical and floating joints.
  Eigen::VectorXd center;
};

/// A finite Fourier series per velocity coordinate,
/// @code{.unparsed}
///   theta_i(t) = sum_{k=1..K} a_ik sin(k w0 t + phi_ik),  a_ik = s_i / k,
/// @endcode
/// with phases phi_ik drawn uniformly from [0, 2 pi) (seeded) and the scale s_i the largest
/// for which the bounds sum_k |a_ik| on |theta_i| and w0 sum_k k |a_ik| on its rate respect the
/// margins and max_amplitude. Every harmonic moves every coordinate, so the motion is smooth,
/// periodic (period T) and exciting; qd_d and qdd_d are its exact derivatives.
///
/// A single-coordinate joint follows q_d,i = c_i + theta_i. A spherical joint turns about its
/// body's own axes, R_d = R_c exp(theta_x e_x) exp(theta_y e_y) exp(theta_z e_z) (R_c the
/// centre's rotation); a floating joint turns the same way about an origin that moves in the
/// centre's frame, T_d = T_c Trans(theta_vx, theta_vy, theta_vz) Rot(theta_wx, theta_wy,
/// theta_wz). qd_d is then the body velocity (twist) and qdd_d its time derivative, as Model
/// defines these joints' velocities. These joints have no position limits, so max_amplitude
/// bounds each series; each series' rate is held to at most a third of margin times the smallest
/// velocity limit of its three coordinates, which keeps every body-frame velocity coordinate
/// within margin times its limit.
class FourierTrajectory : public Trajectory {
 public:
  /// The series for `model` with the options' period, harmonics, margins and seed.
  /// @throws InvalidArgumentError (options out of range; a centre with a NaN or infinite entry,
  ///         outside the limits or with a quaternion whose norm is off 1 by more than
  ///         kQuaternionNormTolerance; a joint with neither limits nor max_amplitude),
  ///         DimensionError (center size).
  explicit FourierTrajectory(const Model& model, const FourierTrajectoryOptions& options = {});
  /// Explicit coefficients on single-coordinate joints: center of size nv, amplitude and phase
  /// nv x K, w0 in rad/s.
  /// @throws DimensionError if amplitude and phase are not both nv x K, InvalidArgumentError if
  ///         a coefficient or w0 is not finite.
  FourierTrajectory(Eigen::VectorXd center, Eigen::MatrixXd amplitude, Eigen::MatrixXd phase, double w0);
  /// Explicit coefficients for `model`: center a configuration (size nq; its quaternions are
  /// rescaled to unit norm), amplitude and phase nv x K (one series per velocity coordinate, as
  /// above), w0 in rad/s.
  /// @throws DimensionError (sizes), InvalidArgumentError (a coefficient or w0 not finite, a
  ///         non-unit quaternion in center).
  FourierTrajectory(const Model& model, Eigen::VectorXd center, Eigen::MatrixXd amplitude,
                    Eigen::MatrixXd phase, double w0);

  /// nv: the number of series, the size of qd_d and qdd_d.
  int size() const override { return static_cast<int>(amplitude_.rows()); }
  /// nq: the size of center() and q_d.
  int configuration_size() const override { return static_cast<int>(center_.size()); }
  /// q_d, qd_d, qdd_d at time t (sizes configuration_size(), size(), size()). O(nv K), no
  /// allocation.
  /// @throws DimensionError if an output has the wrong size, NonFiniteError for a NaN or
  ///         infinite t.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const override;

  /// The centre c (size nq).
  const Eigen::VectorXd& center() const { return center_; }
  /// The amplitudes a_ik (nv x K).
  const Eigen::MatrixXd& amplitude() const { return amplitude_; }
  /// The phases phi_ik in rad (nv x K).
  const Eigen::MatrixXd& phase() const { return phase_; }
  /// The fundamental angular frequency w0 in rad/s.
  double frequency() const { return w0_; }
  /// Guaranteed bounds on |theta_i| (sum_k |a_ik|), size nv: |q_d - c| on a single-coordinate
  /// joint; allocates the result.
  Eigen::VectorXd position_bound() const;
  /// Guaranteed bounds on |qd_d| per velocity coordinate, size nv: w0 sum_k k |a_ik| on a
  /// single-coordinate joint, the sum of those of the three angular (or linear) series on a
  /// spherical or floating joint's angular (or linear) coordinates; allocates the result.
  Eigen::VectorXd velocity_bound() const;

 private:
  /// Where a joint's coordinates are and how its series move it.
  struct JointSlot {
    JointType type;
    int idx_q, idx_v;
  };
  void set_joints(const Model& model);
  /// theta_i and its first two time derivatives at t.
  void series(int i, double t, double& theta, double& rate, double& acceleration) const;

  Eigen::VectorXd center_;
  Eigen::MatrixXd amplitude_, phase_;
  double w0_ = 0.0;
  std::vector<JointSlot> joints_;
};

}  // namespace ardl::sim
