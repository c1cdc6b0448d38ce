// Regressor identities (docs/algorithms.md §10.2, 10.3, 10.10) on the bundled robots, chains and
// random trees, with random (also non-physical) parameters.
#include <type_traits>
#include <utility>
#include <limits>

#include "support/reference_regressor.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

class Regressors : public ::testing::TestWithParam<int> {
 protected:
  static const std::vector<TestRobot>& robots() {
    static const std::vector<TestRobot> r = [] {
      auto all = all_robots();
      all.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
      return all;
    }();
    return r;
  }
  const Model& model() const { return robots()[GetParam()].model; }
  static ParameterLayout full_layout(const Model& m) {
    JointParameterOptions o;
    o.viscous = o.coulomb = o.offset = o.armature = true;
    o.coulomb_width = 0.05;
    return ParameterLayout::with_joint_parameters(m, o);
  }
};

TEST_P(Regressors, TimesThetaEqualsInverseDynamicsForAnyTheta) {
  const Model& m = model();
  const ParameterLayout layout = ParameterLayout::inertial(m);
  Workspace ws(m, layout);
  std::mt19937 rng(61);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          qdd = random_vector(rng, m.nv());
    const Eigen::VectorXd theta = trial == 0 ? m.parameters() : random_vector(rng, layout.size());
    const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd, theta);
    EXPECT_LT(relative_error(Y * theta, tau), 1e-12) << robots()[GetParam()].label;
    // Gravity and mass-matrix columns.
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv());
    const Eigen::MatrixXd Yg = inverse_dynamics_regressor(m, ws, layout, q, zero, zero);
    const Eigen::VectorXd g = gravity_torques(m, ws, q, theta);
    EXPECT_LT(relative_error(Yg * theta, g), 1e-12);
    const int k = trial % m.nv();
    const Eigen::MatrixXd Yk =
        inverse_dynamics_regressor(m, ws, layout, q, zero, Eigen::VectorXd::Unit(m.nv(), k));
    const Eigen::MatrixXd M = mass_matrix(m, ws, q, theta);
    EXPECT_LT(relative_error(Yk * theta - g, M.col(k)), 1e-12);
  }
}

TEST_P(Regressors, EqualsTheTextbookRegressorEntryByEntry) {
  const Model& m = model();
  const ParameterLayout layout = ParameterLayout::inertial(m);
  Workspace ws(m, layout);
  std::mt19937 rng(64);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          qdd = random_vector(rng, m.nv());
    const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
    const Eigen::MatrixXd R = reference_regressor(m, q, qd, qdd);
    const double scale = R.cwiseAbs().maxCoeff();
    EXPECT_LT((Y - R).cwiseAbs().maxCoeff(), 1e-13 * scale) << robots()[GetParam()].label;
  }
}

TEST_P(Regressors, ZeroPatternFollowsTheTree) {
  const Model& m = model();
  const ParameterLayout layout = ParameterLayout::inertial(m);
  Workspace ws(m, layout);
  std::mt19937 rng(62);
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(
      m, ws, layout, random_configuration(m, rng), random_vector(rng, m.nv()), random_vector(rng, m.nv()));
  for (int j = 0; j < m.nv(); ++j)
    for (int i = 0; i < m.num_bodies(); ++i) {
      const bool in_subtree = i >= j && i < m.body(j).subtree_end;
      const double block = Y.row(j).segment<10>(10 * i).cwiseAbs().maxCoeff();
      if (!in_subtree) EXPECT_EQ(block, 0.0) << "row " << j << " body " << i;
      if (in_subtree && i == j) EXPECT_GT(block, 0.0);
    }
}

