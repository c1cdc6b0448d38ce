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

/// MuJoCo simulation of ARDL models and the tracking experiments of the ARDL paper (library
/// ardl::sim, needs libmujoco; umbrella header ardl/sim/sim.hpp).
namespace ardl::sim {

/// MuJoCo reported an error (mju_error, for example when its stack ran out). The simulation is
/// in an undefined state afterwards: call Simulation::reset() before stepping again.
class SimulationError : public Error {
 public:
  /// what() is "ardl::SimulationError: " followed by `what`.
  explicit SimulationError(const std::string& what) : Error("ardl::SimulationError: " + what) {}
};

/// Settings of a Simulation.
struct SimulationOptions {
  /// Rate at which step() is called; one control period = 1 / control_rate_hz must be a whole
  /// number of MuJoCo timesteps (the substeps). Positive and finite.
  double control_rate_hz = 1000.0;
  /// MuJoCo's integration timestep in s, >= 0 and finite; 0 keeps the file's
  /// (`<option timestep>`).
  double timestep = 0.0;
  ///@{
  /// Joint damping (dof_damping) and friction loss (dof_frictionloss) of the file on, or zeroed.
  /// Armature is always the file's.
  bool joint_damping = true;
  bool joint_friction = true;
  ///@}
  /// Contacts as in the file, or switched off (mjDSBL_CONTACT). See Simulation::detects_contacts.
  bool contacts = true;
  /// Clip each commanded torque to the joint's effort limit of the ARDL model (joints without
  /// a limit are not clipped). The clipped torque is what acts and what applied_torque() and
  /// tau() report.
  bool clip_torque = false;
  ///@{
  /// Standard deviations of the zero-mean Gaussian noise added to the measured q, qd and tau
  /// (rad or m, rad/s or m/s, N m or N; the same on every joint; 0 = exact). Each >= 0 and
  /// finite.
  double q_noise_std = 0.0;
  double qd_noise_std = 0.0;
  double tau_noise_std = 0.0;
  ///@}
  /// Seed of the noise: q, qd and tau each have their own stream (so switching one signal's
  /// noise on or off leaves the others'), restarted by reset(), so runs are reproducible.
  std::uint64_t seed = 0;
};

/// A MuJoCo model (MJCF, or URDF: MuJoCo reads both) driven by joint torques at a fixed control
/// rate, seen through ARDL's joint order.
///
/// Joints are matched by name: ARDL joint i is the MuJoCo joint of the same name, which must be a
/// hinge (revolute, continuous), slide (prismatic), ball (spherical) or free (floating) joint,
/// and MuJoCo must have no other DOF. The torque acts as a generalised force (qfrc_applied); the
/// file's actuators are switched off (mjDSBL_ACTUATION), so position servos in the file cannot
/// pull on the robot.
///
/// Every signal is in ARDL's coordinates (docs/conventions.md, "Floating base"): q of size nq
/// with quaternions (x, y, z, w), velocities, accelerations and torques of size nv, a floating
/// joint's velocity the body twist (angular; linear) and its generalised force the wrench on the
/// body in body coordinates (moment; force), which the simulation turns into MuJoCo's world
/// force and body moment at every substep (the wrench is held in body coordinates over the
/// control period, like thrusters fixed to the body): leave it zero for a base that floats
/// freely.
///
/// MuJoCo's error and warning callbacks are captured once per process (when none is installed):
/// errors become SimulationError instead of exiting the process, warnings are collected in
/// warnings(). step() does not allocate.
class Simulation {
 public:
  /// Loads the MuJoCo file, matches its joints to the model's, applies the options and resets
  /// to the file's qpos0 at rest. Copies the model; allocates (MuJoCo's model and data).
  /// @throws ModelError (file not loadable, a joint of `model` missing or of another kind,
  ///         extra MuJoCo DOFs), InvalidArgumentError (rate, timestep, noise, a control period
  ///         that is not a whole number of timesteps), SimulationError (MuJoCo's own errors).
  Simulation(const Model& model, const std::string& mujoco_file, const SimulationOptions& options = {});
  /// Frees MuJoCo's model and data.
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// The simulation's copy of the ARDL model.
  const Model& model() const { return model_; }
  /// The options as given at construction.
  const SimulationOptions& options() const { return options_; }
  /// Number of velocity coordinates (the ARDL model's nv, = MuJoCo's nv).
  int nv() const { return model_.nv(); }
  /// Number of position coordinates (the ARDL model's nq, = MuJoCo's nq).
  int nq() const { return model_.nq(); }
  ///@{
  /// Control period (1 / control_rate_hz), MuJoCo's timestep, and substeps per control period,
  /// all in s except the count.
  double period() const { return period_; }
  double timestep() const;
  int substeps() const { return substeps_; }
  ///@}
  /// Whether MuJoCo's collision detection runs: SimulationOptions::contacts, the file's contacts
  /// not disabled, and some pair of geoms able to collide (an explicit `pair` element, or the
  /// contype of one geom sharing a bit with the conaffinity of another). A file in which no pair
  /// can collide runs without it, with the same results.
  bool detects_contacts() const { return detects_contacts_; }

