// Floating robots in the simulation and under the tracking controllers: a free-flying base with
// an arm and a spherical wrist in zero gravity, the base's wrench acting as thrusters.
// - Simulation: MuJoCo's acceleration, mapped into ARDL's coordinates, is ARDL's forward
//   dynamics for the applied generalised forces (the state, force and acceleration maps of
//   free and ball joints), and position noise keeps the quaternions unit.
// - Controller: the group errors of spherical and floating joints give a reference acceleration
//   that is the time derivative of the reference velocity (central differences along a motion).
// - Closed loop: computed torque with the true parameters tracks to the error of holding the
//   torque over a control period (4x smaller at 4x the rate); direct adaptation from a model 30 %
//   too light tracks several times better than that model fixed, and composite adaptation
//   nearly as well as the true model, identifying the base parameters to about 2 %.
#include <mujoco/mujoco.h>

#include <random>

#include "ardl/control/composite_adaptive_controller.hpp"
#include "ardl/control/computed_torque_controller.hpp"
#include "ardl/control/direct_adaptive_controller.hpp"
#include "ardl/control/feedback_controller.hpp"
#include "ardl/sim/experiment.hpp"
#include "ardl/sim/mjcf.hpp"
#include "sim_test_support.hpp"

namespace ardl::test {
namespace {

struct SpaceRobot {
  std::string path = space_robot_mjcf();
  Model model = sim::load_mjcf(path);
};

const SpaceRobot& space_robot() {
  static const SpaceRobot r;
  return r;
}

Eigen::VectorXd random_vector(Eigen::Index n, std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) x[k] = u(rng);
  return x;
}

sim::SimulationOptions rigid_options() {
  sim::SimulationOptions o;
  o.joint_damping = o.joint_friction = false;
  o.contacts = false;
  return o;
}

TEST(FloatingBaseSimulation, MujocoAccelerationIsArdlForwardDynamics) {
  const Model& model = space_robot().model;
  ASSERT_EQ(model.nq(), 7 + 1 + 1 + 4);
  ASSERT_EQ(model.nv(), 6 + 1 + 1 + 3);
  sim::SimulationOptions o = rigid_options();
  o.timestep = 1e-3;  // one substep per control period: qacc is at the state of reset()
  sim::Simulation simulation(model, space_robot().path, o);
  ASSERT_EQ(simulation.nq(), model.nq());
  Workspace ws(model);
  std::mt19937_64 rng(5);
  double gap = 0.0, scale = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(model, rng);
    const Eigen::VectorXd v = random_vector(model.nv(), rng, 1.5);
    const Eigen::VectorXd tau = random_vector(model.nv(), rng, 5.0);
    simulation.reset(q, v);
    // The state comes back as it went in (a quaternion up to its sign).
    EXPECT_LT(difference(model, q, simulation.true_q()).norm(), 1e-14);
    EXPECT_LT((simulation.true_qd() - v).norm(), 1e-13 * (1.0 + v.norm()));
    const Eigen::VectorXd unforced = forward_dynamics(model, ws, q, v, Eigen::VectorXd::Zero(model.nv()));
    gap = std::max(gap, (simulation.acceleration() - unforced).norm());
    simulation.step(tau);
    const Eigen::VectorXd a = forward_dynamics(model, ws, q, v, tau);
    gap = std::max(gap, (simulation.acceleration() - a).norm());
    scale = std::max(scale, a.norm());
    EXPECT_EQ(simulation.applied_torque(), tau);
  }
  EXPECT_LT(gap, 1e-10 * scale);
  std::printf("[ space robot ] MuJoCo's acceleration vs ARDL's forward dynamics: %.1e of %.1e\n", gap, scale);
}

