// The Fourier reference trajectory: limits, exact derivatives, periodicity, seeding; on
// spherical and floating joints, motions on the group with the body velocity and its rate.
#include "ardl/model/model_builder.hpp"
#include "ardl/sim/mjcf.hpp"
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

TEST(FourierTrajectory, SphericalAndFloatingJointsMoveOnTheirGroups) {
  // The space robot: a floating base, two hinges and a ball wrist (nq 13, nv 11).
  const Model model = sim::load_mjcf(space_robot_mjcf());
  FourierTrajectoryOptions o;
  o.max_amplitude = 0.6;
  o.period = 5.0;
  std::mt19937_64 rng(3);
  o.center = random_configuration(model, rng);
  o.center.segment<4>(9) *= 1.0 + 5e-7;  // within kQuaternionNormTolerance: rescaled
  const FourierTrajectory tr(model, o);
  EXPECT_NEAR(tr.center().segment<4>(9).norm(), 1.0, 1e-15);
  o.center.segment<4>(9).normalize();
  ASSERT_EQ(tr.configuration_size(), model.nq());
  ASSERT_EQ(tr.size(), model.nv());
  EXPECT_LT((tr.center() - o.center).cwiseAbs().maxCoeff(), 1e-15);  // quaternions rescaled
  const int nq = model.nq(), nv = model.nv();
  Eigen::VectorXd q(nq), qp(nq), qm(nq), v(nv), vp(nv), vm(nv), a(nv), ap(nv), am(nv);
  const Eigen::VectorXd position_bound = tr.position_bound(), velocity_bound = tr.velocity_bound();
  const double h = 1e-5;
  double worst_v = 0.0, worst_a = 0.0, scale_a = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.0125 * k;
    tr.evaluate(t, q, v, a);
    // Unit quaternions; the series stay within their bounds: the ball's rotation from the
    // centre turns by at most the sum of its three series, the base's origin moves by at most
    // its linear series along each axis of the centre's frame.
    EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-15);
    EXPECT_NEAR(q.segment<4>(9).norm(), 1.0, 1e-15);
    const Eigen::VectorXd from_centre = difference(model, o.center, q);
    EXPECT_LE(from_centre.segment<3>(8).norm(), position_bound.segment<3>(8).sum() + 1e-12);
    const Eigen::Quaterniond Q_c(o.center[6], o.center[3], o.center[4], o.center[5]);
    const Eigen::Vector3d p = Q_c.conjugate() * (q.head<3>() - o.center.head<3>());
    for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(p[c]), position_bound[3 + c] + 1e-12);
    for (int c = 0; c < nv; ++c) EXPECT_LE(std::abs(v[c]), velocity_bound[c] + 1e-12) << c;
    // qd_d is the body velocity of the motion: q(t + h) (-) q(t - h) = 2 h v + O(h^3); qdd_d
    // is the rate of its coordinates.
    tr.evaluate(t + h, qp, vp, ap);
    tr.evaluate(t - h, qm, vm, am);
    worst_v = std::max(worst_v, (difference(model, qm, qp) / (2 * h) - v).cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, ((vp - vm) / (2 * h) - a).cwiseAbs().maxCoeff());
    scale_a = std::max(scale_a, a.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_v, 1e-8);
  EXPECT_LT(worst_a, 1e-8 * (1.0 + scale_a));
  EXPECT_GT(scale_a, 0.1);  // the motion is not trivially slow
  std::printf("[ space robot ] Fourier reference: body velocity vs central differences %.1e, "
              "acceleration %.1e of %.1e\n", worst_v, worst_a, scale_a);
  // The hinges keep the plain series about their centre.
  EXPECT_LE(std::abs(q[7] - o.center[7]), position_bound[6] + 1e-15);
  // Explicit coefficients: zero amplitudes hold the centre; sizes and quaternions are checked.
  const FourierTrajectory still(model, o.center, Eigen::MatrixXd::Zero(nv, 2), Eigen::MatrixXd::Zero(nv, 2), 1.0);
  still.evaluate(0.7, q, v, a);
  EXPECT_LT((q - o.center).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(v.norm() + a.norm(), 0.0);
  EXPECT_THROW(FourierTrajectory(model, Eigen::VectorXd::Zero(nv), Eigen::MatrixXd::Zero(nv, 2),
                                 Eigen::MatrixXd::Zero(nv, 2), 1.0),
               DimensionError);
  Eigen::VectorXd off = o.center;
  off[6] *= 1.01;
  EXPECT_THROW(FourierTrajectory(model, off, Eigen::MatrixXd::Zero(nv, 2), Eigen::MatrixXd::Zero(nv, 2), 1.0),
               InvalidArgumentError);
  o.center = off;
  EXPECT_THROW(FourierTrajectory(model, o), InvalidArgumentError);
  o.center = Eigen::VectorXd::Zero(nv);  // nv entries where nq are due
  EXPECT_THROW(FourierTrajectory(model, o), DimensionError);
  o.center = still.center();
  o.center[7] = std::nan("");
  EXPECT_THROW(FourierTrajectory(model, o), InvalidArgumentError);
  EXPECT_THROW(tr.evaluate(0.0, v, v, a), DimensionError);
  // Without position or velocity limits the ball and the base need max_amplitude.
  EXPECT_THROW(FourierTrajectory{model}, InvalidArgumentError);
}

TEST(FourierTrajectory, VelocityMarginHoldsOnSphericalJoints) {
  // A ball joint limited to 2 rad/s per coordinate, beside a hinge: every body-frame coordinate
  // of the ball's velocity stays within the margin, and the scale uses a good part of it.
  ModelBuilder b("ball");
  b.add_link(LinkSpec{"base"});
  b.add_link("l1", 1.0, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal());
  b.add_link("l2", 0.5, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  JointSpec ball;
  ball.name = "ball";
  ball.type = JointType::Spherical;
  ball.parent = "base";
  ball.child = "l1";
  ball.limits.velocity = 2.0;
  b.add_joint(ball);
  JointSpec hinge;
  hinge.name = "hinge";
  hinge.parent = "l1";
  hinge.child = "l2";
  hinge.origin.translation = Eigen::Vector3d(0.2, 0, 0);
  hinge.limits = {-1.0, 1.0, 3.0};
  b.add_joint(hinge);
  const Model model = b.build();
  ASSERT_EQ(model.nq(), 5);
  ASSERT_EQ(model.nv(), 4);
  FourierTrajectoryOptions o;
  o.max_amplitude = 10.0;
  o.velocity_margin = 0.5;
  const FourierTrajectory tr(model, o);
  const Eigen::VectorXd bound = tr.velocity_bound();
  EXPECT_NEAR(bound.head<3>().maxCoeff(), 0.5 * 2.0, 1e-12);  // the rate bound is active
  EXPECT_LE(bound[3], 0.5 * 3.0 + 1e-12);
  Eigen::VectorXd q(5), v(4), a(4), fastest = Eigen::VectorXd::Zero(4);
  for (int k = 0; k <= 20000; ++k) {
    tr.evaluate(o.period * k / 20000.0, q, v, a);
    fastest = fastest.cwiseMax(v.cwiseAbs());
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE(fastest[c], 0.5 * 2.0) << c;
    EXPECT_GT(fastest[c], 0.1 * 0.5 * 2.0) << c;
  }
  EXPECT_LE(std::abs(fastest[3]), 0.5 * 3.0);
}

}  // namespace
}  // namespace ardl::test
