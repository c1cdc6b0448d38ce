// Configuration-space operations (include/ardl/model/configuration.hpp): integrate and
// difference invert each other, continuous joints move the short way round, random
// configurations stay in the sampling window, bad input is a typed error, no allocation.
#include <cmath>

#include "ardl/model/configuration.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

/// One joint of each kind: revolute with limits, continuous, prismatic with limits.
Model three_kinds() {
  return io::load_urdf_string(R"(<robot name="kinds"><link name="b"/>
    <link name="l1"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
    <link name="l2"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
    <link name="l3"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
    <joint name="r" type="revolute"><parent link="b"/><child link="l1"/><axis xyz="0 0 1"/>
      <limit lower="-0.5" upper="1.5" effort="1" velocity="1"/></joint>
    <joint name="c" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/></joint>
    <joint name="p" type="prismatic"><parent link="l2"/><child link="l3"/><axis xyz="1 0 0"/>
      <limit lower="0.1" upper="0.3" effort="1" velocity="1"/></joint></robot>)");
}

TEST(Configuration, NeutralIsTheZeroOfEveryJoint) {
  const Model m = three_kinds();
  EXPECT_EQ(neutral_configuration(m), Eigen::VectorXd::Zero(3));
}

TEST(Configuration, IntegrateMovesAlongTheVelocityAndDifferenceInvertsIt) {
  for (const Model& m : {io::load_urdf(model_path("kuka_lwr4.urdf")), three_kinds()}) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q0 = ardl::random_configuration(m, rng);
      Eigen::VectorXd v(m.nv());
      for (int i = 0; i < m.nv(); ++i) v[i] = 2.0 * u(rng);  // |v| < pi: no whole turn
      const double dt = 0.3 + 0.5 * (1.0 + u(rng));
      const Eigen::VectorXd q1 = integrate(m, q0, v, dt);
      EXPECT_LT((q1 - (q0 + v * dt)).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((difference(m, q0, q1) - v * dt).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_LT(difference(m, q1, q1).cwiseAbs().maxCoeff(), 1e-300);
    }
  }
}

TEST(Configuration, ContinuousJointsMoveTheShortWayRound) {
  const Model m = three_kinds();
  const Eigen::Vector3d q0(0.2, 3.0, 0.15);
  const Eigen::Vector3d q1(0.2, -3.0, 0.15);  // 2 pi - 6 = 0.283 rad ahead, not 6 rad back
  const Eigen::VectorXd v = difference(m, q0, q1);
  EXPECT_NEAR(v[1], 2.0 * M_PI - 6.0, 1e-15);
  EXPECT_EQ(v[0], 0.0);
  // The revolute joint does not wrap: its limits make -3 and 3 different positions.
  EXPECT_EQ(difference(m, Eigen::Vector3d(3.0, 0, 0), Eigen::Vector3d(-3.0, 0, 0))[0], -6.0);
  // integrate(q0, q1 - q0) is q1 up to whole turns of the continuous joint.
  const Eigen::VectorXd back = integrate(m, q0, v, 1.0);
  EXPECT_NEAR(std::remainder(back[1] - q1[1], 2.0 * M_PI), 0.0, 1e-15);
  // A whole turn is the same configuration; half a turn is taken as -pi.
  EXPECT_NEAR(difference(m, Eigen::Vector3d(0, 1.0, 0), Eigen::Vector3d(0, 1.0 + 4.0 * M_PI, 0))[1], 0.0, 1e-14);
  EXPECT_NEAR(difference(m, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, M_PI, 0))[1], -M_PI, 1e-15);
}

TEST(Configuration, NormalizeWrapsOnlyContinuousAngles) {
  const Model m = three_kinds();
  const Eigen::VectorXd q = normalize(m, Eigen::Vector3d(7.0, 7.0, 0.2));
  EXPECT_EQ(q[0], 7.0);
  EXPECT_NEAR(q[1], 7.0 - 2.0 * M_PI, 1e-15);
  EXPECT_EQ(q[2], 0.2);
  const double wrapped = normalize(m, Eigen::Vector3d(0, -M_PI, 0))[1];
  EXPECT_GE(wrapped, -M_PI);
  EXPECT_LT(wrapped, M_PI);
}

TEST(Configuration, RandomConfigurationsFillTheSamplingWindow) {
  const Model m = three_kinds();
  std::mt19937_64 rng(3);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::VectorXd q = ardl::random_configuration(m, rng);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  // Limits of the revolute and prismatic joints; one turn centred on 0 for the continuous one.
  const Eigen::Vector3d lower(-0.5, -M_PI, 0.1), upper(1.5, M_PI, 0.3);
  EXPECT_TRUE((lo.array() >= lower.array()).all()) << lo.transpose();
  EXPECT_TRUE((hi.array() < upper.array()).all()) << hi.transpose();
  EXPECT_LT((lo - lower).cwiseQuotient(upper - lower).maxCoeff(), 0.01);
  EXPECT_LT((upper - hi).cwiseQuotient(upper - lower).maxCoeff(), 0.01);
  std::mt19937_64 again(3);
  std::mt19937_64 first(3);
  EXPECT_EQ(ardl::random_configuration(m, again), ardl::random_configuration(m, first));
}

TEST(Configuration, BadInputIsATypedErrorNamingTheArgument) {
  const Model m = three_kinds();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3), v = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(integrate(m, Eigen::VectorXd::Zero(2), v, 0.1), DimensionError);
  EXPECT_THROW(integrate(m, q, Eigen::VectorXd::Zero(4), 0.1), DimensionError);
  EXPECT_THROW(difference(m, q, Eigen::VectorXd::Zero(2)), DimensionError);
  Eigen::VectorXd out(2);
  EXPECT_THROW(integrate_into(m, q, v, 0.1, out), DimensionError);
  EXPECT_THROW(difference_into(m, q, q, out), DimensionError);
  Eigen::VectorXd bad = q;
  bad[1] = std::nan("");
  try {
    integrate(m, bad, v, 0.1);
    ADD_FAILURE();
  } catch (const NonFiniteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("integrate(): q[1]"));
  }
  try {
    difference(m, q, bad);
    ADD_FAILURE();
  } catch (const NonFiniteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("difference(): q1[1]"));
  }
  EXPECT_THROW(integrate(m, q, v, INFINITY), InvalidArgumentError);
  EXPECT_THROW(normalize(m, bad), NonFiniteError);
}

}  // namespace
}  // namespace ardl::test
