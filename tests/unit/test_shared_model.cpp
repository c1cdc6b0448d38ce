// What threads may share: one Model, ParameterLayout and BaseParameters (immutable after
// construction, read concurrently), with a Workspace (and a controller) per thread. The test runs
// the dynamics, the regressors and a composite adaptive controller in four threads at once over
// the same model and checks every result against the same calls made on one thread; under
// ThreadSanitizer (scripts/run_thread_sanitizer_test.sh) it also proves the reads race-free.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "ardl/ardl.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

struct Results {
  std::vector<Eigen::VectorXd> tau, y_theta, control;
  std::vector<Eigen::MatrixXd> M, Y;
};

/// One thread's work: its own Workspace and controller, the shared model, layout and base.
Results run(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
            unsigned seed) {
  Workspace ws(model, layout);
  control::CompositeAdaptiveController controller(model, layout, base,
                                                  control::TrackingGains::uniform(model.nv(), 5.0, 10.0));
  const Eigen::VectorXd theta = layout.parameters(model);
  std::mt19937 rng(seed);
  Results r;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = random_configuration(model, rng), qd = random_vector(rng, model.nv()),
                          qdd = random_vector(rng, model.nv());
    r.tau.push_back(inverse_dynamics(model, ws, q, qd, qdd));
    r.M.push_back(mass_matrix(model, ws, q));
    r.Y.push_back(inverse_dynamics_regressor(model, ws, layout, q, qd, qdd));
    r.y_theta.push_back(slotine_li_regressor_times(model, ws, layout, q, qd, qd, qdd, theta));
    r.control.push_back(controller.compute(0.001 * k, q, qd, q, qd, qdd));
    controller.learn(r.tau.back());
  }
  return r;
}

TEST(SharedModel, ThreadsWithAWorkspaceEachGetTheSingleThreadedResults) {
  const Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(model);
  const BaseParameters base = compute_base_parameters(model, layout);
  constexpr int kThreads = 4;
  std::vector<Results> expected;
  for (int t = 0; t < kThreads; ++t) expected.push_back(run(model, layout, base, 100 + t));

  std::vector<Results> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { got[t] = run(model, layout, base, 100 + t); });
  for (auto& th : threads) th.join();

  for (int t = 0; t < kThreads; ++t)
    for (std::size_t k = 0; k < expected[t].tau.size(); ++k) {
      // Bit-equal: the same inputs on the same code, whatever runs beside it.
      EXPECT_EQ(got[t].tau[k], expected[t].tau[k]) << "thread " << t << " sample " << k;
      EXPECT_EQ(got[t].M[k], expected[t].M[k]);
      EXPECT_EQ(got[t].Y[k], expected[t].Y[k]);
      EXPECT_EQ(got[t].y_theta[k], expected[t].y_theta[k]);
      EXPECT_EQ(got[t].control[k], expected[t].control[k]);
    }
}

}  // namespace
}  // namespace ardl::test
