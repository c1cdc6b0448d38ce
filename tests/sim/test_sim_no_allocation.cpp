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

}  // namespace
}  // namespace ardl::test
