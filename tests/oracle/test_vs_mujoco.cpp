// MuJoCo as an independent oracle: its own M (mj_fullM) and bias forces (qfrc_bias = C qd + g)
// on the same robot, loaded from the MJCF.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "support/mujoco_oracle.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

void compare_with_mujoco(const TestRobot& r, int states, double tolerance) {
  MujocoOracle mj(r.mjcf, r.mjcf_is_text);
  ASSERT_EQ(mj.nv(), r.model.nv()) << r.label;
  // MuJoCo re-diagonalises inertias on load; ARDL is given MuJoCo's compiled values so that
  // both evaluate the same rigid bodies. The file values agree with those to ~1e-6.
  const Eigen::VectorXd theta = mj.parameters_for(r.model);
  EXPECT_LT(relative_error(theta, r.model.parameters()), 2e-6) << r.label;
  const Model m = r.model.with_parameters(theta);
  Workspace ws(m);
  std::mt19937 rng(42);
  double worst_M = 0, worst_bias = 0;
  for (int k = 0; k < states; ++k) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv(), 2.0);
    Eigen::MatrixXd M_mj;
    Eigen::VectorXd bias_mj;
    mj.evaluate(m, q, qd, M_mj, bias_mj);
    const Eigen::VectorXd bias = coriolis_times_velocity(m, ws, q, qd) + gravity_torques(m, ws, q);
    const Eigen::VectorXd rnea = inverse_dynamics(m, ws, q, qd, Eigen::VectorXd::Zero(m.nv()));
    worst_M = std::max(worst_M, relative_error(mass_matrix(m, ws, q), M_mj));
    worst_bias = std::max({worst_bias, relative_error(bias, bias_mj), relative_error(rnea, bias_mj)});
  }
  EXPECT_LT(worst_M, tolerance) << r.label;
  EXPECT_LT(worst_bias, tolerance) << r.label;
  std::ostringstream figures;
  figures << r.label << ": max relative error M " << std::scientific << std::setprecision(2)
          << worst_M << ", bias " << worst_bias;
  ::testing::Test::RecordProperty("figures", figures.str());
  std::cout << "[ figures  ] " << figures.str() << "\n";
}

TEST(MujocoOracle, KukaLwr4) {
  compare_with_mujoco({"lwr4", io::load_urdf(model_path("kuka_lwr4.urdf")), model_path("kuka_lwr4.xml")},
                      50, 1e-9);
}

TEST(MujocoOracle, FrankaPanda) {
  compare_with_mujoco(
      {"panda", io::load_urdf(model_path("franka_panda.urdf")), model_path("franka_panda.xml")}, 50,
      1e-9);
}

TEST(MujocoOracle, Chain3Arms) {
  const std::string p = chain_path(3);
  compare_with_mujoco({"chain3", io::load_urdf(p), p.substr(0, p.size() - 5) + ".xml"}, 20, 1e-9);
}

TEST(MujocoOracle, Chain29Arms203Dof) {
  const std::string p = chain_path(29);
  const Model m = io::load_urdf(p);
  ASSERT_EQ(m.nv(), 203);
  compare_with_mujoco({"chain29", m, p.substr(0, p.size() - 5) + ".xml"}, 5, 1e-9);
}

TEST(MujocoOracle, RandomTreesWithPrismaticJointsAndRotatedInertials) {
  for (const auto& r : random_robots(6)) compare_with_mujoco(r, 20, 1e-9);
}

TEST(MujocoOracle, UrdfFileValuesAreUsedExactlyWhereMujocoKeepsThem) {
  // Random robots give MuJoCo principal axes directly (quat + diaginertia), so MuJoCo keeps the
  // file's values and ARDL's own URDF conversion (inertial rotation, parallel axes, fixed-joint
  // merging) is checked directly against MuJoCo.
  for (const auto& r : random_robots(3)) {
    MujocoOracle mj(r.mjcf, true);
    EXPECT_LT(relative_error(mj.parameters_for(r.model), r.model.parameters()), 1e-13) << r.label;
  }
}

}  // namespace
}  // namespace ardl::test
