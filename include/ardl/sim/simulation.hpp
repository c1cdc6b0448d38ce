// A torque-controlled MuJoCo simulation of an ARDL model (library ardl::sim, needs MuJoCo).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"
#include "ardl/model/model.hpp"

struct mjModel_;
struct mjData_;

namespace ardl::sim {

/// MuJoCo reported an error (mju_error: e.g. its stack ran out). The simulation is in an
/// undefined state afterwards: call Simulation::reset() before stepping again.
class SimulationError : public Error {
 public:
  explicit SimulationError(const std::string& what) : Error("ardl::SimulationError: " + what) {}
};

struct SimulationOptions {
  /// Rate at which step() is called; one control period = 1 / control_rate_hz must be a whole
  /// number of MuJoCo timesteps (the substeps).
  double control_rate_hz = 1000.0;
  /// MuJoCo's integration timestep in s; 0 keeps the file's (<option timestep>).
  double timestep = 0.0;
  /// Joint damping (dof_damping) and friction loss (dof_frictionloss) of the file on, or zeroed.
  /// Armature is always the file's.
  bool joint_damping = true;
  bool joint_friction = true;
  /// Contacts as in the file, or switched off (mjDSBL_CONTACT).
  bool contacts = true;
  /// Clip each commanded torque to the joint's effort limit of the ARDL model (joints without
  /// a limit are not clipped). The clipped torque is what acts and what applied_torque() and
  /// tau() report.
  bool clip_torque = false;
  /// Standard deviations of the zero-mean Gaussian noise added to the measured q, qd and tau
  /// (rad or m, rad/s or m/s, N m or N; the same on every joint; 0 = exact).
  double q_noise_std = 0.0;
  double qd_noise_std = 0.0;
  double tau_noise_std = 0.0;
  /// Seed of the noise: q, qd and tau each have their own stream (so switching one signal's
  /// noise on or off leaves the others'), restarted by reset(), so runs are reproducible.
  std::uint64_t seed = 0;
};

/// A MuJoCo model (MJCF, or URDF: MuJoCo reads both) driven by joint torques at a fixed control
/// rate, seen through ARDL's joint order.
///
/// Joints are matched by name: ARDL joint i is the MuJoCo joint of the same name, which must be a
/// hinge (revolute, continuous) or slide (prismatic), and MuJoCo must have no other DOF. The
/// torque acts as a generalised force (qfrc_applied); the file's actuators are switched off
/// (mjDSBL_ACTUATION), so position servos in the file cannot pull on the robot.
///
/// MuJoCo's error and warning callbacks are captured once per process (when none is installed):
/// errors become SimulationError instead of exiting the process, warnings are collected in
/// warnings(). step() does not allocate.
class Simulation {
 public:
  /// @throws ModelError (file not loadable, a joint of `model` missing or of another kind,
  ///         extra MuJoCo DOFs), InvalidArgumentError (rate, timestep, noise).
  Simulation(const Model& model, const std::string& mujoco_file, const SimulationOptions& options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Model& model() const { return model_; }
  const SimulationOptions& options() const { return options_; }
  int nv() const { return model_.nv(); }
  /// Control period (1 / control_rate_hz), MuJoCo's timestep, and substeps per control period.
  double period() const { return period_; }
  double timestep() const;
  int substeps() const { return substeps_; }

  /// Back to time 0 at (q0, qd0), no torque applied; restarts the noise stream.
  /// @throws DimensionError, NonFiniteError
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& qd0);
  /// Applies tau (clipped if options().clip_torque) for one control period.
  /// @throws DimensionError, NonFiniteError (non-finite tau; or MuJoCo met a NaN, Inf or huge
  ///         value in the state, at the time named in the message: MuJoCo has then reset its
  ///         state, so call reset()), SimulationError.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);
  double time() const;

  /// Measured signals (with noise, drawn once per reset() and step()): q, qd at time(), and
  /// the torque that acted over the last control period (zero plus noise after reset()).
  const Eigen::VectorXd& q() const { return q_measured_; }
  const Eigen::VectorXd& qd() const { return qd_measured_; }
  const Eigen::VectorXd& tau() const { return tau_measured_; }
  /// The same without noise.
  const Eigen::VectorXd& true_q() const { return q_; }
  const Eigen::VectorXd& true_qd() const { return qd_; }
  const Eigen::VectorXd& applied_torque() const { return applied_; }
  /// MuJoCo's qacc of the last substep: the acceleration at the state before that substep's
  /// integration (explicit damping, constraint forces included).
  const Eigen::VectorXd& acceleration() const { return qacc_; }

  /// MuJoCo DOF (qvel index) of each ARDL joint.
  const std::vector<int>& mujoco_dofs() const { return dof_; }
  /// MuJoCo's warnings since construction, one per line.
  const std::string& warnings() const { return warnings_; }
  /// The MuJoCo objects, for what this class does not cover. Changing them is at the caller's
  /// risk (after changing armature or friction loss call mj_setConst).
  mjModel_* mujoco_model() { return m_; }
  mjData_* mujoco_data() { return d_; }

 private:
  void measure();
  void check_state(double t_before, int substep);

  Model model_;
  SimulationOptions options_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  double period_ = 0.0;
  int substeps_ = 1;
  std::vector<int> dof_, qpos_;
  Eigen::VectorXd effort_;
  Eigen::VectorXd q_, qd_, applied_, qacc_, q_measured_, qd_measured_, tau_measured_;
  std::mt19937_64 rng_[3];  // q, qd, tau
  std::normal_distribution<double> normal_[3];
  std::string warnings_;
};

}  // namespace ardl::sim
