// ardl::sim::Simulation against ARDL's own dynamics, and its errors.
#include <mujoco/mujoco.h>

#include <array>
#include <regex>

#include "ardl/sim/mujoco_parity.hpp"
#include "sim_test_support.hpp"

namespace ardl::test {
namespace {

using sim::Simulation;
using sim::SimulationOptions;

// A three-joint tree: two branches from the base, one of them prismatic. The MJCF declares the
// branches in the other order than the URDF, so MuJoCo numbers the DOFs differently.
const char* const kTreeUrdf = R"(<robot name="tree3">
  <link name="base"/>
  <link name="a1"><inertial><origin xyz="0.1 0.02 0"/><mass value="1.5"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.15 0 0.01"/><mass value="0.8"/>
    <inertia ixx="0.004" iyy="0.006" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b1"><inertial><origin xyz="0 0.05 0.02"/><mass value="0.6"/>
    <inertia ixx="0.002" iyy="0.003" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ja1" type="revolute"><parent link="base"/><child link="a1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="40" velocity="3"/></joint>
  <joint name="ja2" type="revolute"><parent link="a1"/><child link="a2"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="20" velocity="3"/></joint>
  <joint name="jb1" type="prismatic"><parent link="base"/><child link="b1"/>
    <origin xyz="0 0.3 0"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="30" velocity="1"/></joint>
</robot>)";

std::string tree_mjcf(const std::string& jb1_type = "slide", const std::string& extra = "") {
  return R"(<mujoco model="tree3"><option timestep="0.001"/><worldbody>
  <body name="b1" pos="0 0.3 0"><joint name="jb1" type=")" + jb1_type + R"(" axis="1 0 0"/>
    <inertial pos="0 0.05 0.02" mass="0.6" diaginertia="0.002 0.003 0.004"/></body>
  <body name="a1" pos="0 0 0.1"><joint name="ja1" type="hinge" axis="0 1 0"/>
    <inertial pos="0.1 0.02 0" mass="1.5" diaginertia="0.01 0.02 0.03"/>
    <body name="a2" pos="0.2 0 0"><joint name="ja2" type="hinge" axis="0 0 1"/>)" + extra + R"(
      <inertial pos="0.15 0 0.01" mass="0.8" diaginertia="0.004 0.006 0.005"/></body></body>
</worldbody></mujoco>)";
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

SimulationOptions rigid_body_options() {
  SimulationOptions o;
  o.joint_damping = false;
  o.joint_friction = false;
  return o;
}

/// max |acceleration of MuJoCo's step - forward_dynamics(q, qd, tau - damping qd)| over random
/// states, relative to the largest acceleration.
double forward_dynamics_gap(const Model& model, const std::string& file, const SimulationOptions& o,
                            unsigned seed) {
  Simulation sim(model, file, o);
  const Eigen::VectorXd theta = MujocoOracle(file).parameters_for(model);
  const Eigen::VectorXd damping = o.joint_damping ? model.damping() : Eigen::VectorXd::Zero(model.nv());
  Workspace ws(model);
  std::mt19937 rng(seed);
  double gap = 0, scale = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = random_vector(rng, model.nv(), 0.45), qd = random_vector(rng, model.nv(), 1.5),
                          tau = random_vector(rng, model.nv(), 10.0);
    sim.reset(q, qd);
    sim.step(tau);
    const Eigen::VectorXd expected =
        forward_dynamics(model, ws, q, qd, tau - damping.cwiseProduct(qd), theta);
    gap = std::max(gap, (sim.acceleration() - expected).cwiseAbs().maxCoeff());
    scale = std::max(scale, expected.cwiseAbs().maxCoeff());
  }
  return gap / scale;
}

TEST(Simulation, StepAccelerationIsArdlForwardDynamics) {
  EXPECT_LT(forward_dynamics_gap(lwr4(), lwr4_mjcf(), rigid_body_options(), 1), 1e-10);
}

