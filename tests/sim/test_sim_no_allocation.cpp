// Simulation::step and the reference do not allocate. malloc is interposed in this executable
// and counted only inside allocations_during().
#include "sim_test_support.hpp"
#include "support/allocation_counter.hpp"

namespace ardl::test {
namespace {

TEST(SimNoAllocation, StepAndReferenceDoNotAllocate) {
  const Model model = lwr4();
  sim::SimulationOptions o;
  o.q_noise_std = o.qd_noise_std = o.tau_noise_std = 0.01;
  o.clip_torque = true;
  o.control_rate_hz = 500;  // two substeps
  sim::Simulation simulation(model, lwr4_mjcf(), o);
  const sim::FourierTrajectory reference(model);
  Eigen::VectorXd q(7), qd(7), qdd(7);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(7, 0.5);
  simulation.step(tau);
  const long n = allocations_during([&] {
    for (int k = 0; k < 100; ++k) {
      reference.evaluate(0.01 * k, q, qd, qdd);
      simulation.step(tau);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_GT(allocations_during([] { Eigen::VectorXd x(100); x.setZero(); }), 0);  // it counts
}

// The floating-base loop: the Fourier reference on the group, the simulation's coordinate maps
// (free and ball joints, position noise through integrate()) and the controllers' group errors.
TEST(SimNoAllocation, FloatingRobotStepAndControllersDoNotAllocate) {
  const std::string path = space_robot_mjcf();
  const Model model = sim::load_mjcf(path);
  ASSERT_TRUE(model.has_multi_dof_joints());
  sim::SimulationOptions o;
  o.q_noise_std = o.qd_noise_std = o.tau_noise_std = 0.01;
  sim::Simulation simulation(model, path, o);
  const ParameterLayout layout = ParameterLayout::inertial(model);
  const BaseParameters base = compute_base_parameters(model, layout);
  const control::TrackingGains gains = control::TrackingGains::uniform(model.nv(), 5.0, 4.0);
  control::DirectAdaptiveController adaptive(model, layout, base, gains);
  control::CompositeAdaptiveController composite(model, layout, base, gains);
  control::ComputedTorqueController computed(model, layout, base,
                                             base.project(layout.parameters(model)), gains);
  const Eigen::VectorXd q_d = simulation.true_q(), zero = Eigen::VectorXd::Zero(model.nv());
  Eigen::VectorXd qd_d = Eigen::VectorXd::Constant(model.nv(), 0.1);
  sim::FourierTrajectoryOptions to;
  to.max_amplitude = 0.3;
  const sim::FourierTrajectory reference(model, to);
  Eigen::VectorXd reference_q(model.nq()), reference_qd(model.nv()), reference_qdd(model.nv());
  simulation.step(zero);
  const long n = allocations_during([&] {
    for (int k = 0; k < 100; ++k) {
      reference.evaluate(0.001 * k, reference_q, reference_qd, reference_qdd);
      computed.compute(0.001 * k, simulation.q(), simulation.qd(), q_d, qd_d, zero);
      adaptive.compute(0.001 * k, simulation.q(), simulation.qd(), q_d, qd_d, zero);
      adaptive.learn(simulation.tau());
      composite.compute(0.001 * k, simulation.q(), simulation.qd(), q_d, qd_d, zero);
      composite.learn(simulation.tau());
      simulation.step(adaptive.torque());
    }
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace ardl::test
