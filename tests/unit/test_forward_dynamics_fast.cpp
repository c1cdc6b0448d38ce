// The fast articulated-body pass (src/algorithms/forward_dynamics.cpp) against the reference
// implementation (forward_dynamics_reference.cpp), entry by entry: the LWR IV, random trees with
// branches, prismatic joints, general axes and rotated placements, a tree of axis-aligned
// revolute and prismatic joints along +-x, +-y, +-z with and without rotated placements, and the
// 29-arm chain (203 joints).
#include <cstdio>

#include "support/test_helpers.hpp"
#include "../../src/algorithms/forward_dynamics_reference.hpp"
#include "../../src/workspace/scratch.hpp"

namespace ardl::test {
namespace {

/// A tree of 18 bodies whose joints are axis-aligned (every axis, both signs, revolute and
/// prismatic), every third placement rotated.
Model axis_aligned_tree() {
  ModelBuilder builder("axis_aligned_tree");
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 18;
  builder.add_link("base", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d com(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const Eigen::Vector3d d(1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng));
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    // Principal moments (a + b >= c holds for d in [0.5, 1.5] scaled by 0.01).
    const Eigen::Matrix3d I = R * (0.01 * d).asDiagonal() * R.transpose();
    builder.add_link("l" + std::to_string(i), 0.5 + 0.5 * (u(rng) + 1.0), com, I);
    JointSpec j;
    j.name = "j" + std::to_string(i);
    j.type = i % 4 == 3 ? JointType::Prismatic : JointType::Revolute;
    // Parent: the previous body, or one a few back (branches).
    const int parent = i == 0 ? -1 : (i % 5 == 0 ? (i - 3) : i - 1);
    j.parent = parent < 0 ? "base" : "l" + std::to_string(parent);
    j.child = "l" + std::to_string(i);
    j.origin.translation = Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.3 + 0.1 * u(rng));
    if (i % 3 == 1)
      j.origin.rotation =
          Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    j.axis = Eigen::Vector3d::Zero();
    j.axis[i % 3] = (i / 3) % 2 == 0 ? 1.0 : -1.0;
    j.limits.lower = -2.0, j.limits.upper = 2.0, j.limits.velocity = 1.0, j.limits.effort = 1.0;
    builder.add_joint(j);
  }
  return builder.build();
}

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