TEST(Simulation, DampingOnAddsExactlyTheDampingTorque) {
  SimulationOptions o = rigid_body_options();
  o.joint_damping = true;
  EXPECT_LT(forward_dynamics_gap(lwr4(), lwr4_mjcf(), o, 2), 1e-10);
  // And the damping is really there: without the term the gap is large.
  const Model model = lwr4();
  Simulation on(model, lwr4_mjcf(), o), off(model, lwr4_mjcf(), rigid_body_options());
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3), qd = Eigen::VectorXd::Constant(7, 1.0),
                        tau = Eigen::VectorXd::Zero(7);
  on.reset(q, qd);
  off.reset(q, qd);
  on.step(tau);
  off.step(tau);
  EXPECT_GT((on.acceleration() - off.acceleration()).norm(), 0.1);
}

TEST(Simulation, LoadsUrdfThroughMujoco) {
  SimulationOptions o = rigid_body_options();
  o.timestep = 0.001;  // MuJoCo's default for a URDF is 0.002 s, more than the 1 kHz period
  EXPECT_LT(forward_dynamics_gap(lwr4(), model_path("kuka_lwr4.urdf"), o, 3), 1e-10);
  o.joint_damping = true;  // MuJoCo reads the URDF's <dynamics damping>
  EXPECT_LT(forward_dynamics_gap(lwr4(), model_path("kuka_lwr4.urdf"), o, 4), 1e-10);
}

TEST(Simulation, SemiImplicitEulerStep) {
  const Model model = lwr4();
  Simulation sim(model, lwr4_mjcf(), rigid_body_options());
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, -0.2), qd = Eigen::VectorXd::Constant(7, 0.5);
  sim.reset(q, qd);
  EXPECT_EQ(sim.time(), 0.0);
  sim.step(Eigen::VectorXd::Constant(7, 1.0));
  const double h = sim.timestep();
  EXPECT_NEAR(sim.time(), h, 1e-15);
  EXPECT_LT((sim.true_qd() - (qd + h * sim.acceleration())).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((sim.true_q() - (q + h * sim.true_qd())).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(sim.q(), sim.true_q());  // no noise asked for
  EXPECT_EQ(sim.tau(), Eigen::VectorXd::Constant(7, 1.0));
}

// A pendulum whose tip (a sphere) swings down onto a floor 30 degrees below the horizontal.
const char* const kPendulumUrdf = R"(<robot name="pendulum">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
</robot>)";

std::string pendulum_mjcf(const std::string& contype) {
  return R"(<mujoco model="pendulum"><option timestep="0.001"/><worldbody>
  <geom type="plane" size="2 2 0.1" contype=")" + contype + R"(" conaffinity="1"/>
  <body name="arm" pos="0 0 0.3"><joint name="hinge" type="hinge" axis="0 1 0"/>
    <inertial pos="0.5 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
    <geom type="sphere" pos="0.55 0 0" size="0.05" contype=")" + contype + R"(" conaffinity="1"/>
  </body></worldbody></mujoco>)";
}