TEST_P(Regressors, SlotineLiRegressor) {
  const Model& m = model();
  const ParameterLayout layout = full_layout(m);
  Workspace ws(m, layout);
  std::mt19937 rng(63);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        qdd = random_vector(rng, m.nv()), qd_r = random_vector(rng, m.nv()),
                        qdd_r = random_vector(rng, m.nv());
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
  const Eigen::MatrixXd Ysl_same = slotine_li_regressor(m, ws, layout, q, qd, qd, qdd);
  EXPECT_LT(relative_error(Ysl_same, Y), 1e-14);
  const Eigen::MatrixXd Ysl = slotine_li_regressor(m, ws, layout, q, qd, qd_r, qdd_r);
  const Eigen::VectorXd theta = random_vector(rng, layout.size());
  const Eigen::VectorXd pi = theta.head(layout.num_inertial());
  const Eigen::MatrixXd M = mass_matrix(m, ws, q, pi);
  const Eigen::MatrixXd C = coriolis_matrix(m, ws, q, qd, pi);
  const Eigen::VectorXd g = gravity_torques(m, ws, q, pi);
  Eigen::VectorXd joint(m.nv());
  for (int j = 0; j < m.nv(); ++j)
    joint[j] = theta[layout.joint_column(j, "Fv")] * qd_r[j] +
               theta[layout.joint_column(j, "Fc")] * std::tanh(qd_r[j] / 0.05) +
               theta[layout.joint_column(j, "Fo")] + theta[layout.joint_column(j, "Ia")] * qdd_r[j];
  EXPECT_LT(relative_error(Ysl * theta, M * qdd_r + C * qd_r + g + joint), 1e-12)
      << robots()[GetParam()].label;
}

TEST_P(Regressors, ProductsWithoutFormingYEqualProductsWithY) {
  const Model& m = model();
  const ParameterLayout layout = full_layout(m);
  Workspace ws(m, layout);
  std::mt19937 rng(64);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        qdd = random_vector(rng, m.nv()), qd_r = random_vector(rng, m.nv()),
                        qdd_r = random_vector(rng, m.nv()), s = random_vector(rng, m.nv()),
                        theta = random_vector(rng, layout.size());
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
  EXPECT_LT(relative_error(inverse_dynamics_regressor_times(m, ws, layout, q, qd, qdd, theta), Y * theta), 1e-12);
  EXPECT_LT(relative_error(inverse_dynamics_regressor_transpose_times(m, ws, layout, q, qd, qdd, s),
                           Y.transpose() * s), 1e-12);
  const Eigen::MatrixXd Ysl = slotine_li_regressor(m, ws, layout, q, qd, qd_r, qdd_r);
  EXPECT_LT(relative_error(slotine_li_regressor_times(m, ws, layout, q, qd, qd_r, qdd_r, theta), Ysl * theta), 1e-12);
  EXPECT_LT(relative_error(slotine_li_regressor_transpose_times(m, ws, layout, q, qd, qd_r, qdd_r, s),
                           Ysl.transpose() * s), 1e-12);
  // Both from one forward pass (an adaptive step), against the formed matrix.
  slotine_li_regressor_times_and_transpose_times(m, ws, layout, q, qd, qd_r, qdd_r, theta, s);
  EXPECT_LT(relative_error(ws.tau(), Ysl * theta), 1e-12);
  EXPECT_LT(relative_error(ws.regressor_product(), Ysl.transpose() * s), 1e-12);
}

// A workspace's results can be read, not written: ws.Y()'s structural zeros (below) rely on it.
template <class T>
constexpr bool is_const_reference = std::is_reference_v<T> && std::is_const_v<std::remove_reference_t<T>>;
static_assert(is_const_reference<decltype(std::declval<Workspace&>().Y())>);
static_assert(is_const_reference<decltype(std::declval<Workspace&>().tau())>);
static_assert(is_const_reference<decltype(std::declval<Workspace&>().M())>);
static_assert(is_const_reference<decltype(std::declval<Workspace&>().regressor_product())>);
static_assert(is_const_reference<decltype(std::declval<Workspace&>().body_poses())>);

// ws.Y() keeps its structural zeros from construction (only the subtree blocks are rewritten);
// a caller's matrix gets every entry. Both must agree whatever was in the caller's matrix, and
// whichever regressor wrote ws.Y() before.
TEST_P(Regressors, WorkspaceResultEqualsCallersMatrixWithEveryEntryWritten) {
  const Model& m = model();
  const ParameterLayout layout = full_layout(m);
  Workspace ws(m, layout);
  std::mt19937 rng(65);
  Eigen::MatrixXd into(m.nv(), layout.size());
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          qdd = random_vector(rng, m.nv()), qd_r = random_vector(rng, m.nv()),
                          qdd_r = random_vector(rng, m.nv());
    into.setConstant(std::numeric_limits<double>::quiet_NaN());
    inverse_dynamics_regressor_into(m, ws, layout, q, qd, qdd, into);
    EXPECT_EQ(inverse_dynamics_regressor(m, ws, layout, q, qd, qdd), into);
    into.setConstant(std::numeric_limits<double>::quiet_NaN());
    slotine_li_regressor_into(m, ws, layout, q, qd, qd_r, qdd_r, into);
    EXPECT_EQ(slotine_li_regressor(m, ws, layout, q, qd, qd_r, qdd_r), into);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, Regressors, ::testing::Range(0, 8));