TEST(FloatingBaseSimulation, FloatingJointPlacedAwayFromTheWorldFrame) {
  // A URDF floating joint with a turned and shifted origin: ARDL's q is the body's pose in that
  // frame, MuJoCo's the body's pose in the world (the same robot written as MJCF; diagonal
  // inertias, which MuJoCo keeps as they are: it diagonalises a full one iteratively, to about
  // 1e-11 here).
  const std::string urdf = R"(<robot name="placed">
    <link name="world"/>
    <link name="base"><inertial><origin xyz="0.02 -0.01 0.03"/><mass value="3"/>
      <inertia ixx="0.1" iyy="0.2" izz="0.15" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="arm"><inertial><origin xyz="0.15 0 0.01"/><mass value="1"/>
      <inertia ixx="0.01" iyy="0.04" izz="0.04" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="root" type="floating"><parent link="world"/><child link="base"/>
      <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.5"/></joint>
    <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/>
      <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/></joint>
  </robot>)";
  const std::string mjcf = R"(<mujoco><option timestep="0.001"/><worldbody>
    <body name="base"><freejoint name="root"/>
      <inertial pos="0.02 -0.01 0.03" mass="3" fullinertia="0.1 0.2 0.15 0 0 0"/>
      <body name="arm" pos="0.2 0 0"><joint name="hinge" axis="0 1 0"/>
        <inertial pos="0.15 0 0.01" mass="1" diaginertia="0.01 0.04 0.04"/></body>
    </body></worldbody></mujoco>)";
  const Model model = io::load_urdf_string(urdf, "placed.urdf");
  ASSERT_FALSE(model.joint_model(0).placement().rotation.isIdentity());
  const std::string path = ::testing::TempDir() + "placed.xml";
  std::ofstream(path) << mjcf;
  sim::Simulation simulation(model, path, rigid_options());
  Workspace ws(model);
  std::mt19937_64 rng(6);
  double gap = 0.0, scale = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(model, rng), v = random_vector(model.nv(), rng, 1.5);
    const Eigen::VectorXd tau = random_vector(model.nv(), rng, 3.0);
    simulation.reset(q, v);
    EXPECT_LT(difference(model, q, simulation.true_q()).norm(), 1e-14);
    EXPECT_LT((simulation.true_qd() - v).norm(), 1e-13 * (1.0 + v.norm()));
    // The body's world pose: placement times the joint's pose, MuJoCo's xpos of the body.
    const Pose world = frame_pose(model, ws, q, model.frame_index("base"));
    const mjData* d = simulation.mujoco_data();
    EXPECT_LT((world.translation - Eigen::Map<const Eigen::Vector3d>(d->xpos + 3)).norm(), 1e-14);
    simulation.step(tau);
    const Eigen::VectorXd a = forward_dynamics(model, ws, q, v, tau);
    gap = std::max(gap, (simulation.acceleration() - a).norm());
    scale = std::max(scale, a.norm());
  }
  EXPECT_LT(gap, 1e-12 * scale);
}

TEST(FloatingBaseSimulation, PositionNoiseKeepsQuaternionsUnit) {
  const Model& model = space_robot().model;
  sim::SimulationOptions o = rigid_options();
  o.q_noise_std = 1e-3;
  sim::Simulation simulation(model, space_robot().path, o);
  EXPECT_EQ(simulation.q().size(), model.nq());
  const Eigen::VectorXd noise = difference(model, simulation.true_q(), simulation.q());
  EXPECT_GT(noise.norm(), 1e-5);
  EXPECT_LT(noise.cwiseAbs().maxCoeff(), 6e-3);
  EXPECT_NEAR(simulation.q().segment<4>(3).norm(), 1.0, 1e-15);
  EXPECT_NEAR(simulation.q().segment<4>(9).norm(), 1.0, 1e-15);
  // The file's pose is where the simulation starts: the free body's pos and quat (w, x, y, z).
  EXPECT_LT((simulation.true_q().head<3>() - Eigen::Vector3d(0.2, -0.1, 0.5)).norm(), 1e-15);
  const Eigen::Quaterniond file = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
  EXPECT_LT((simulation.true_q().segment<4>(3) - file.coeffs()).norm(), 1e-15);
}

