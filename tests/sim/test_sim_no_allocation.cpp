// Simulation::step and the reference do not allocate. malloc is interposed in this executable
// and counted only inside allocations_during().
#include <malloc.h>

#include <atomic>

#include "sim_test_support.hpp"

extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(size_t n) {
  if (counting) ++allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t s) {
  if (counting) ++allocations;
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, size_t n) {
  if (counting) ++allocations;
  return __libc_realloc(p, n);
}

namespace ardl::test {
namespace {

template <class F>
long allocations_during(F f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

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
