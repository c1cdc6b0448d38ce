// The fast articulated-body pass (src/algorithms/forward_dynamics.cpp) against the reference
// implementation (forward_dynamics_reference.cpp), entry by entry: the LWR IV, random trees with
// branches, prismatic joints, general axes and rotated placements, a tree of axis-aligned
// revolute and prismatic joints along +-x, +-y, +-z with and without rotated placements, and the
// 29-arm chain (203 joints).
#include <cstdio>

#include "support/axis_aligned_tree.hpp"
#include "support/test_helpers.hpp"
#include "../../src/algorithms/forward_dynamics_reference.hpp"
#include "../../src/workspace/scratch.hpp"

namespace ardl::test {
namespace {

const std::vector<TestRobot>& robots() {
  static const std::vector<TestRobot> r = [] {
    std::vector<TestRobot> v;
    v.push_back({"kuka_lwr4", io::load_urdf(model_path("kuka_lwr4.urdf")), ""});
    v.push_back({"franka_panda", io::load_urdf(model_path("franka_panda.urdf")), ""});
    v.push_back({"axis_aligned_tree", axis_aligned_tree(), ""});
    for (int k = 0; k < 4; ++k)  // one chain, the rest trees
      v.push_back(random_test_robot(5100u + 37u * static_cast<unsigned>(k), 6 + 4 * k, k != 1));
    v.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
    return v;
  }();
  return r;
}

class ForwardDynamicsFast : public ::testing::TestWithParam<int> {
 protected:
  const TestRobot& robot() const { return robots()[static_cast<std::size_t>(GetParam())]; }
};

// Entry by entry, relative to the largest |qdd| of the reference, with the nominal and with a
// random (physical) scaling of the parameters, at random states.
TEST_P(ForwardDynamicsFast, MatchesReferenceEntryByEntry) {
  const Model& m = robot().model;
  Workspace ws(m), ref_ws(m);
  std::mt19937 rng(23);
  const int n = m.nv();
  double worst = 0;
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd theta = m.parameters();
    if (t % 2 == 1) {
      // Each body's parameters scaled by a positive factor stay physical.
      std::uniform_real_distribution<double> f(0.5, 2.0);
      for (int b = 0; b < m.num_bodies(); ++b) theta.segment<10>(10 * b) *= f(rng);
    }
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n, 2.0),
                          tau = random_vector(rng, n, 5.0);
    Eigen::VectorXd qdd(n), qdd_ref(n);
    forward_dynamics_into(m, ws, q, qd, tau, theta, qdd);
    detail::forward_dynamics_reference("test", m, ref_ws.scratch(), q, qd, tau, theta, qdd_ref);
    const double e = relative_error(qdd, qdd_ref);
    EXPECT_LT(e, 1e-12) << robot().label << " state " << t;
    worst = std::max(worst, e);
  }
  std::printf("[ %s ] fast vs reference, worst entry / largest entry: %.2e\n",
              robot().label.c_str(), worst);
}

INSTANTIATE_TEST_SUITE_P(Robots, ForwardDynamicsFast,
                         ::testing::Range(0, static_cast<int>(robots().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return robots()[static_cast<std::size_t>(info.param)].label;
                         });

}  // namespace
}  // namespace ardl::test