TEST(Simulation, CollisionDetectionRunsWhereGeomsCanCollide) {
  const ScratchDir dir("contacts");
  const Model pendulum = io::load_urdf_string(kPendulumUrdf, "pendulum.urdf");
  // The angle the pendulum swings to from the horizontal in 0.6 s (it would reach the bottom,
  // pi / 2, in about 0.45 s).
  auto lowest_angle = [&](const std::string& file, bool contacts, bool* detects) {
    SimulationOptions o = rigid_body_options();
    o.contacts = contacts;
    Simulation sim(pendulum, file, o);
    *detects = sim.detects_contacts();
    double lowest = 0.0;
    for (int k = 0; k < 600; ++k) {
      sim.step(Eigen::VectorXd::Zero(1));
      lowest = std::max(lowest, std::abs(sim.true_q()[0]));
    }
    return lowest;
  };
  bool detects = false;
  const std::string colliding = write_file(dir, "colliding.xml", pendulum_mjcf("1"));
  EXPECT_LT(lowest_angle(colliding, true, &detects), 0.6) << "the floor stops it near pi / 6";
  EXPECT_TRUE(detects);
  EXPECT_GT(lowest_angle(colliding, false, &detects), 1.2) << "contacts off: it swings through";
  EXPECT_FALSE(detects);
  const std::string ghost = write_file(dir, "ghost.xml", pendulum_mjcf("0"));  // no pair collides
  EXPECT_GT(lowest_angle(ghost, true, &detects), 1.2);
  EXPECT_FALSE(detects);

  // The LWR IV's geoms collide with nothing (contype = conaffinity = 0): the states are bit for
  // bit those of MuJoCo's own step with its collision detection running.
  const Model model = lwr4();
  Simulation sim(model, lwr4_mjcf(), SimulationOptions{});
  EXPECT_FALSE(sim.detects_contacts());
  char error[1000] = "";
  mjModel* m = mj_loadXML(lwr4_mjcf().c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  m->opt.disableflags |= mjDSBL_ACTUATION;
  mj_setConst(m, d);
  mj_forward(m, d);
  sim.reset(sim.true_q(), sim.true_qd());
  bool same = true;
  for (int k = 0; k < 500 && same; ++k) {
    Eigen::VectorXd tau(7);
    for (int i = 0; i < 7; ++i) tau[i] = 0.2 * std::sin(0.01 * k * (i + 1)) - 0.1 * sim.true_qd()[i];
    sim.step(tau);
    for (int i = 0; i < 7; ++i) d->qfrc_applied[sim.mujoco_dofs()[i]] = tau[i];
    mj_step(m, d);
    for (int i = 0; i < 7; ++i)
      same = same && d->qpos[sim.mujoco_dofs()[i]] == sim.true_q()[i] &&
             d->qvel[sim.mujoco_dofs()[i]] == sim.true_qd()[i];
  }
  EXPECT_TRUE(same);
  EXPECT_NE(sim.true_qd(), Eigen::VectorXd::Zero(7)) << "the arm moved";
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(Simulation, JointsAreMappedByName) {
  const ScratchDir dir("mapping");
  const Model model = io::load_urdf_string(kTreeUrdf, "tree3.urdf");
  const std::string file = write_file(dir, "tree3.xml", tree_mjcf());
  Simulation sim(model, file, rigid_body_options());
  std::vector<int> identity(3);
  for (int i = 0; i < 3; ++i) identity[i] = i;
  ASSERT_NE(sim.mujoco_dofs(), identity) << "the test needs MuJoCo's DOF order to differ";
  EXPECT_EQ(sim.mujoco_dofs()[model.joint_index("jb1")], 0);
  EXPECT_LT(forward_dynamics_gap(model, file, rigid_body_options(), 5), 1e-10);
  // A torque on jb1 alone moves the slide only.
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(3);
  tau[model.joint_index("jb1")] = 3.0;
  sim.reset(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
  sim.step(tau);
  EXPECT_NEAR(sim.acceleration()[model.joint_index("jb1")], 3.0 / 0.6, 1e-12);
}

TEST(Simulation, ModelMismatchesAreNamed) {
  const ScratchDir dir("mismatch");
  const Model tree = io::load_urdf_string(kTreeUrdf, "tree3.urdf");
  std::string lwr_text;
  {
    std::ifstream is(lwr4_mjcf());
    std::stringstream ss;
    ss << is.rdbuf();
    lwr_text = ss.str();
  }
  const std::string renamed = std::regex_replace(lwr_text, std::regex("lwr_joint_3\""), "other_joint\"");
  try {
    Simulation(lwr4(), write_file(dir, "renamed.xml", renamed));
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.element(), "lwr_joint_3");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no joint \"lwr_joint_3\""));
  }
  try {
    Simulation(tree, write_file(dir, "hinge.xml", tree_mjcf("hinge")));
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("\"jb1\" is a MuJoCo hinge joint"));
  }
  try {
    Simulation(tree, write_file(dir, "extra.xml", tree_mjcf("slide", R"(<joint name="extra" axis="1 0 0"/>)")));
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("not in the ARDL model: extra"));
  }
  try {
    Simulation(tree, dir.path() + "/missing.xml");
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), dir.path() + "/missing.xml");
  }
}

TEST(MujocoParity, SameRobotAgreesToRoundingWithArmatureAddedToM) {
  const ScratchDir dir("parity");
  const Model model = io::load_urdf_string(kTreeUrdf, "tree3.urdf");
  std::string mjcf = tree_mjcf();
  const std::string ja1 = R"(<joint name="ja1" type="hinge" axis="0 1 0"/>)";
  mjcf.replace(mjcf.find(ja1), ja1.size(), R"(<joint name="ja1" type="hinge" axis="0 1 0" armature="0.05"/>)");
  const sim::MujocoParity p = sim::compare_with_mujoco(model, write_file(dir, "tree3.xml", mjcf), 30, 3);
  EXPECT_EQ(p.samples, 30);
  EXPECT_LT(p.mass_matrix_error, 1e-14);
  EXPECT_LT(p.bias_error, 1e-14);
  EXPECT_EQ(p.armature, Eigen::Vector3d(0.05, 0.0, 0.0));
  // The bundled LWR IV: its URDF and MJCF agree to the digits they are written with.
  const sim::MujocoParity lwr = sim::compare_with_mujoco(lwr4(), lwr4_mjcf());
  EXPECT_LT(lwr.mass_matrix_error, 1e-8);
  EXPECT_LT(lwr.bias_error, 1e-8);
}