/// A motion whose every joint moves along a fixed direction n_j of its velocity coordinates:
/// q(t) = q_c (+) f_j(t) n_j, so that v = f_j'(t) n_j and dv/dt = f_j''(t) n_j exactly
/// (exp(f n) has body velocity f' n). f_j(t) = amplitude sin(w_j t + phase_j).
struct AxisMotion {
  Eigen::VectorXd center, direction, frequency, phase;  // direction: nv; the others per joint
  double amplitude = 1.0;

  AxisMotion(const Model& model, std::mt19937_64& rng, double amplitude_)
      : center(random_configuration(model, rng)), direction(random_vector(model.nv(), rng, 1.0)),
        frequency(random_vector(model.num_bodies(), rng, 1.0).array() + 2.0),
        phase(random_vector(model.num_bodies(), rng, 3.0)), amplitude(amplitude_) {
    for (int i = 0; i < model.num_bodies(); ++i) {  // a unit direction per joint
      const JointModel& J = model.joint_model(i);
      direction.segment(J.idx_v(), J.nv()).normalize();
    }
  }

  void evaluate(const Model& model, double t, Eigen::VectorXd& q, Eigen::VectorXd& v,
                Eigen::VectorXd& a) const {
    Eigen::VectorXd w(model.nv());
    v.resize(model.nv());
    a.resize(model.nv());
    for (int i = 0; i < model.num_bodies(); ++i) {
      const JointModel& J = model.joint_model(i);
      const double s = std::sin(frequency[i] * t + phase[i]), c = std::cos(frequency[i] * t + phase[i]);
      for (int k = J.idx_v(); k < J.idx_v() + J.nv(); ++k) {
        w[k] = amplitude * s * direction[k];
        v[k] = amplitude * frequency[i] * c * direction[k];
        a[k] = -amplitude * frequency[i] * frequency[i] * s * direction[k];
      }
    }
    q = integrate(model, center, w, 1.0);
  }
};

TEST(FloatingBaseControl, ReferenceAccelerationIsTheRateOfTheReferenceVelocity) {
  const Model& model = space_robot().model;
  std::mt19937_64 rng(8);
  control::TrackingGains gains{random_vector(model.nv(), rng, 1.0).array() + 2.0,
                               Eigen::VectorXd::Ones(model.nv())};
  control::FeedbackController controller(model, gains);
  for (int trial = 0; trial < 5; ++trial) {
    const AxisMotion actual(model, rng, 1.0), desired(model, rng, 1.0);
    auto reference_velocity = [&](double t) {
      Eigen::VectorXd q, v, a, q_d, v_d, a_d;
      actual.evaluate(model, t, q, v, a);
      desired.evaluate(model, t, q_d, v_d, a_d);
      controller.compute(t, q, v, q_d, v_d, a_d);
      return Eigen::VectorXd(controller.reference_velocity());
    };
    const double t = 0.3 + trial, h = 1e-5;
    const Eigen::VectorXd numeric = (reference_velocity(t + h) - reference_velocity(t - h)) / (2 * h);
    reference_velocity(t);
    EXPECT_LT((controller.reference_acceleration() - numeric).norm(), 1e-7 * (1.0 + numeric.norm()))
        << "trial " << trial;
    // At q = q_d the error is zero and the reference is the desired motion.
    Eigen::VectorXd q, v, a;
    desired.evaluate(model, t, q, v, a);
    controller.compute(t, q, v, q, v, a);
    EXPECT_LT(controller.position_error().norm(), 1e-14);
    EXPECT_LT((controller.reference_velocity() - v).norm(), 1e-14 * (1.0 + v.norm()));
    EXPECT_LT((controller.reference_acceleration() - a).norm(), 1e-13 * (1.0 + a.norm()));
  }
  // The error is the configuration difference difference(q_d, q) (q - q_d on the hinges, which
  // difference() would wrap: they are continuous joints here).
  const Eigen::VectorXd q_d = random_configuration(model, rng);
  const Eigen::VectorXd q = integrate(model, q_d, random_vector(model.nv(), rng, 1.0), 1.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  controller.compute(0.0, q, zero, q_d, zero, zero);
  EXPECT_LT((controller.position_error() - difference(model, q_d, q)).norm(), 1e-12);
}

/// Tracks `desired` (starting on it) for `seconds` at `rate` (two MuJoCo steps per tick); the
/// RMS of |e| over the last second.
double track(control::Controller& controller, const AxisMotion& desired, double seconds,
             double rate = 1000.0) {
  const Model& model = space_robot().model;
  sim::SimulationOptions o = rigid_options();
  o.control_rate_hz = rate;
  o.timestep = 0.5 / rate;
  sim::Simulation simulation(model, space_robot().path, o);
  Eigen::VectorXd q_d, v_d, a_d;
  desired.evaluate(model, 0.0, q_d, v_d, a_d);
  simulation.reset(q_d, v_d);
  controller.reset();
  const int ticks = static_cast<int>(std::lround(seconds * rate)), last_second = static_cast<int>(rate);
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < ticks; ++k) {
    const double t = k / rate;
    desired.evaluate(model, t, q_d, v_d, a_d);
    controller.compute(t, simulation.q(), simulation.qd(), q_d, v_d, a_d);
    if (k > 0) controller.learn(simulation.tau());
    if (k >= ticks - last_second) {
      sum += controller.position_error().squaredNorm();
      ++count;
    }
    simulation.step(controller.torque());
  }
  return std::sqrt(sum / count);
}

