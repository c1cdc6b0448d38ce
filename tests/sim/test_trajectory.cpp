// The Fourier reference trajectory: limits, exact derivatives, periodicity, seeding.
#include "sim_test_support.hpp"

namespace ardl::test {
namespace {

using sim::FourierTrajectory;
using sim::FourierTrajectoryOptions;

struct Samples {
  Eigen::MatrixXd q, qd, qdd;  // nv x samples
};

Samples sample(const sim::Trajectory& tr, double t0, double t1, int count) {
  Samples s;
  const int n = tr.size();
  s.q.resize(n, count);
  s.qd.resize(n, count);
  s.qdd.resize(n, count);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < count; ++k) {
    tr.evaluate(t0 + (t1 - t0) * k / (count - 1), q, qd, qdd);
    s.q.col(k) = q;
    s.qd.col(k) = qd;
    s.qdd.col(k) = qdd;
  }
  return s;
}

TEST(FourierTrajectory, WithinPositionAndVelocityLimits) {
  const Model model = lwr4();
  FourierTrajectoryOptions o;
  const FourierTrajectory tr(model, o);
  const Samples s = sample(tr, 0.0, o.period, 20001);
  const Eigen::VectorXd lower = model.lower_position_limits(), upper = model.upper_position_limits(),
                        vmax = model.velocity_limits();
  for (int i = 0; i < model.nv(); ++i) {
    const double c = 0.5 * (lower[i] + upper[i]), room = 0.5 * (upper[i] - lower[i]);
    EXPECT_EQ(tr.center()[i], c);
    const double reach = (s.q.row(i).array() - c).abs().maxCoeff();
    const double speed = s.qd.row(i).cwiseAbs().maxCoeff();
    EXPECT_LE(reach, tr.position_bound()[i] + 1e-12) << i;
    EXPECT_LE(speed, tr.velocity_bound()[i] + 1e-12) << i;
    EXPECT_LE(reach, o.position_margin * room) << i;
    EXPECT_LE(speed, o.velocity_margin * vmax[i]) << i;
    // Exciting: every joint uses a good part of what the margins allow, at speed.
    EXPECT_GT(reach, 0.4 * tr.position_bound()[i]) << i;
    EXPECT_GT(speed, 0.3 * o.velocity_margin * vmax[i]) << i;
    EXPECT_GT(s.qdd.row(i).cwiseAbs().maxCoeff(), 0.1) << i;
  }
  // One bound is active on each joint: the scale is the largest the margins permit.
  const Eigen::VectorXd pos_use = tr.position_bound().cwiseQuotient(o.position_margin * 0.5 * (upper - lower));
  const Eigen::VectorXd vel_use = tr.velocity_bound().cwiseQuotient(o.velocity_margin * vmax);
  EXPECT_LT((pos_use.cwiseMax(vel_use).array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(FourierTrajectory, DerivativesAreExact) {
  const FourierTrajectory tr(lwr4());
  const int n = tr.size();
  const double h = 1e-5;
  Eigen::VectorXd q(n), qd(n), qdd(n), qp(n), qdp(n), qddp(n), qm(n), qdm(n), qddm(n);
  double worst_v = 0, worst_a = 0;
  for (double t : {0.0, 0.37, 2.5, 7.1, 33.3}) {
    tr.evaluate(t, q, qd, qdd);
    tr.evaluate(t + h, qp, qdp, qddp);
    tr.evaluate(t - h, qm, qdm, qddm);
    worst_v = std::max(worst_v, ((qp - qm) / (2 * h) - qd).cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, ((qdp - qdm) / (2 * h) - qdd).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_v, 1e-8);  // O(h^2 qddd) + rounding
  EXPECT_LT(worst_a, 1e-8);
}

TEST(FourierTrajectory, PeriodicAndSeeded) {
  const Model model = lwr4();
  FourierTrajectoryOptions o;
  o.period = 4.0;
  o.harmonics = 4;
  const FourierTrajectory a(model, o), b(model, o);
  EXPECT_EQ(a.phase(), b.phase());
  EXPECT_EQ(a.amplitude().cols(), 4);
  const Samples s0 = sample(a, 1.0, 2.0, 11), s1 = sample(a, 5.0, 6.0, 11);
  EXPECT_LT((s0.q - s1.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((s0.qd - s1.qd).cwiseAbs().maxCoeff(), 1e-12);
  o.seed = 2;
  const FourierTrajectory c(model, o);
  EXPECT_GT((c.phase() - a.phase()).norm(), 1.0);
  EXPECT_EQ(c.amplitude(), a.amplitude());  // the scale does not depend on the phases
}

TEST(FourierTrajectory, OptionsAndCentre) {
  const Model model = lwr4();
  FourierTrajectoryOptions o;
  o.max_amplitude = 0.3;
  const FourierTrajectory capped(model, o);
  EXPECT_LE(capped.position_bound().maxCoeff(), 0.3 + 1e-15);
  o.center = Eigen::VectorXd::Constant(7, 0.5);
  const FourierTrajectory shifted(model, o);
  Eigen::VectorXd q(7), qd(7), qdd(7);
  shifted.evaluate(0.0, q, qd, qdd);
  EXPECT_LE((q.array() - 0.5).abs().maxCoeff(), 0.3 + 1e-15);
  o.center = Eigen::VectorXd::Constant(7, 2.5);  // outside joint 2's range
  EXPECT_THROW(FourierTrajectory(model, o), InvalidArgumentError);
  o.center = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(FourierTrajectory(model, o), DimensionError);
  o = FourierTrajectoryOptions{};
  o.harmonics = 0;
  EXPECT_THROW(FourierTrajectory(model, o), InvalidArgumentError);
  o = FourierTrajectoryOptions{};
  o.position_margin = 1.5;
  EXPECT_THROW(FourierTrajectory(model, o), InvalidArgumentError);
  Eigen::VectorXd wrong(6);
  EXPECT_THROW(capped.evaluate(0.0, wrong, qd, qdd), DimensionError);
  EXPECT_THROW(capped.evaluate(std::nan(""), q, qd, qdd), NonFiniteError);
}

TEST(FourierTrajectory, UnlimitedJointNeedsMaxAmplitude) {
  const Model model = io::load_urdf_string(R"(<robot name="spin">
    <link name="base"/>
    <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  </robot>)");
  try {
    FourierTrajectory tr(model);
    ADD_FAILURE() << "no error";
  } catch (const InvalidArgumentError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("joint j1"));
  }
  FourierTrajectoryOptions o;
  o.max_amplitude = 2.0;
  const FourierTrajectory tr(model, o);
  EXPECT_NEAR(tr.position_bound()[0], 2.0, 1e-15);
}

}  // namespace
}  // namespace ardl::test