TEST(MujocoParity, DifferentRobotsDifferAndMismatchedJointsAreErrors) {
  const ScratchDir dir("parity_mismatch");
  const Model model = io::load_urdf_string(kTreeUrdf, "tree3.urdf");
  std::string heavier = tree_mjcf();
  heavier.replace(heavier.find(R"(mass="1.5")"), 11, R"(mass="1.6")");
  const sim::MujocoParity p = sim::compare_with_mujoco(model, write_file(dir, "heavier.xml", heavier));
  EXPECT_GT(p.mass_matrix_error, 1e-3);
  EXPECT_GT(p.bias_error, 1e-3);
  EXPECT_THROW(sim::compare_with_mujoco(model, write_file(dir, "hinge.xml", tree_mjcf("hinge"))), ModelError);
  EXPECT_THROW(sim::compare_with_mujoco(model, write_file(dir, "ok.xml", tree_mjcf()), 0), InvalidArgumentError);
}

TEST(Simulation, ControlRateAndSubsteps) {
  const Model model = lwr4();
  SimulationOptions o;
  for (double bad : {300.0, 0.0, -1000.0, std::nan(""), 3000.0}) {
    o.control_rate_hz = bad;
    EXPECT_THROW(Simulation(model, lwr4_mjcf(), o), InvalidArgumentError) << bad;
  }
  o.control_rate_hz = 500;
  Simulation slow(model, lwr4_mjcf(), o);
  EXPECT_EQ(slow.substeps(), 2);
  EXPECT_DOUBLE_EQ(slow.period(), 0.002);
  slow.step(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(slow.time(), 0.002, 1e-15);
  o.control_rate_hz = 1000;
  o.timestep = 0.00025;
  Simulation fine(model, lwr4_mjcf(), o);
  EXPECT_EQ(fine.substeps(), 4);
  EXPECT_EQ(fine.timestep(), 0.00025);
  o.timestep = -1;
  EXPECT_THROW(Simulation(model, lwr4_mjcf(), o), InvalidArgumentError);
  o = SimulationOptions{};
  o.q_noise_std = -0.1;
  EXPECT_THROW(Simulation(model, lwr4_mjcf(), o), InvalidArgumentError);
}

TEST(Simulation, BadInputs) {
  const Model model = lwr4();
  Simulation sim(model, lwr4_mjcf());
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(7);
  EXPECT_THROW(sim.reset(Eigen::VectorXd::Zero(6), z), DimensionError);
  EXPECT_THROW(sim.reset(z, Eigen::VectorXd::Zero(8)), DimensionError);
  EXPECT_THROW(sim.step(Eigen::VectorXd::Zero(6)), DimensionError);
  Eigen::VectorXd bad = z;
  bad[4] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim.reset(bad, z), NonFiniteError);
  bad[4] = std::nan("");
  try {
    sim.step(bad);
    ADD_FAILURE() << "no error";
  } catch (const NonFiniteError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("tau[4] (lwr_joint_5)"));
  }
  EXPECT_EQ(sim.time(), 0.0);  // nothing happened
}

TEST(Simulation, MujocoBlowUpIsANonFiniteErrorWithTheTime) {
  const Model model = lwr4();
  Simulation sim(model, lwr4_mjcf());
  for (int k = 0; k < 5; ++k) sim.step(Eigen::VectorXd::Zero(7));
  Eigen::VectorXd huge = Eigen::VectorXd::Zero(7);
  huge[0] = 1e300;
  try {
    sim.step(huge);
    ADD_FAILURE() << "no error";
  } catch (const NonFiniteError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("qacc (lwr_joint_1) in the step from t = 0.005"));
  }
  EXPECT_THAT(sim.warnings(), ::testing::HasSubstr("QACC"));
  sim.reset(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7));
  sim.step(Eigen::VectorXd::Zero(7));  // usable again
  EXPECT_NEAR(sim.time(), 0.001, 1e-15);
}

