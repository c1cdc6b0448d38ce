// The Coriolis matrix's base-frame pass (what coriolis_matrix runs) against the reference with
// composites in body coordinates, entry by entry: bundled robots, random chains and trees with
// prismatic joints, general axes and rotated placements, and the 29-arm chain (203 joints).
#include <cstdio>

#include "support/test_helpers.hpp"
#include "../../src/algorithms/coriolis_base_frame.hpp"
#include "../../src/workspace/scratch.hpp"

namespace ardl::test {
namespace {

std::vector<TestRobot> coriolis_robots() {
  std::vector<TestRobot> r = bundled_robots();
  // 4 .. 29 joints (full and partial blocks of eight rows), chains and trees.
  for (int k = 0; k < 6; ++k)
    r.push_back(random_test_robot(5300u + 41u * static_cast<unsigned>(k), 4 + 5 * k, k % 2 == 1));
  r.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
  return r;
}

const std::vector<TestRobot>& robots() {
  static const std::vector<TestRobot> r = coriolis_robots();
  return r;
}

class CoriolisBaseFrame : public ::testing::TestWithParam<int> {
 protected:
  const TestRobot& robot() const { return robots()[GetParam()]; }
};

TEST_P(CoriolisBaseFrame, MatchesReferenceEntryByEntry) {
  const Model& m = robot().model;
  Workspace ws(m), ref_ws(m);
  std::mt19937 rng(23);
  const int n = m.nv();
  double worst = 0;
  for (int t = 0; t < 4; ++t) {
    // The model's theta, then non-physical ones (negative masses, inertias that are no inertias).
    const Eigen::VectorXd theta =
        t == 0 ? Eigen::VectorXd(m.parameters()) : random_vector(rng, m.num_parameters(), 2.0);
    Eigen::VectorXd q = random_configuration(m, rng);
    const Eigen::VectorXd qd = random_vector(rng, n, t == 2 ? 10.0 : 1.0);
    if (t == 3)  // angles far outside [-pi, pi]
      for (int i = 0; i < m.num_bodies(); ++i)
        if (m.joint_model(i).rotational()) q[m.joint_model(i).idx_q()] *= 40.0;
    Eigen::MatrixXd C = Eigen::MatrixXd::Constant(n, n, 7.0), C_ref(n, n);
    coriolis_matrix_into(m, ws, q, qd, theta, C);
    detail::coriolis_matrix_reference(m, ref_ws.scratch(), q, qd, theta, C_ref);
    const double e = entrywise_error(C, C_ref);
    EXPECT_LT(e, 1e-13) << robot().label << " trial " << t;
    worst = std::max(worst, e);
    // Exactly zero for joints on different branches (neither in the other's subtree).
    const auto& bodies = m.bodies();
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const bool related = (k >= j && k < bodies[j].subtree_end) || (j >= k && j < bodies[k].subtree_end);
        if (!related) EXPECT_EQ(C(j, k), 0.0) << robot().label << " (" << j << ", " << k << ")";
      }
  }
  std::printf("[ %s ] base frame vs reference, worst entry / largest entry: %.2e\n",
              robot().label.c_str(), worst);
}

// The public entry points agree with each other and with the pass on a matrix with a stride.
TEST_P(CoriolisBaseFrame, EntryPointsAgree) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(24);
  const int n = m.nv();
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n, 1.0);
  const Eigen::MatrixXd C = coriolis_matrix(m, ws, q, qd);
  Eigen::MatrixXd big = Eigen::MatrixXd::Constant(n + 3, n + 2, 5.0);
  coriolis_matrix_into(m, ws, q, qd, m.parameters(), big.block(1, 2, n, n));
  EXPECT_EQ(big.block(1, 2, n, n), C);
  EXPECT_EQ(big.row(0), Eigen::RowVectorXd::Constant(n + 2, 5.0));
  EXPECT_EQ(big.leftCols(2), Eigen::MatrixXd::Constant(n + 3, 2, 5.0));
  // C qd equals the bias forces without gravity.
  const Eigen::VectorXd Cqd = C * qd;
  const Eigen::VectorXd expected = coriolis_times_velocity(m, ws, q, qd);
  EXPECT_LT((Cqd - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff()), 1e-12)
      << robot().label;
}

INSTANTIATE_TEST_SUITE_P(Robots, CoriolisBaseFrame,
                         ::testing::Range(0, static_cast<int>(robots().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return robots()[info.param].label; });

}  // namespace
}  // namespace ardl::test