TEST(FloatingBaseControl, ControllersTrackAFreeFlyingArmInMujoco) {
  const Model& model = space_robot().model;
  const ParameterLayout layout = ParameterLayout::inertial(model);
  const BaseParameters base = compute_base_parameters(model, layout);
  const Eigen::VectorXd theta_true = base.project(layout.parameters(model));
  std::mt19937_64 rng(13);
  const AxisMotion desired(model, rng, 0.4);
  const control::TrackingGains gains = control::TrackingGains::uniform(model.nv(), 5.0, 4.0);

  // With the true parameters what is left is the zero-order hold of the torque over a period:
  // it shrinks with the period (about 4x from 1 to 4 kHz).
  control::ComputedTorqueController exact(model, layout, base, theta_true, gains);
  const double exact_error = track(exact, desired, 4.0);
  const double exact_error_4khz = track(exact, desired, 4.0, 4000.0);
  // A model 30 % too light everywhere, fixed or adapted.
  const Eigen::VectorXd theta_wrong = 0.7 * theta_true;
  control::ComputedTorqueController wrong(model, layout, base, theta_wrong, gains);
  const double wrong_error = track(wrong, desired, 10.0);
  control::DirectAdaptiveOptions options;
  options.initial_estimate = theta_wrong;
  options.gamma = 30.0;
  control::DirectAdaptiveController adaptive(model, layout, base, gains, options);
  const double adaptive_error = track(adaptive, desired, 10.0);
  control::CompositeAdaptiveOptions composite_options;
  composite_options.initial_estimate = theta_wrong;
  composite_options.p0 = 100.0;
  control::CompositeAdaptiveController composite(model, layout, base, gains, composite_options);
  const double composite_error = track(composite, desired, 10.0);
  const double wrong_parameters = (theta_wrong - theta_true).norm() / theta_true.norm();
  const double composite_parameters = (composite.parameters() - theta_true).norm() / theta_true.norm();
  control::FeedbackController feedback(model, gains);
  const double feedback_error = track(feedback, desired, 10.0);
  std::printf("[ space robot ] composite: RMS |e| %.2e, parameter error %.3f from %.3f\n",
              composite_error, composite_parameters, wrong_parameters);
  std::printf("[ space robot ] RMS |e| over the last second: exact model %.2e (4 kHz: %.2e), "
              "30 %% light %.2e, adapting from it %.2e, feedback only %.2e\n",
              exact_error, exact_error_4khz, wrong_error, adaptive_error, feedback_error);
  EXPECT_LT(exact_error, 1e-3);
  EXPECT_LT(exact_error_4khz, 0.35 * exact_error);
  EXPECT_LT(exact_error, 0.05 * wrong_error);
  EXPECT_LT(wrong_error, 0.5 * feedback_error);
  EXPECT_LT(adaptive_error, 0.3 * wrong_error);
  // Composite adaptation, no friction in the simulation: it tracks almost as the true model and
  // identifies the base parameters.
  EXPECT_LT(composite_error, 0.05 * wrong_error);
  EXPECT_LT(composite_parameters, 0.1 * wrong_parameters);
}