TEST(Simulation, MujocoErrorsAreExceptions) {
  Simulation sim(lwr4(), lwr4_mjcf());  // installs the handlers
  EXPECT_THROW(mju_error("a test error"), sim::SimulationError);
}

TEST(Simulation, ClipsToEffortLimits) {
  const Model model = lwr4();
  SimulationOptions o;
  o.clip_torque = true;
  Simulation sim(model, lwr4_mjcf(), o);
  sim.step(Eigen::VectorXd::Constant(7, -1000.0));
  EXPECT_EQ(sim.applied_torque(), -model.effort_limits());
  EXPECT_EQ(sim.tau(), -model.effort_limits());
  o.clip_torque = false;
  Simulation raw(model, lwr4_mjcf(), o);
  raw.step(Eigen::VectorXd::Constant(7, -1000.0));
  EXPECT_EQ(raw.applied_torque(), Eigen::VectorXd::Constant(7, -1000.0));
}

/// Steps a gravity-compensated LWR (the file's joint damping holds it) and returns the measurement errors (measured - true) of q,
/// qd and tau, one column per step.
std::array<Eigen::MatrixXd, 3> noise_samples(Simulation& sim, int steps) {
  const Model& model = sim.model();
  const Eigen::VectorXd theta = MujocoOracle(lwr4_mjcf()).parameters_for(model);
  Workspace ws(model);
  std::array<Eigen::MatrixXd, 3> out;
  for (auto& m : out) m.resize(7, steps);
  sim.reset(Eigen::VectorXd::Constant(7, 0.2), Eigen::VectorXd::Zero(7));
  for (int k = 0; k < steps; ++k) {
    sim.step(gravity_torques(model, ws, sim.true_q(), theta));
    out[0].col(k) = sim.q() - sim.true_q();
    out[1].col(k) = sim.qd() - sim.true_qd();
    out[2].col(k) = sim.tau() - sim.applied_torque();
  }
  return out;
}

TEST(Simulation, SeededGaussianNoise) {
  const Model model = lwr4();
  SimulationOptions o;
  o.q_noise_std = 0.01;
  o.qd_noise_std = 0.02;
  o.tau_noise_std = 0.5;
  o.seed = 7;
  Simulation a(model, lwr4_mjcf(), o), b(model, lwr4_mjcf(), o);
  const int steps = 3000;
  const auto na = noise_samples(a, steps), nb = noise_samples(b, steps);
  const double std_dev[3] = {0.01, 0.02, 0.5};
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(na[s], nb[s]) << "same seed, same stream";
    const double mean = na[s].mean();
    const double measured = std::sqrt((na[s].array() - mean).square().sum() / (na[s].size() - 1));
    EXPECT_NEAR(measured / std_dev[s], 1.0, 0.03) << s;          // 21000 samples: sd ~0.5 %
    EXPECT_LT(std::abs(mean), 4.0 * std_dev[s] / std::sqrt(double(na[s].size()))) << s;
  }
  // The signals' noises are independent of each other.
  const double corr = (na[0].array() * na[1].array()).mean() / (0.01 * 0.02);
  EXPECT_LT(std::abs(corr), 0.05);
  // Each signal has its own stream: switching the torque noise off leaves q's.
  SimulationOptions quiet_tau = o;
  quiet_tau.tau_noise_std = 0.0;
  Simulation d(model, lwr4_mjcf(), quiet_tau);
  const auto nd = noise_samples(d, 50);
  EXPECT_EQ(nd[0], na[0].leftCols(50));
  EXPECT_EQ(nd[2], Eigen::MatrixXd::Zero(7, 50));
  // reset() restarts the stream; another seed gives another.
  EXPECT_EQ(noise_samples(a, 50)[0], na[0].leftCols(50));
  o.seed = 8;
  Simulation c(model, lwr4_mjcf(), o);
  EXPECT_GT((noise_samples(c, 50)[0] - na[0].leftCols(50)).norm(), 0.01);
}

}  // namespace
}  // namespace ardl::test
