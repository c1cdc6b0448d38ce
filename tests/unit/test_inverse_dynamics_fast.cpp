// The fast recursive Newton-Euler pass (src/algorithms/inverse_dynamics.cpp) against the
// reference implementation (inverse_dynamics_reference.cpp), entry by entry: the bundled robots,
// a tree of axis-aligned revolute and prismatic joints along +-x, +-y, +-z with and without
// rotated placements, random chains and trees (prismatic joints, general axes, rotated
// placements) and the 29-arm chain (203 joints); with gravity and qdd, and without either (the
// form coriolis_times_velocity() runs).
#include <cstdio>

#include "support/axis_aligned_tree.hpp"
#include "support/test_helpers.hpp"
#include "../../src/algorithms/inverse_dynamics_reference.hpp"
#include "../../src/workspace/scratch.hpp"

namespace ardl::test {
namespace {

const std::vector<TestRobot>& robots() {
  static const std::vector<TestRobot> r = [] {
    std::vector<TestRobot> v = bundled_robots();
    v.push_back({"axis_aligned_tree", axis_aligned_tree(), ""});
    for (int k = 0; k < 4; ++k)  // one chain, the rest trees
      v.push_back(random_test_robot(6200u + 41u * static_cast<unsigned>(k), 6 + 5 * k, k != 1));
    v.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
    return v;
  }();
  return r;
}

class InverseDynamicsFast : public ::testing::TestWithParam<int> {
 protected:
  const TestRobot& robot() const { return robots()[static_cast<std::size_t>(GetParam())]; }
};

// Entry by entry, relative to the largest |tau| of the reference, with the nominal and with a
// random scaling of the parameters, at random states.
TEST_P(InverseDynamicsFast, MatchesReferenceEntryByEntry) {
  const Model& m = robot().model;
  Workspace ws(m), ref_ws(m);
  std::mt19937 rng(31);
  const int n = m.nv();
  double worst = 0, worst_no_gravity = 0;
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd theta = m.parameters();
    if (t % 2 == 1) {
      std::uniform_real_distribution<double> f(0.5, 2.0);
      for (int b = 0; b < m.num_bodies(); ++b) theta.segment<10>(10 * b) *= f(rng);
    }
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n, 2.0),
                          qdd = random_vector(rng, n, 5.0);
    Eigen::VectorXd tau(n), tau_ref(n);
    inverse_dynamics_into(m, ws, q, qd, qdd, theta, tau);
    detail::inverse_dynamics_reference(m, ref_ws.scratch(), q, qd, qdd.data(), theta.data(), true,
                                       tau_ref);
    const double e = relative_error(tau, tau_ref);
    EXPECT_LT(e, 1e-13) << robot().label << " state " << t;
    worst = std::max(worst, e);
    // Without gravity and qdd: C(q, qd) qd.
    coriolis_times_velocity_into(m, ws, q, qd, theta, tau);
    detail::inverse_dynamics_reference(m, ref_ws.scratch(), q, qd, nullptr, theta.data(), false,
                                       tau_ref);
    const double e0 = relative_error(tau, tau_ref);
    EXPECT_LT(e0, 1e-13) << robot().label << " state " << t << " (C qd)";
    worst_no_gravity = std::max(worst_no_gravity, e0);
  }
  std::printf("[ %s ] fast vs reference, worst entry / largest entry: %.2e (C qd: %.2e)\n",
              robot().label.c_str(), worst, worst_no_gravity);
}

INSTANTIATE_TEST_SUITE_P(Robots, InverseDynamicsFast,
                         ::testing::Range(0, static_cast<int>(robots().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return robots()[static_cast<std::size_t>(info.param)].label;
                         });

}  // namespace
}  // namespace ardl::test