TEST(FloatingBaseControl, RunExperimentAdaptsOnAFreeFlyingArm) {
  // The experiment runner on the space robot: a Fourier reference on the group (base, hinges
  // and ball), feedback only for 1 s, composite adaptation from a model 30 % too light to 9 s,
  // frozen to 10 s; beside it the light model and the true one, fixed, through the same runs.
  const Model& model = space_robot().model;
  sim::Simulation simulation(model, space_robot().path, rigid_options());
  const ParameterLayout layout = ParameterLayout::inertial(model);
  const BaseParameters base = compute_base_parameters(model, layout);
  const Eigen::VectorXd theta_true = base.project(layout.parameters(model));
  sim::FourierTrajectoryOptions to;
  to.max_amplitude = 0.3;
  to.period = 4.0;
  to.center = simulation.true_q();
  const sim::FourierTrajectory reference(model, to);
  // K_D = 10 M_ii(q_c): a feedback bandwidth of 10 1/s on the heavy base as on the wrist, so
  // that the error left by the feedback-only second decays within the learning window.
  Workspace ws(model);
  control::TrackingGains gains = control::TrackingGains::uniform(model.nv(), 5.0, 1.0);
  gains.kd = 10.0 * mass_matrix(model, ws, to.center).diagonal();
  control::CompositeAdaptiveOptions co;
  co.initial_estimate = 0.7 * theta_true;
  co.p0 = 10.0;
  control::CompositeAdaptiveController composite(model, layout, base, gains, co);
  sim::ExperimentOptions eo;
  eo.feedback_end = 1.0;
  eo.learning_end = 9.0;
  eo.end = 10.0;
  eo.output_dir = ::testing::TempDir() + "floating_experiment";
  const sim::RunSummary run = sim::run_experiment(simulation, composite, reference, eo, &theta_true);
  ASSERT_TRUE(run.completed) << run.status;
  ASSERT_EQ(run.phases.size(), 3u);
  EXPECT_EQ(run.joints, velocity_coordinate_names(model));
  EXPECT_EQ(run.joints.front(), "base_wx");
  EXPECT_EQ(run.joints.back(), "wrist_z");
  // The light model fixed, through the same protocol.
  control::ComputedTorqueController light(model, layout, base, co.initial_estimate, gains);
  sim::ExperimentOptions quiet = eo;
  quiet.output_dir.clear();
  const sim::RunSummary light_run = sim::run_experiment(simulation, light, reference, quiet, &theta_true);
  ASSERT_TRUE(light_run.completed) << light_run.status;
  control::ComputedTorqueController exact(model, layout, base, theta_true, gains);
  const sim::RunSummary exact_run = sim::run_experiment(simulation, exact, reference, quiet, &theta_true);
  const double exact_error = exact_run.phases[2].rms_position_error_all;
  const sim::PhaseSummary &feedback = run.phases[0], &frozen = run.phases[2];
  const double light_error = light_run.phases[2].rms_position_error_all;
  std::printf("[ space robot ] run_experiment, composite: RMS |e| %.2e (feedback only) -> %.2e "
              "(frozen; the light model fixed %.2e, the true one %.2e), parameter error %.3f -> %.3f\n",
              feedback.rms_position_error_all, frozen.rms_position_error_all, light_error, exact_error,
              feedback.parameter_error, frozen.parameter_error);
  // The true model leaves the zero-order hold of the torque; the adapted one comes within a
  // few times that, far below the light model it started from.
  EXPECT_LT(exact_error, 2e-4);
  EXPECT_LT(frozen.rms_position_error_all, 0.05 * feedback.rms_position_error_all);
  EXPECT_LT(frozen.rms_position_error_all, 0.1 * light_error);
  EXPECT_LT(frozen.parameter_error, 0.1 * feedback.parameter_error);
  // The log: q and q_d with nq columns, the other groups with nv; e is the group error
  // difference(q_d, q), read back from the row's own q and q_d.
  const CsvTable csv = read_csv(run.csv_path);
  const int nq = model.nq(), nv = model.nv();
  ASSERT_EQ(static_cast<int>(csv.header.size()), 2 + 2 * nq + 7 * nv + static_cast<int>(base.size()));
  csv.column("q_" + std::to_string(nq - 1));
  csv.column("tau_" + std::to_string(nv - 1));
  double worst = 0.0;
  for (std::size_t row = 0; row < csv.rows.size(); row += 97) {
    Eigen::VectorXd q(nq), q_d(nq), e(nv);
    for (int j = 0; j < nq; ++j) {
      q[j] = csv.number(row, "q_" + std::to_string(j));
      q_d[j] = csv.number(row, "q_d_" + std::to_string(j));
    }
    for (int j = 0; j < nv; ++j) e[j] = csv.number(row, "e_" + std::to_string(j));
    worst = std::max(worst, (e - difference(model, q_d, q)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(FloatingBaseControl, JointSpaceToolsRefuseFloatingModels) {
  const Model& model = space_robot().model;
  sim::Simulation simulation(model, space_robot().path, rigid_options());
  control::FeedbackController feedback(model, control::TrackingGains::uniform(model.nv(), 1.0, 1.0));
  // A trajectory of nv configuration coordinates where nq are due.
  struct Hold : sim::Trajectory {
    Eigen::VectorXd q;
    int size() const override { return static_cast<int>(q.size()); }
    void evaluate(double, Eigen::Ref<Eigen::VectorXd> q_d, Eigen::Ref<Eigen::VectorXd> qd_d,
                  Eigen::Ref<Eigen::VectorXd> qdd_d) const override {
      q_d = q, qd_d.setZero(), qdd_d.setZero();
    }
  } hold;
  hold.q = Eigen::VectorXd::Zero(model.nv());
  try {
    sim::run_experiment(simulation, feedback, hold, sim::ExperimentOptions{});
    ADD_FAILURE() << "run_experiment took a trajectory of nv configuration coordinates";
  } catch (const DimensionError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("the simulation 11 and 13"));
  }
  EXPECT_THROW(sim::compare_with_mujoco(model, space_robot().path), ModelError);
  // A quaternion off the unit sphere in q or q_d is named, not tracked.
  Eigen::VectorXd q = simulation.true_q();
  q[6] *= 1.01;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  EXPECT_THROW(feedback.compute(0.0, q, zero, simulation.true_q(), zero, zero), InvalidArgumentError);
  EXPECT_THROW(feedback.compute(0.0, simulation.true_q(), zero, q, zero, zero), InvalidArgumentError);
  EXPECT_THROW(simulation.reset(q, zero), InvalidArgumentError);
  EXPECT_THROW(simulation.reset(zero, zero), DimensionError);  // nv entries where nq are due
}

}  // namespace
}  // namespace ardl::test