TEST(ParameterLayout, NamesAndDefaults) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  JointParameterOptions o;
  o.viscous = o.coulomb = true;
  const ParameterLayout l = ParameterLayout::with_joint_parameters(m, o);
  EXPECT_EQ(l.size(), 70 + 14);
  EXPECT_EQ(l.names()[17], "lwr_link_2.Ixz");
  EXPECT_EQ(l.names()[72], "lwr_joint_2.Fv");
  EXPECT_EQ(l.column("lwr_joint_7.Fc"), 83);
  EXPECT_EQ(l.joint_column(1, "Fo"), -1);
  EXPECT_EQ(l.joint_column(6, JointParameter::Coulomb), 83);
  EXPECT_EQ(l.joint_column(1, JointParameter::Viscous), 72);
  EXPECT_EQ(l.joint_column(1, JointParameter::Offset), -1);
  EXPECT_EQ(l.joint_column(1, JointParameter::Armature), -1);
  EXPECT_THROW(l.joint_column(7, JointParameter::Viscous), InvalidArgumentError);
  EXPECT_THROW(l.column("lwr_joint_9.Fv"), InvalidArgumentError);
  const Eigen::VectorXd theta = l.parameters(m);
  EXPECT_EQ(theta[72], 0.2);  // damping from the URDF
  EXPECT_EQ(theta[73], 0.3);  // Coulomb friction from the URDF
  Workspace wrong(m);         // sized for the inertial layout
  EXPECT_THROW(inverse_dynamics_regressor(m, wrong, l, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7),
                                          Eigen::VectorXd::Zero(7)),
               DimensionError);
}

TEST(ParameterLayout, CoulombWidthPerJoint) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  JointParameterOptions o;
  o.coulomb = true;
  o.coulomb_widths = {0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07};
  const ParameterLayout l = ParameterLayout::with_joint_parameters(m, o);
  EXPECT_EQ(l.coulomb_width(3), 0.04);
  Workspace ws(m, l);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3), qd = Eigen::VectorXd::Constant(7, 0.02),
                        qdd = Eigen::VectorXd::Zero(7);
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, l, q, qd, qdd);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(l.size());
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(Y(j, l.joint_column(j, "Fc")), std::tanh(0.02 / o.coulomb_widths[j]));
    theta[l.joint_column(j, "Fc")] = 1.0 + j;
  }
  // The O(n) products and the filtered regressor use the same widths.
  EXPECT_LT(relative_error(inverse_dynamics_regressor_times(m, ws, l, q, qd, qdd, theta), Y * theta), 1e-14);
  EXPECT_LT(relative_error(slotine_li_regressor_transpose_times(m, ws, l, q, qd, qd, qdd, qd), Y.transpose() * qd), 1e-14);
  FilteredRegressor f(m, l, 5.0, 1e-3, FilterStart::AtRest);  // W_0 = Y2_0 at rest start
  const Eigen::MatrixXd W = f.update(q, qd);
  for (int j = 0; j < 7; ++j)
    EXPECT_DOUBLE_EQ(W(j, l.joint_column(j, "Fc")), std::tanh(0.02 / o.coulomb_widths[j]));
  o.coulomb_widths = {0.01, 0.02};
  EXPECT_THAT([&] { ParameterLayout::with_joint_parameters(m, o); },
              ::testing::ThrowsMessage<DimensionError>(::testing::HasSubstr("coulomb_widths has size 2, expected model.nv() = 7")));
  o.coulomb_widths = {0.01, 0.02, 0.03, 0.0, 0.05, 0.06, 0.07};
  EXPECT_THAT([&] { ParameterLayout::with_joint_parameters(m, o); },
              ::testing::ThrowsMessage<InvalidArgumentError>(::testing::HasSubstr("coulomb_widths[3] (joint 'lwr_joint_4')")));
}

}  // namespace
}  // namespace ardl::test