  /// Back to time 0 at (q0, qd0) (sizes nq and nv, ARDL's coordinates), no torque applied;
  /// restarts the noise streams and runs mj_forward.
  /// @throws DimensionError, NonFiniteError, InvalidArgumentError (a quaternion of q0 whose norm
  ///         is off 1 by more than kQuaternionNormTolerance)
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& qd0);
  /// Applies tau (size nv, ARDL joint order; clipped if options().clip_torque) for one control
  /// period: substeps() MuJoCo steps, then new measurements. No allocation.
  /// @throws DimensionError, NonFiniteError (non-finite tau; or MuJoCo met a NaN, Inf or huge
  ///         value in the state, at the time named in the message: MuJoCo has then reset its
  ///         state, so call reset()), SimulationError.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);
  /// MuJoCo's simulated time in s (0 after reset()).
  double time() const;

  ///@{
  /// Measured signals (with noise, drawn once per reset() and step()): q (size nq), qd at
  /// time(), and the torque that acted over the last control period (zero plus noise after
  /// reset()), of size nv. The position noise n is drawn per velocity coordinate and applied as
  /// q (+) n (integrate()), so measured quaternions stay unit.
  const Eigen::VectorXd& q() const { return q_measured_; }
  const Eigen::VectorXd& qd() const { return qd_measured_; }
  const Eigen::VectorXd& tau() const { return tau_measured_; }
  ///@}
  ///@{
  /// The same without noise: q and qd at time(), and the torque that acted (after clipping).
  const Eigen::VectorXd& true_q() const { return q_; }
  const Eigen::VectorXd& true_qd() const { return qd_; }
  const Eigen::VectorXd& applied_torque() const { return applied_; }
  ///@}
  /// MuJoCo's qacc of the last substep in ARDL's coordinates (size nv): the acceleration at the
  /// state before that substep's integration (explicit damping, constraint forces included).
  const Eigen::VectorXd& acceleration() const { return qacc_; }

  /// MuJoCo DOF (qvel index) of each ARDL joint (its first one for ball and free joints).
  const std::vector<int>& mujoco_dofs() const { return dof_; }
  /// MuJoCo's warnings since construction, one per line (at most 64 KiB are kept).
  const std::string& warnings() const { return warnings_; }
  ///@{
  /// The MuJoCo objects, for what this class does not cover. Changing them is at the caller's
  /// risk (after changing armature or friction loss call mj_setConst).
  mjModel_* mujoco_model() { return m_; }
  mjData_* mujoco_data() { return d_; }
  ///@}

 private:
  void measure();
  void measure_acceleration();
  void apply_torque();
  void check_state(double t_before, int substep);
  /// ARDL's q (size nq) and v (size nv) of MuJoCo's qpos and qvel.
  void to_ardl(const double* qpos, const double* qvel, Eigen::Ref<Eigen::VectorXd> q,
               Eigen::Ref<Eigen::VectorXd> v) const;
  /// d_->qpos and d_->qvel of ARDL's q and v.
  void to_mujoco(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);

  Model model_;
  SimulationOptions options_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  double period_ = 0.0;
  int substeps_ = 1;
  bool detects_contacts_ = true;
  std::vector<int> dof_, qpos_;  // per ARDL joint: its first MuJoCo DOF and qpos entry
  Eigen::VectorXd effort_;
  Eigen::VectorXd q_, qd_, applied_, qacc_, q_measured_, qd_measured_, tau_measured_, noise_;
  Eigen::VectorXd qpos_before_, qvel_before_;  // MuJoCo's state before the last substep
  std::mt19937_64 rng_[3];  // q, qd, tau
  std::normal_distribution<double> normal_[3];
  std::string warnings_;
};

}  // namespace ardl::sim
