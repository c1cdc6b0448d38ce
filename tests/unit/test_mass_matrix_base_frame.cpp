// The mass matrix's base-frame pass (what mass_matrix runs) against the reference with composites
// in body coordinates, entry by entry: bundled robots, random chains and trees with prismatic
// joints, general axes and rotated placements, and the 29-arm chain (203 joints).
#include <cstdio>

#include "support/test_helpers.hpp"
#include "../../src/algorithms/mass_matrix_base_frame.hpp"
#include "../../src/workspace/scratch.hpp"

namespace ardl::test {
namespace {

std::vector<TestRobot> mass_matrix_robots() {
  std::vector<TestRobot> r;
  r.push_back({"kuka_lwr4", io::load_urdf(model_path("kuka_lwr4.urdf")), ""});
  r.push_back({"franka_panda", io::load_urdf(model_path("franka_panda.urdf")), ""});
  // 4 .. 29 joints (full and partial blocks of eight rows), chains and trees.
  for (int k = 0; k < 6; ++k)
    r.push_back(random_test_robot(5100u + 37u * static_cast<unsigned>(k), 4 + 5 * k, k % 2 == 1));
  r.push_back({"lwr4_chain3", io::load_urdf(chain_path(3)), ""});
  r.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
  return r;
}

const std::vector<TestRobot>& robots() {
  static const std::vector<TestRobot> r = mass_matrix_robots();
  return r;
}

class MassMatrixBaseFrame : public ::testing::TestWithParam<int> {
 protected:
  const TestRobot& robot() const { return robots()[GetParam()]; }
};

TEST_P(MassMatrixBaseFrame, MatchesReferenceEntryByEntry) {
  const Model& m = robot().model;
  Workspace ws(m), ref_ws(m);
  std::mt19937 rng(21);
  const int n = m.nv();
  double worst = 0;
  for (int t = 0; t < 4; ++t) {
    // The model's theta, then non-physical ones (negative masses, inertias that are no inertias).
    const Eigen::VectorXd theta =
        t == 0 ? Eigen::VectorXd(m.parameters()) : random_vector(rng, m.num_parameters(), 2.0);
    Eigen::VectorXd q = random_configuration(m, rng);
    if (t == 3)  // angles far outside [-pi, pi]
      for (int i = 0; i < m.num_bodies(); ++i)
        if (m.joint_model(i).rotational()) q[m.joint_model(i).idx_q()] *= 40.0;
    Eigen::MatrixXd M = Eigen::MatrixXd::Constant(n, n, 7.0), M_ref(n, n);
    mass_matrix_into(m, ws, q, theta, M);
    detail::mass_matrix_reference(m, ref_ws.scratch(), q, theta, M_ref);
    const double e = entrywise_error(M, M_ref);
    EXPECT_LT(e, 1e-13) << robot().label << " trial " << t;
    worst = std::max(worst, e);
    // Zero exactly where the reference is (joints on different branches), and symmetric.
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        if (M_ref(j, k) == 0.0) EXPECT_EQ(M(j, k), 0.0) << robot().label << " (" << j << ", " << k << ")";
        EXPECT_EQ(M(j, k), M(k, j)) << robot().label << " (" << j << ", " << k << ")";
      }
  }
  std::printf("[ %s ] base frame vs reference, worst entry / largest entry: %.2e\n",
              robot().label.c_str(), worst);
}

// The public entry points agree with each other and with the pass on a matrix with a stride.
TEST_P(MassMatrixBaseFrame, EntryPointsAgree) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(22);
  const int n = m.nv();
  const Eigen::VectorXd q = random_configuration(m, rng);
  const Eigen::MatrixXd M = mass_matrix(m, ws, q);
  Eigen::MatrixXd big = Eigen::MatrixXd::Constant(n + 3, n + 2, 5.0);
  mass_matrix_into(m, ws, q, m.parameters(), big.block(1, 2, n, n));
  EXPECT_EQ(Eigen::MatrixXd(big.block(1, 2, n, n)), M) << robot().label;
  EXPECT_EQ(big.row(0).cwiseEqual(5.0).count(), n + 2);
  EXPECT_EQ(big.bottomRows(2).cwiseEqual(5.0).count(), 2 * (n + 2));
  EXPECT_EQ(big.block(1, 0, n, 2).cwiseEqual(5.0).count(), 2 * n);
}

INSTANTIATE_TEST_SUITE_P(Robots, MassMatrixBaseFrame,
                         ::testing::Range(0, static_cast<int>(robots().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return robots()[info.param].label;
                         });

TEST(MassMatrixBaseFrameRobots, HavePrismaticJointsBranchesAndGeneralAxes) {
  int prismatic = 0, branches = 0, general_axes = 0, chains = 0;
  for (const TestRobot& r : robots()) {
    if (r.label.rfind("random_", 0) != 0) continue;
    std::vector<int> children(r.model.num_bodies(), 0);
    bool chain = true;
    for (int i = 0; i < r.model.num_bodies(); ++i) {
      const Body& b = r.model.body(i);
      prismatic += b.joint_type == JointType::Prismatic;
      general_axes += r.model.joint_model(i).alignment() == AxisAlignment::General;
      chain = chain && b.parent == i - 1;
      if (b.parent >= 0 && ++children[b.parent] == 2) ++branches;
    }
    chains += chain;
  }
  EXPECT_GT(prismatic, 2);
  EXPECT_GT(branches, 2);
  EXPECT_GT(general_axes, 2);
  EXPECT_GE(chains, 2);
}

}  // namespace
}  // namespace ardl::test
