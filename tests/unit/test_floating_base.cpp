// Spherical and floating joints: the configuration operations, the dynamics identities on a
// floating tree, the floating model's agreement with the fixed-base model of the same file where
// the base is at rest, the inverse-dynamics derivatives along the tangent directions, and the
// functions that refuse such models. MuJoCo's own M and bias forces on floating MJCF models:
// tests/sim/test_floating_base_mujoco.cpp.
#include <algorithm>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>

#include "../../src/algorithms/multi_dof_dynamics.hpp"
#include "../../src/algorithms/rnea_derivatives.hpp"
#include "../../src/workspace/scratch.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

/// A floating torso with two arms on spherical shoulders (each with an elbow hinge) and a leg
/// of a hinge and a slider: every joint kind, with anchors away from the body origins. With
/// `shoulder` = Revolute the floating root is the only multi-coordinate joint (the model has a
/// floating_base_subtree(), the single-coordinate passes' path); `ball_leaf` adds a massless body
/// on a spherical joint at the shin (no dynamic effect; the textbook passes' path).
Model floating_tree(JointType shoulder = JointType::Spherical, bool ball_leaf = false) {
  ModelBuilder b("floating_tree");
  auto link = [&](const std::string& name, double m, Eigen::Vector3d c, Eigen::Vector3d d) {
    Eigen::Matrix3d I = d.asDiagonal();
    I(0, 1) = I(1, 0) = 0.1 * d.minCoeff();
    b.add_link(name, m, c, I);
  };
  b.add_link(LinkSpec{"world"});
  link("torso", 8.0, {0.02, -0.01, 0.1}, {0.30, 0.25, 0.12});
  link("upper_l", 1.5, {0.0, 0.1, -0.02}, {0.02, 0.005, 0.02});
  link("lower_l", 1.0, {0.01, 0.12, 0.0}, {0.015, 0.004, 0.015});
  link("upper_r", 1.4, {0.0, -0.1, 0.01}, {0.02, 0.006, 0.021});
  link("lower_r", 0.9, {0.0, -0.11, 0.02}, {0.012, 0.003, 0.013});
  link("thigh", 2.0, {0.0, 0.0, -0.2}, {0.04, 0.04, 0.01});
  link("shin", 1.2, {0.01, 0.0, -0.15}, {0.03, 0.03, 0.008});
  auto joint = [&](const std::string& name, JointType type, const std::string& parent,
                   const std::string& child, Eigen::Vector3d at, Eigen::Vector3d axis) {
    JointSpec j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.child = child;
    j.origin.translation = at;
    j.origin.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    j.axis = axis;
    b.add_joint(j);
  };
  joint("root", JointType::Floating, "world", "torso", {0.1, 0.0, 1.0}, {0, 0, 1});
  joint("shoulder_l", shoulder, "torso", "upper_l", {0.0, 0.2, 0.3}, {0, 0, 1});
  joint("elbow_l", JointType::Revolute, "upper_l", "lower_l", {0.0, 0.25, 0.0}, {1, 0, 0});
  joint("shoulder_r", shoulder, "torso", "upper_r", {0.0, -0.2, 0.3}, {0, 0, 1});
  joint("elbow_r", JointType::Continuous, "upper_r", "lower_r", {0.0, -0.25, 0.0}, {0.6, 0, 0.8});
  joint("hip", JointType::Revolute, "torso", "thigh", {0.0, 0.0, -0.1}, {0, 1, 0});
  joint("knee", JointType::Prismatic, "thigh", "shin", {0.0, 0.0, -0.4}, {0, 0, 1});
  if (ball_leaf) {
    b.add_link(LinkSpec{"sensor"});
    joint("sensor_ball", JointType::Spherical, "shin", "sensor", {0.0, 0.1, -0.3}, {0, 0, 1});
  }
  return b.build();
}

Eigen::VectorXd random_velocity(const Model& m, std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(m.nv());
  for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = u(rng);
  return v;
}

TEST(FloatingBase, ModelCountsCoordinatesPerJoint) {
  const Model m = floating_tree();
  EXPECT_TRUE(m.has_multi_dof_joints());
  EXPECT_EQ(m.num_bodies(), 7);
  EXPECT_EQ(m.nq(), 7 + 4 + 1 + 4 + 1 + 1 + 1);
  EXPECT_EQ(m.nv(), 6 + 3 + 1 + 3 + 1 + 1 + 1);
  const std::vector<int> idx_q{0, 7, 11, 12, 16, 17, 18}, idx_v{0, 6, 9, 10, 13, 14, 15};
  EXPECT_EQ(m.idx_qs(), idx_q);
  EXPECT_EQ(m.idx_vs(), idx_v);
  EXPECT_EQ(m.joint_model(0).subspace(), (Eigen::Matrix<double, 6, 6>::Identity()));
  EXPECT_EQ(m.upper_position_limits().size(), m.nq());
  EXPECT_EQ(m.velocity_limits().size(), m.nv());
  EXPECT_TRUE(std::isinf(m.upper_position_limits()[3]));
  const Eigen::VectorXd q0 = neutral_configuration(m);
  EXPECT_EQ(q0.segment<4>(3), Eigen::Vector4d(0, 0, 0, 1));  // (x, y, z, w)
  EXPECT_EQ(q0.segment<4>(7), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_TRUE(m.joint_model(2).single_dof());
  EXPECT_FALSE(m.joint_model(1).single_dof());
}

TEST(FloatingBase, SingleCoordinatePassesOnTheSubtreeEqualTheTextbookPasses) {
  // The same robot through both paths: a massless ball-jointed leaf moves nothing but sends the
  // model down the textbook passes; its rows and columns are zero there.
  const Model fast = floating_tree(JointType::Revolute), slow = floating_tree(JointType::Revolute, true);
  ASSERT_NE(fast.floating_base_subtree(), nullptr);
  ASSERT_EQ(slow.floating_base_subtree(), nullptr);
  ASSERT_EQ(slow.nv(), fast.nv() + 3);
  Workspace wf(fast), ws(slow);
  std::mt19937_64 rng(14);
  const int n = fast.nv();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(slow, rng), v = random_velocity(slow, rng);
    const Eigen::VectorXd a = random_velocity(slow, rng, 2.0);
    const Eigen::VectorXd qf = q.head(fast.nq()), vf = v.head(n), af = a.head(n);
    const Eigen::MatrixXd M = mass_matrix(slow, ws, q);
    const double m_scale = M.cwiseAbs().maxCoeff();
    EXPECT_LT((mass_matrix(fast, wf, qf) - M.topLeftCorner(n, n)).cwiseAbs().maxCoeff(), 1e-14 * m_scale);
    EXPECT_EQ(M.bottomRows(3).cwiseAbs().maxCoeff(), 0.0);
    Eigen::VectorXd a0 = a;
    a0.tail(3).setZero();  // the leaf's own motion moves nothing, but it rides on the shin
    const Eigen::VectorXd tau = inverse_dynamics(slow, ws, q, v, a0);
    const double t_scale = tau.cwiseAbs().maxCoeff();
    EXPECT_LT((inverse_dynamics(fast, wf, qf, vf, af) - tau.head(n)).cwiseAbs().maxCoeff(), 1e-13 * t_scale);
    EXPECT_LT((gravity_torques(fast, wf, qf) - gravity_torques(slow, ws, q).head(n)).cwiseAbs().maxCoeff(), 1e-13 * t_scale);
    EXPECT_LT((coriolis_times_velocity(fast, wf, qf, vf) - coriolis_times_velocity(slow, ws, q, v).head(n)).cwiseAbs().maxCoeff(), 1e-13 * t_scale);
  }
}


TEST(FloatingBase, SubtreePathOnTreesOfEveryPaddingAgainstTheTextbookPasses) {
  // Random URDF trees on a floating root, 1 + 5 ... 1 + 17 bodies (the scratch is padded to
  // multiples of 8 for the whole model, the subtree has one body less): the subtree path's M,
  // tau, g, C qd, ABA and regressors against the textbook passes and the kinetic energy.
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  for (const int joints : {5, 7, 8, 9, 15, 16, 17}) {
    RandomRobotOptions o;
    o.moving_joints = joints;
    const Model m = io::load_urdf_string(make_random_robot(300u + static_cast<unsigned>(joints), o).urdf,
                                         "random.urdf", floating);
    ASSERT_NE(m.floating_base_subtree(), nullptr) << joints;
    const ParameterLayout layout = ParameterLayout::inertial(m);
    Workspace ws(m, layout), textbook_ws(m);
    std::mt19937_64 rng(15);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
      const Eigen::VectorXd a = random_velocity(m, rng, 2.0);
      const Eigen::MatrixXd M = mass_matrix(m, ws, q);
      const double T = kinetic_energy(m, ws, q, v);
      EXPECT_NEAR(0.5 * v.dot(M * v), T, 1e-13 * T) << joints;
      const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, v, a);
      const Eigen::VectorXd qdd = forward_dynamics(m, ws, q, v, tau);
      EXPECT_LT((qdd - a).cwiseAbs().maxCoeff(), 1e-8) << joints;
      Eigen::VectorXd qdd_textbook(m.nv());
      detail::multi_dof_forward_dynamics("test", m, textbook_ws.scratch(), q.data(), v.data(),
                                         tau.data(), m.parameters().data(), qdd_textbook.data());
      EXPECT_LT((qdd - qdd_textbook).cwiseAbs().maxCoeff(), 1e-11 * (1.0 + qdd.cwiseAbs().maxCoeff())) << joints;
      // The regressors, entry by entry against the textbook pass.
      const Eigen::VectorXd v_r = random_velocity(m, rng), a_r = random_velocity(m, rng, 2.0);
      const ParameterLayout& inertial = layout;
      const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, inertial, q, v, a);
      const Eigen::MatrixXd Y_SL = slotine_li_regressor(m, ws, inertial, q, v, v_r, a_r);
      Eigen::MatrixXd Y_textbook(m.nv(), inertial.size()), Y_SL_textbook(m.nv(), inertial.size());
      detail::multi_dof_slotine_li_regressor(m, textbook_ws.scratch(), q.data(), v.data(), v.data(),
                                             a.data(), Y_textbook);
      detail::multi_dof_slotine_li_regressor(m, textbook_ws.scratch(), q.data(), v.data(), v_r.data(),
                                             a_r.data(), Y_SL_textbook);
      EXPECT_LT((Y - Y_textbook).cwiseAbs().maxCoeff(), 1e-12 * Y_textbook.cwiseAbs().maxCoeff()) << joints;
      EXPECT_LT((Y_SL - Y_SL_textbook).cwiseAbs().maxCoeff(), 1e-12 * Y_SL_textbook.cwiseAbs().maxCoeff()) << joints;
      EXPECT_LT((Y * m.parameters() - tau).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + tau.cwiseAbs().maxCoeff())) << joints;
      const Eigen::VectorXd cv = coriolis_times_velocity(m, ws, q, v);
      EXPECT_LT((coriolis_matrix(m, ws, q, v) * v - cv).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + cv.cwiseAbs().maxCoeff()));
      EXPECT_LT((M * a + cv + gravity_torques(m, ws, q) - tau).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + tau.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(FloatingBase, IntegrateAndDifferenceAreInverse) {
  const Model m = floating_tree();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    const Eigen::VectorXd v = random_velocity(m, rng, 1.5);  // rotations below pi
    const Eigen::VectorXd q1 = integrate(m, q, v, 1.0);
    EXPECT_LT((difference(m, q, q1) - v).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((difference(m, q, q) ).cwiseAbs().maxCoeff(), 1e-15);
    for (int k : {3, 7, 12}) EXPECT_NEAR(q1.segment<4>(k).norm(), 1.0, 2e-16 * 4);
    // integrate(q0, difference(q0, q1), 1) is q1 (the same rotations, quaternions up to sign).
    const Eigen::VectorXd q2 = random_configuration(m, rng);
    const Eigen::VectorXd back = integrate(m, q, difference(m, q, q2), 1.0);
    EXPECT_LT((normalize(m, back) - normalize(m, q2)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(FloatingBase, JacobiansOfIntegrateAndDifferenceAreTheirDerivatives) {
  // Central differences in the tangent spaces, every joint kind: integrate(q (+) dq, v + dv, dt)
  // against integrate(q, v, dt) (+) (J_q dq + J_v dv), difference(q0 (+) d0, q1 (+) d1) against
  // difference(q0, q1) + J_q0 d0 + J_q1 d1.
  const Model m = floating_tree();
  const int n = m.nv();
  std::mt19937_64 rng(17);
  Eigen::MatrixXd J_q(n, n), J_v(n, n), J_q0(n, n), J_q1(n, n);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng, 2.0);
    const Eigen::VectorXd q1 = integrate(m, q, random_velocity(m, rng, 1.0), 1.0);
    const double dt = 0.7;
    integrate_jacobians(m, q, v, dt, J_q, J_v);
    difference_jacobians(m, q, q1, J_q0, J_q1);
    const Eigen::VectorXd end = integrate(m, q, v, dt), u = difference(m, q, q1);
    double gap = 0.0;
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k) * h;
      auto central = [&](auto f) { return Eigen::VectorXd((f(e) - f(-e)) / (2.0 * h)); };
      const Eigen::VectorXd dq = central([&](const Eigen::VectorXd& d) {
        return difference(m, end, integrate(m, integrate(m, q, d, 1.0), v, dt));
      });
      const Eigen::VectorXd dv = central([&](const Eigen::VectorXd& d) {
        return difference(m, end, integrate(m, q, v + d, dt));
      });
      const Eigen::VectorXd d0 = central([&](const Eigen::VectorXd& d) {
        return Eigen::VectorXd(difference(m, integrate(m, q, d, 1.0), q1) - u);
      });
      const Eigen::VectorXd d1 = central([&](const Eigen::VectorXd& d) {
        return Eigen::VectorXd(difference(m, q, integrate(m, q1, d, 1.0)) - u);
      });
      gap = std::max({gap, (dq - J_q.col(k)).cwiseAbs().maxCoeff(), (dv - J_v.col(k)).cwiseAbs().maxCoeff(),
                      (d0 - J_q0.col(k)).cwiseAbs().maxCoeff(), (d1 - J_q1.col(k)).cwiseAbs().maxCoeff()});
    }
    EXPECT_LT(gap, 1e-7) << "trial " << trial;
  }
  // The single-coordinate blocks and the sizes.
  const JointModel& elbow = m.joint_model(m.joint_index("elbow_l"));
  EXPECT_EQ(J_q1(elbow.idx_v(), elbow.idx_v()), 1.0);
  EXPECT_EQ(J_q0(elbow.idx_v(), elbow.idx_v()), -1.0);
  Eigen::MatrixXd wrong(n, n + 1);
  EXPECT_THROW(integrate_jacobians(m, neutral_configuration(m), Eigen::VectorXd::Zero(n), 1.0, wrong, J_v),
               DimensionError);
  EXPECT_THROW(difference_jacobians(m, neutral_configuration(m), neutral_configuration(m), J_q0, wrong),
               DimensionError);
}

TEST(FloatingBase, IntegrateMovesAlongTheBodyTwist) {
  // A floating body turning at w and moving at u in its own axes: after dt its position moved
  // by R (exp of the twist's translation part), the rotation is R exp(w dt).
  const Model m = floating_tree();
  std::mt19937_64 rng(6);
  const Eigen::VectorXd q = random_configuration(m, rng);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  v.segment<3>(3) << 0.3, -0.2, 0.5;  // linear only: a straight line along R u
  const double dt = 0.7;
  const Eigen::VectorXd q1 = integrate(m, q, v, dt);
  const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
  EXPECT_LT((q1.head<3>() - (q.head<3>() + r.toRotationMatrix() * v.segment<3>(3) * dt)).norm(), 1e-15);
  EXPECT_LT((q1.segment<4>(3) - q.segment<4>(3)).norm(), 1e-15);
  // A spherical joint turning about its body z axis.
  v.setZero();
  v[8] = 0.9;
  const Eigen::VectorXd q2 = integrate(m, q, v, dt);
  const Eigen::Quaterniond s(q[10], q[7], q[8], q[9]);
  const Eigen::Quaterniond expected = s * Eigen::Quaterniond(Eigen::AngleAxisd(0.9 * dt, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(std::min((q2.segment<4>(7) - expected.coeffs()).norm(), (q2.segment<4>(7) + expected.coeffs()).norm()), 1e-15);
}

TEST(FloatingBase, DifferenceTakesTheShortRotationAndIgnoresTheQuaternionSign) {
  const Model m = floating_tree();
  std::mt19937_64 rng(7);
  const Eigen::VectorXd q = random_configuration(m, rng);
  Eigen::VectorXd flipped = q;
  flipped.segment<4>(3) *= -1.0;
  flipped.segment<4>(7) *= -1.0;
  EXPECT_LT(difference(m, q, flipped).cwiseAbs().maxCoeff(), 1e-15);
  // A turn by pi - 1e-9 about x, and one just past pi, which is the shorter turn the other way.
  for (const double angle : {M_PI - 1e-9, M_PI + 1e-6}) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
    v[6] = angle;
    const Eigen::VectorXd d = difference(m, q, integrate(m, q, v, 1.0));
    const double expected = angle <= M_PI ? angle : angle - 2.0 * M_PI;
    EXPECT_NEAR(d[6], expected, 1e-8) << angle;
    EXPECT_LT(d.segment<2>(7).norm(), 1e-8);
  }
}

TEST(FloatingBase, NormalizeAndNonUnitQuaternions) {
  const Model m = floating_tree();
  Workspace ws(m);
  Eigen::VectorXd q = neutral_configuration(m);
  q.segment<4>(7) << 0.0, 0.0, 0.6, -0.8;  // unit, w < 0
  q.segment<4>(3) *= 1.0 + 1e-7;            // within the tolerance: used normalised
  const Eigen::VectorXd n = normalize(m, q);
  EXPECT_LT((n.segment<4>(7) - Eigen::Vector4d(0.0, 0.0, -0.6, 0.8)).norm(), 4e-16);
  EXPECT_NEAR(n.segment<4>(3).norm(), 1.0, 1e-16);
  EXPECT_NO_THROW(mass_matrix(m, ws, q));
  q.segment<4>(3) *= 1.001;
  try {
    mass_matrix(m, ws, q);
    ADD_FAILURE() << "a quaternion of norm 1.001 was accepted";
  } catch (const InvalidArgumentError& e) {
    EXPECT_THAT(e.what(), HasSubstr("floating joint 'root' (q[3..6]) has norm 1.001"));
  }
  EXPECT_THROW(integrate(m, q, Eigen::VectorXd::Zero(m.nv()), 0.1), InvalidArgumentError);
  EXPECT_NO_THROW(mass_matrix(m, ws, normalize(m, q)));
  q.segment<4>(7).setZero();
  EXPECT_THROW(normalize(m, q), InvalidArgumentError);
  // nq and nv are not interchangeable.
  EXPECT_THROW(inverse_dynamics(m, ws, Eigen::VectorXd::Zero(m.nv()), Eigen::VectorXd::Zero(m.nv()),
                                Eigen::VectorXd::Zero(m.nv())),
               DimensionError);
  EXPECT_THROW(integrate(m, neutral_configuration(m), Eigen::VectorXd::Zero(m.nq()), 0.1), DimensionError);
}

TEST(FloatingBase, DynamicsIdentities) {
  for (const Model& m : {floating_tree(), floating_tree(JointType::Revolute)}) {
  Workspace ws(m);
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    const Eigen::VectorXd v = random_velocity(m, rng), qdd = random_velocity(m, rng, 3.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv());
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15 * M.cwiseAbs().maxCoeff());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
    const Eigen::VectorXd bias = inverse_dynamics(m, ws, q, v, zero);
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, v, qdd);
    EXPECT_LT((M * qdd + bias - tau).cwiseAbs().maxCoeff(), 1e-12 * tau.cwiseAbs().maxCoeff());
    const Eigen::VectorXd g = gravity_torques(m, ws, q);
    EXPECT_LT((coriolis_times_velocity(m, ws, q, v) + g - bias).cwiseAbs().maxCoeff(), 1e-13 * bias.cwiseAbs().maxCoeff());
    EXPECT_LT((inverse_dynamics(m, ws, q, zero, zero) - g).cwiseAbs().maxCoeff(), 1e-15 * g.cwiseAbs().maxCoeff());
    EXPECT_LT((forward_dynamics(m, ws, q, v, tau) - qdd).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_NEAR(kinetic_energy(m, ws, q, v), 0.5 * v.dot(M * v), 1e-13 * v.dot(M * v));
  }
  }
}

TEST(FloatingBase, EnergyIsConservedWithoutTorques) {
  // d(T + V)/dt = qd^T tau = 0 at tau = 0, by central differences along the motion: the state
  // h before and after is q exp(+-h (v +- h qdd / 2)), v +- h qdd (exact to h^3 on the group).
  const Model m = floating_tree();
  Workspace ws(m);
  std::mt19937_64 rng(9);
  const double h = 1e-4;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
    const Eigen::VectorXd qdd = forward_dynamics(m, ws, q, v, Eigen::VectorXd::Zero(m.nv()));
    auto energy = [&](double t) {
      const Eigen::VectorXd qt = integrate(m, q, v + 0.5 * t * qdd, t);
      const Eigen::VectorXd vt = v + t * qdd;
      return kinetic_energy(m, ws, qt, vt) + potential_energy(m, ws, qt);
    };
    const double power = (energy(h) - energy(-h)) / (2.0 * h);
    EXPECT_LT(std::abs(power), 1e-6 * (1.0 + kinetic_energy(m, ws, q, v))) << trial;
  }
}

TEST(FloatingBase, AtRestTheFloatingModelIsTheFixedOneOfTheSameFile) {
  // The bundled LWR loaded with a floating root: with the base at the identity and at rest, the
  // arm's rows of M, of the torques and of gravity are the fixed-base model's (computed by the
  // fast passes), and the arm's accelerations under the fixed model's torques with the base
  // held are the fixed model's.
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  const Model fixed = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const Model free = io::load_urdf(model_path("kuka_lwr4.urdf"), floating);
  ASSERT_EQ(free.nv(), fixed.nv() + 6);
  ASSERT_EQ(free.num_bodies(), fixed.num_bodies() + 1);
  EXPECT_EQ(free.base_name(), "world");
  EXPECT_EQ(free.body(0).name, fixed.base_name());
  EXPECT_EQ(free.body(0).joint_name, "root_joint");
  EXPECT_EQ(free.body(0).joint_type, JointType::Floating);
  Workspace wf(fixed), ws(free);
  std::mt19937_64 rng(10);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(fixed, rng), v = random_velocity(fixed, rng);
    const Eigen::VectorXd qdd = random_velocity(fixed, rng, 2.0);
    Eigen::VectorXd qf = neutral_configuration(free), vf = Eigen::VectorXd::Zero(free.nv());
    Eigen::VectorXd qddf = vf;
    qf.tail(fixed.nq()) = q, vf.tail(fixed.nv()) = v, qddf.tail(fixed.nv()) = qdd;
    const int n = fixed.nv();
    const double scale = mass_matrix(fixed, wf, q).cwiseAbs().maxCoeff();
    EXPECT_LT((mass_matrix(free, ws, qf).bottomRightCorner(n, n) - mass_matrix(fixed, wf, q)).cwiseAbs().maxCoeff(), 1e-14 * scale);
    const Eigen::VectorXd tau = inverse_dynamics(fixed, wf, q, v, qdd);
    EXPECT_LT((inverse_dynamics(free, ws, qf, vf, qddf).tail(n) - tau).cwiseAbs().maxCoeff(), 1e-13 * tau.cwiseAbs().maxCoeff());
    EXPECT_LT((gravity_torques(free, ws, qf).tail(n) - gravity_torques(fixed, wf, q)).cwiseAbs().maxCoeff(), 1e-13 * tau.cwiseAbs().maxCoeff());
    EXPECT_NEAR(kinetic_energy(free, ws, qf, vf), kinetic_energy(fixed, wf, q, v), 1e-14 * (1 + kinetic_energy(fixed, wf, q, v)));
    // The root link's weight is part of the floating model's energy.
    const double root = -free.gravity().dot(free.body_parameters(0).segment<3>(1));
    EXPECT_NEAR(potential_energy(free, ws, qf), potential_energy(fixed, wf, q) + root, 1e-12 * std::abs(potential_energy(fixed, wf, q)));
    for (int b = 0; b < fixed.num_bodies(); ++b)
      EXPECT_LT((forward_kinematics(free, ws, qf)[b + 1].translation - forward_kinematics(fixed, wf, q)[b].translation).norm(), 1e-15);
  }
}

TEST(FloatingBase, UrdfFloatingJointsLoad) {
  const std::string urdf = R"(<robot name="r">
    <link name="a"/>
    <link name="b"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.2" izz="0.3" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/><origin xyz="0 0 1"/></joint>
  </robot>)";
  const Model m = io::load_urdf_string(urdf);
  EXPECT_EQ(m.body(0).joint_type, JointType::Floating);
  EXPECT_EQ(m.nq(), 7);
  EXPECT_EQ(m.nv(), 6);
  // A free body: M is its spatial inertia, and gravity is its weight in body coordinates.
  Workspace ws(m);
  const Eigen::VectorXd q = neutral_configuration(m);
  EXPECT_LT((mass_matrix(m, ws, q) - spatial_inertia_matrix(m.body_parameters(0))).cwiseAbs().maxCoeff(), 1e-16);
  EXPECT_LT((gravity_torques(m, ws, q) - (Eigen::VectorXd(6) << 0, 0, 0, 0, 0, 2 * 9.81).finished()).norm(), 1e-14);
  EXPECT_EQ(frame_pose(m, ws, q, m.frame_index("b")).translation, Eigen::Vector3d(0, 0, 1));
  // One free body: M = I is constant, so C is skew; Newton-Euler in body coordinates gives
  // C(v) v = v x* I v; and C(v) = I (v x) + B(I, v) has C(v) w - C(w) v = I (v x w).
  std::mt19937_64 rng(3);
  const Eigen::VectorXd qr = random_configuration(m, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(6), w = Eigen::VectorXd::Random(6);
  const Eigen::Matrix<double, 6, 6> I = spatial_inertia_matrix(m.body_parameters(0));
  const Motion mv = Motion::from_vector(v), mw = Motion::from_vector(w);
  const Eigen::MatrixXd Cv = coriolis_matrix(m, ws, qr, v), Cw = coriolis_matrix(m, ws, qr, w);
  EXPECT_LT((Cv * v - cross(mv, Force::from_vector(I * v)).vector()).norm(), 1e-14);
  EXPECT_LT((Cv + Cv.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((Cv * w - Cw * v - I * cross(mv, mw).vector()).norm(), 1e-14);
}

/// The matrix function f along the motion q(t) = q exp(t v) (velocity coordinates constant):
/// d/dt f by central differences.
template <class F>
Eigen::MatrixXd rate_along(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v, F f) {
  const double h = 1e-6;
  return (f(integrate(m, q, v, h)) - f(integrate(m, q, v, -h))) / (2.0 * h);
}

TEST(FloatingBase, JacobiansMapVelocitiesAndTheirRateIsTheTimeDerivative) {
  const Model m = floating_tree();
  Workspace ws(m);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
    for (const int frame : {m.frame_index("lower_l"), m.frame_index("shin"), m.frame_index("torso")})
      for (const ReferenceFrame reference : {ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned}) {
        const Eigen::MatrixXd J = frame_jacobian(m, ws, q, frame, reference);
        const Motion expected = frame_velocity(m, ws, q, v, frame, reference);
        EXPECT_LT((J * v - expected.vector()).norm(), 1e-14 * (1.0 + expected.vector().norm()));
        const Eigen::MatrixXd Jdot = frame_jacobian_time_derivative(m, ws, q, v, frame, reference);
        const Eigen::MatrixXd rate = rate_along(m, q, v, [&](const Eigen::VectorXd& x) {
          return Eigen::MatrixXd(frame_jacobian(m, ws, x, frame, reference));
        });
        EXPECT_LT((Jdot - rate).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + Jdot.cwiseAbs().maxCoeff()));
      }
    // The world-aligned linear rows at the frame origin are the derivative of its position.
    const int frame = m.frame_index("lower_r");
    const Eigen::MatrixXd J = frame_jacobian(m, ws, q, frame, ReferenceFrame::LocalWorldAligned);
    const Eigen::MatrixXd rate = rate_along(m, q, v, [&](const Eigen::VectorXd& x) {
      return Eigen::MatrixXd(frame_pose(m, ws, x, frame).translation);
    });
    EXPECT_LT((J.bottomRows<3>() * v - rate).norm(), 1e-8);
  }
}

TEST(FloatingBase, ChristoffelCoriolisMatrixAndSlotineLiTorques) {
  const Model m = floating_tree();
  Workspace ws(m);
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
    const Eigen::VectorXd v_r = random_velocity(m, rng), a_r = random_velocity(m, rng, 2.0);
    const Eigen::MatrixXd C = coriolis_matrix(m, ws, q, v);
    const Eigen::VectorXd Cv = coriolis_times_velocity(m, ws, q, v);
    EXPECT_LT((C * v - Cv).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Cv.cwiseAbs().maxCoeff()));
    // Mdot = C + C^T (the Christoffel C), Mdot by central differences along the motion.
    const Eigen::MatrixXd Mdot = rate_along(m, q, v, [&](const Eigen::VectorXd& x) {
      return Eigen::MatrixXd(mass_matrix(m, ws, x));
    });
    EXPECT_LT((Mdot - C - C.transpose()).cwiseAbs().maxCoeff(), 1e-7 * (1.0 + Mdot.cwiseAbs().maxCoeff()));
    // Unlike a fixed-base robot's, it is not symmetric in its velocity arguments: the velocity
    // coordinates of a spherical or floating joint are not derivatives of coordinates (for one
    // free body, C(v) w - C(w) v = I (v x w)).
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    const Eigen::VectorXd g = gravity_torques(m, ws, q);
    const Eigen::VectorXd sl = slotine_li_torques(m, ws, q, v, v_r, a_r);
    EXPECT_LT((sl - (M * a_r + C * v_r + g)).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + sl.cwiseAbs().maxCoeff()));
    const Eigen::VectorXd id = inverse_dynamics(m, ws, q, v, a_r);
    EXPECT_LT((slotine_li_torques(m, ws, q, v, v, a_r) - id).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + id.cwiseAbs().maxCoeff()));
    // C^T qd by its own pass (the rates v_j x S_j against the subtrees' momenta).
    const Eigen::VectorXd Ctv = coriolis_transpose_times_velocity(m, ws, q, v);
    EXPECT_LT((Ctv - C.transpose() * v).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Ctv.cwiseAbs().maxCoeff()));
  }
}

TEST(FloatingBase, MomentumFormOfTheFilteredRegressor) {
  // The filtered regressor's three parts, Y1 theta = M qd, Yg theta = g and Y3 theta = C^T qd,
  // on trees with and without spherical joints and on a long chain, and the filter on them, over
  // every column and over the base parameters' (the filter's three ways of running).
  // A serial chain of 18 coordinates on a floating root runs the filter row range by row range.
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  RandomRobotOptions chain;
  chain.moving_joints = 12;
  chain.trees = false;
  std::vector<Model> models{floating_tree(JointType::Spherical), floating_tree(JointType::Revolute),
                            io::load_urdf_string(make_random_robot(77, chain).urdf, "chain.urdf", floating)};
  ASSERT_TRUE(models.back().is_chain());
  ASSERT_GT(models.back().nv(), 16);
  for (const Model& m : models) {
    SCOPED_TRACE(m.name() + ", nv " + std::to_string(m.nv()));
    Workspace ws(m);
    std::mt19937_64 rng(16);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
      const int p = m.num_parameters();
      Eigen::MatrixXd Y1 = Eigen::MatrixXd::Zero(m.nv(), p), Yg = Y1, Y3 = Y1;
      detail::multi_dof_momentum_and_gravity_regressors(m, ws.scratch(), q.data(), v.data(), Y1, Yg, Y3, nullptr);
      const Eigen::VectorXd& theta = m.parameters();
      const Eigen::VectorXd Mv = mass_matrix(m, ws, q) * v, g = gravity_torques(m, ws, q);
      const Eigen::VectorXd Ctv = coriolis_matrix(m, ws, q, v).transpose() * v;
      EXPECT_LT((Y1 * theta - Mv).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Mv.cwiseAbs().maxCoeff()));
      EXPECT_LT((Yg * theta - g).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + g.cwiseAbs().maxCoeff()));
      EXPECT_LT((Y3 * theta - Ctv).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Ctv.cwiseAbs().maxCoeff()));
    }
    // The filter, along any motion: W theta is the filtered backward-difference torque
    // (M_k qd_k - M_k-1 qd_k-1) / dt + g_k - C_k^T qd_k, exactly (the momentum form needs
    // Mdot = C + C^T, which holds with these velocity coordinates).
    const ParameterLayout layout = ParameterLayout::inertial(m);
    const BaseParameters base = compute_base_parameters(m, layout);
    const Eigen::VectorXd theta_b = base.project(layout.parameters(m));
    const double dt = 1e-3;
    FilteredRegressor filter(m, layout, 5.0, dt), reduced(m, layout, base, 5.0, dt);
    Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng, 0.5);
    Eigen::VectorXd tau_f = Eigen::VectorXd::Zero(m.nv()), Mv_previous;
    double gap = 0.0;
    for (int k = 0; k < 200; ++k) {
      const Eigen::MatrixXd& W = filter.update(q, v);
      const Eigen::VectorXd Mv = mass_matrix(m, ws, q) * v;
      if (k > 0) {
        const Eigen::VectorXd tau = (Mv - Mv_previous) / dt + gravity_torques(m, ws, q) -
                                    coriolis_transpose_times_velocity(m, ws, q, v);
        tau_f = filter.pole() * tau_f + (1.0 - filter.pole()) * tau;
      }
      Mv_previous = Mv;
      gap = std::max(gap, relative_error(W * m.parameters(), tau_f));
      gap = std::max(gap, relative_error(reduced.update(q, v) * theta_b, tau_f));
      const Eigen::VectorXd a = random_velocity(m, rng, 3.0);
      q = integrate(m, q, v, dt);
      v += dt * a;
    }
    EXPECT_LT(gap, 1e-10);
    std::printf("[ %s, nv %d ] filtered regressor: W theta against the filtered torque %.1e\n",
                m.name().c_str(), m.nv(), gap);
  }
}

TEST(FloatingBase, RegressorsGiveTheTorquesAndTheirProducts) {
  // Both paths: spherical shoulders (textbook passes) and hinged ones (the subtree's).
  for (const JointType shoulder : {JointType::Spherical, JointType::Revolute}) {
    SCOPED_TRACE(to_string(shoulder));
    const Model m = floating_tree(shoulder);
    const ParameterLayout layout = ParameterLayout::inertial(m);
    Workspace ws(m, layout);
    std::mt19937_64 rng(13);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
      const Eigen::VectorXd v_r = random_velocity(m, rng), a_r = random_velocity(m, rng, 2.0);
      const Eigen::VectorXd u = random_velocity(m, rng);
      Eigen::VectorXd theta = m.parameters();
      for (Eigen::Index k = 0; k < theta.size(); ++k) theta[k] += 0.1 * normal(rng);  // any theta
      const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, v, a_r);
      const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, v, a_r, theta);
      const double scale = 1.0 + tau.cwiseAbs().maxCoeff();
      EXPECT_LT((Y * theta - tau).cwiseAbs().maxCoeff(), 1e-13 * scale);
      EXPECT_LT((inverse_dynamics_regressor_times(m, ws, layout, q, v, a_r, theta) - tau).cwiseAbs().maxCoeff(), 1e-13 * scale);
      EXPECT_LT((inverse_dynamics_regressor_transpose_times(m, ws, layout, q, v, a_r, u) - Y.transpose() * u).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Y.cwiseAbs().maxCoeff()));
      const Eigen::MatrixXd Ysl = slotine_li_regressor(m, ws, layout, q, v, v_r, a_r);
      const Eigen::VectorXd sl = slotine_li_torques(m, ws, q, v, v_r, a_r, theta);
      EXPECT_LT((Ysl * theta - sl).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + sl.cwiseAbs().maxCoeff()));
      EXPECT_LT((slotine_li_regressor_transpose_times(m, ws, layout, q, v, v_r, a_r, u) - Ysl.transpose() * u).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + Ysl.cwiseAbs().maxCoeff()));
      EXPECT_LT((slotine_li_regressor(m, ws, layout, q, v, v, a_r) - Y).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + Y.cwiseAbs().maxCoeff()));
    }
  }
}

TEST(FloatingBase, BaseParametersIncludeTheRootBody) {
  // On a fixed base the first link's mass, first moments and most of its inertia do not enter
  // the dynamics; floating, every parameter of the root body moves the robot.
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  const Model fixed = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const Model free = io::load_urdf(model_path("kuka_lwr4.urdf"), floating);
  const BaseParameters b_fixed = compute_base_parameters(fixed, ParameterLayout::inertial(fixed));
  const ParameterLayout layout = ParameterLayout::inertial(free);
  const BaseParameters b_free = compute_base_parameters(free, layout);
  std::printf("[ base parameters ] LWR fixed %d, floating %d\n", b_fixed.size(), b_free.size());
  EXPECT_GT(b_free.size(), b_fixed.size());
  // Each of the root body's 10 parameters enters some base parameter; those about axes no joint
  // shares with it are identifiable alone (its m, mcz, Ixx, Iyy regroup with the first link's
  // along the first joint's axis, z).
  for (int k = 0; k < 10; ++k)
    EXPECT_GT(b_free.regrouping_matrix().col(k).cwiseAbs().maxCoeff(), 0.5) << layout.names()[k];
  for (const char* name : {"mcx", "mcy", "Ixy", "Ixz", "Iyz", "Izz"})
    EXPECT_TRUE(b_free.identifiable_alone(layout.column(free.body(0).name + "." + name))) << name;
}

/// Central differences of the torques along each velocity coordinate: q (+) (+-h e_k) by
/// integrate() for d / dq (the tangent direction the derivatives are defined along), qd +- h e_k.
struct TangentDifferences {
  Eigen::MatrixXd dq, dqd;
};

TangentDifferences tangent_differences(const Model& m, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                       double h) {
  Workspace ws(m);
  const int n = m.nv();
  TangentDifferences d{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n)};
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, k);
    const Eigen::VectorXd plus = inverse_dynamics(m, ws, integrate(m, q, e, 1.0), qd, qdd);
    const Eigen::VectorXd minus = inverse_dynamics(m, ws, integrate(m, q, -e, 1.0), qd, qdd);
    d.dq.col(k) = (plus - minus) / (2 * h);
    const Eigen::VectorXd faster = inverse_dynamics(m, ws, q, qd + e, qdd);
    const Eigen::VectorXd slower = inverse_dynamics(m, ws, q, qd - e, qdd);
    d.dqd.col(k) = (faster - slower) / (2 * h);
  }
  return d;
}

TEST(FloatingBase, InverseDynamicsDerivativesAreTheTangentDerivatives) {
  // Every joint kind with spherical shoulders and a ball leaf, and the floating root as the only
  // multi-coordinate joint; gravity on, so that the root's own column sees it.
  for (const Model& m : {floating_tree(JointType::Spherical, true), floating_tree(JointType::Revolute)}) {
    Workspace ws(m);
    std::mt19937_64 rng(61);
    const int n = m.nv();
    Eigen::MatrixXd dq(n, n), dqd(n, n), dqdd(n, n);
    Eigen::VectorXd tau(n);
    const ParameterLayout inertial = ParameterLayout::inertial(m);
    double worst = 0;
    for (int t = 0; t < 3; ++t) {
      const Eigen::VectorXd q = ardl::random_configuration(m, rng);
      const Eigen::VectorXd qd = random_velocity(m, rng, 2.0), qdd = random_velocity(m, rng, 3.0);
      inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq, dqd);
      const TangentDifferences fd = tangent_differences(m, q, qd, qdd, 1e-6);
      const double eq = relative_error(dq, fd.dq), eqd = relative_error(dqd, fd.dqd);
      EXPECT_LT(eq, 1e-7) << m.nv() << " coordinates, state " << t;
      EXPECT_LT(eqd, 1e-7) << m.nv() << " coordinates, state " << t;
      worst = std::max({worst, eq, eqd});
      // The regressor product's form: the same derivatives, d / dqdd = M and tau = RNEA.
      Eigen::MatrixXd rq(n, n), rqd(n, n);
      regressor_times_derivatives(m, ws, inertial, q, qd, qdd, inertial.parameters(m), tau, rq, rqd, dqdd);
      EXPECT_LT(relative_error(rq, dq), 1e-14);
      EXPECT_LT(relative_error(rqd, dqd), 1e-14);
      EXPECT_LT(relative_error(dqdd, mass_matrix(m, ws, q)), 1e-13);
      EXPECT_LT(relative_error(tau, inverse_dynamics(m, ws, q, qd, qdd)), 1e-13);
    }
    std::printf("[ %d coordinates ] max relative error vs central differences: %.2e\n", m.nv(), worst);
  }
}

TEST(FloatingBase, DerivativesOfTheRootColumnsAtRestAreTheGravityWrenchTurning) {
  // A free body at rest under gravity: tau = I a_g, with a_g = (0, R^T (-g)) the base
  // acceleration in body coordinates. Turning the body to R exp(h e_k) turns a_g by exp(-h e_k),
  // so d tau / d(rotation k) = -I (e_k x a_g); moving it changes nothing.
  ModelBuilder b("free_body");
  b.add_link(LinkSpec{"world"});
  Eigen::Matrix3d I = Eigen::Vector3d(0.3, 0.2, 0.1).asDiagonal();
  b.add_link("body", 2.0, Eigen::Vector3d(0.1, -0.05, 0.2), I);
  JointSpec j;
  j.name = "free";
  j.type = JointType::Floating;
  j.parent = "world";
  j.child = "body";
  b.add_joint(j);
  const Model m = b.build();
  Workspace ws(m);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = ardl::random_configuration(m, rng), zero = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd dq(6, 6), dqd(6, 6);
  inverse_dynamics_derivatives(m, ws, q, zero, zero, dq, dqd);
  const Eigen::Matrix<double, 6, 6> I6 = spatial_inertia_matrix(m.body_parameters(0));
  const Eigen::Matrix3d R = frame_pose(m, ws, q, m.frame_index("body")).rotation;
  const Motion a_g{Eigen::Vector3d::Zero(), R.transpose() * -m.gravity()};  // base acceleration, body coordinates
  for (int k = 0; k < 3; ++k) {
    const Motion turn{Eigen::Vector3d::Unit(k), Eigen::Vector3d::Zero()};
    const Eigen::Matrix<double, 6, 1> expected = -I6 * cross(turn, a_g).vector();
    EXPECT_LT((dq.col(k) - expected).cwiseAbs().maxCoeff(), 1e-13) << "rotation " << k;
    EXPECT_LT(dq.col(3 + k).cwiseAbs().maxCoeff(), 1e-13) << "translation " << k;
  }
  EXPECT_LT(dqd.cwiseAbs().maxCoeff(), 1e-13);  // at rest
}

TEST(FloatingBase, MultiCoordinateDerivativePassEqualsTheFastPassOnSingleCoordinateJoints) {
  // The column-by-column pass reduces to the single-coordinate equations where every joint has
  // one coordinate: entry by entry against the fast pass, on the LWR and a random tree.
  for (const Model& m : {io::load_urdf(model_path("kuka_lwr4.urdf")), random_test_robot(77u, 9, true).model}) {
    Workspace ws(m);
    detail::Scratch multi(m.num_bodies(), true);
    std::mt19937 rng(3);
    const int n = m.nv();
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n), qdd = random_vector(rng, n);
    Eigen::MatrixXd dq(n, n), dqd(n, n), mq(n, n), mqd(n, n), M(n, n);
    Eigen::VectorXd tau(n);
    inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq, dqd);
    Eigen::Ref<Eigen::MatrixXd> Mref(M);
    detail::multi_dof_rnea_derivatives(m, multi, q.data(), qd.data(), qdd.data(), m.parameters().data(),
                                       mq, mqd, &Mref, tau.data());
    EXPECT_LT(relative_error(mq, dq), 1e-13) << m.name();
    EXPECT_LT(relative_error(mqd, dqd), 1e-13) << m.name();
    EXPECT_LT(relative_error(M, mass_matrix(m, ws, q)), 1e-13) << m.name();
    EXPECT_LT(relative_error(tau, inverse_dynamics(m, ws, q, qd, qdd)), 1e-13) << m.name();
  }
}

TEST(FloatingBase, SubtreeDerivativesOfAFloatingRootEqualTheTextbookPass) {
  // A floating root over single-coordinate joints runs the fast pass on the subtree with the root
  // as a moving base, and the root's rows and columns from the composites: entry by entry against
  // the column-by-column pass, with M and tau, on the LWR and random trees and chains of every
  // padding of the scratch (the chain branch writes eight rows at a time into the blocks).
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  std::vector<Model> models{io::load_urdf(model_path("kuka_lwr4.urdf"), floating)};
  for (const bool trees : {true, false})
    for (const int joints : {5, 8, 9, 16, 17}) {
      RandomRobotOptions o;
      o.moving_joints = joints;
      o.trees = trees;
      models.push_back(io::load_urdf_string(
          make_random_robot(500u + static_cast<unsigned>(joints) + (trees ? 0u : 50u), o).urdf, "random.urdf",
          floating));
    }
  for (const Model& m : models) {
    ASSERT_NE(m.floating_base_subtree(), nullptr);
    Workspace ws(m);
    detail::Scratch textbook(m.num_bodies(), true);
    std::mt19937_64 rng(21);
    const int n = m.nv();
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd q = random_configuration(m, rng), qd = random_velocity(m, rng, 1.5);
      const Eigen::VectorXd qdd = random_velocity(m, rng, 2.0);
      // NaN where nothing is written: every entry of the outputs must be.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      Eigen::MatrixXd dq = Eigen::MatrixXd::Constant(n, n, nan), dqd = dq, M = dq, tq(n, n), tqd(n, n), tM(n, n);
      Eigen::VectorXd tau = Eigen::VectorXd::Constant(n, nan), ttau(n);
      Eigen::Ref<Eigen::MatrixXd> Mref(M), tMref(tM);
      detail::rnea_derivatives(m, ws.scratch(), q, qd, qdd, m.parameters().data(), dq, dqd, &Mref, tau.data());
      detail::multi_dof_rnea_derivatives(m, textbook, q.data(), qd.data(), qdd.data(), m.parameters().data(),
                                         tq, tqd, &tMref, ttau.data());
      ASSERT_TRUE(dq.allFinite() && dqd.allFinite() && M.allFinite() && tau.allFinite()) << n;
      EXPECT_LT(relative_error(dq, tq), 1e-12) << m.name() << " " << n;
      EXPECT_LT(relative_error(dqd, tqd), 1e-12) << m.name() << " " << n;
      EXPECT_LT(relative_error(M, tM), 1e-12) << m.name() << " " << n;
      EXPECT_LT(relative_error(tau, ttau), 1e-12) << m.name() << " " << n;
      EXPECT_LT(relative_error(M, mass_matrix(m, ws, q)), 1e-12) << m.name();
      EXPECT_LT(relative_error(tau, inverse_dynamics(m, ws, q, qd, qdd)), 1e-12) << m.name();
    }
  }
}

TEST(FloatingBase, DerivativesRefuseNonUnitQuaternions) {
  const Model m = floating_tree();
  Workspace ws(m);
  Eigen::VectorXd q = neutral_configuration(m);
  q[m.joint_model(0).idx_q() + 6] = 1.1;  // the root's w
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  Eigen::MatrixXd dq(m.nv(), m.nv()), dqd(m.nv(), m.nv());
  EXPECT_THROW(inverse_dynamics_derivatives(m, ws, q, v, v, dq, dqd), InvalidArgumentError);
  Eigen::MatrixXd wrong(m.nq(), m.nq());
  EXPECT_THROW(inverse_dynamics_derivatives(m, ws, neutral_configuration(m), v, v, wrong, dqd), DimensionError);
}

/// Entry `place` of every coordinate's group of joint columns in theta (the documented order:
/// after the 10 nb inertial columns, per_joint() entries per velocity coordinate).
Eigen::VectorXd joint_group(const ParameterLayout& layout, const Eigen::VectorXd& theta, int place) {
  const int per = layout.per_joint(), n = layout.nv();
  return theta.segment(layout.num_inertial(), per * n).reshaped(per, n).row(place).transpose();
}

TEST(FloatingBase, JointColumnsArePerVelocityCoordinate) {
  // Friction, offset and armature columns on every coordinate: three on a spherical joint, six on
  // the floating root, one on a hinge. Y theta is the rigid-body torque plus the joint terms on
  // each coordinate, in the regressors, their O(n) products, the derivatives and the filter.
  for (const JointType shoulder : {JointType::Spherical, JointType::Revolute}) {
    SCOPED_TRACE(to_string(shoulder));
    const Model m = floating_tree(shoulder);
    JointParameterOptions o;
    o.viscous = o.coulomb = o.offset = o.armature = true;
    o.coulomb_width = 0.3;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
    const int n = m.nv(), ni = layout.num_inertial();
    ASSERT_EQ(layout.size(), ni + 4 * n);
    EXPECT_EQ(layout.names()[ni], "root.Fv_wx");
    EXPECT_EQ(layout.names()[ni + 4 * 5 + 3], "root.Ia_vz");
    EXPECT_EQ(layout.column("elbow_l.Fc"), layout.joint_column(m.joint_model(m.joint_index("elbow_l")).idx_v(), "Fc"));
    if (shoulder == JointType::Spherical) {
      const int v = m.joint_model(m.joint_index("shoulder_r")).idx_v();
      EXPECT_EQ(layout.column("shoulder_r.Fo_y"), layout.joint_column(v + 1, "Fo"));
    }
    Workspace ws(m, layout);
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(0.1, 1.0);
    Eigen::VectorXd theta = layout.parameters(m);
    for (int c = ni; c < layout.size(); ++c) theta[c] = u(rng);
    const Eigen::VectorXd Fv = joint_group(layout, theta, 0), Fc = joint_group(layout, theta, 1);
    const Eigen::VectorXd Fo = joint_group(layout, theta, 2), Ia = joint_group(layout, theta, 3);
    auto joint_terms = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& xdd) {
      return Eigen::VectorXd(Fv.cwiseProduct(x) + Fc.cwiseProduct((x / 0.3).array().tanh().matrix()) + Fo +
                             Ia.cwiseProduct(xdd));
    };
    const Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng);
    const Eigen::VectorXd v_r = random_velocity(m, rng), a_r = random_velocity(m, rng, 2.0), s = random_velocity(m, rng);
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, v, a_r, theta.head(ni)) + joint_terms(v, a_r);
    const double scale = 1.0 + tau.cwiseAbs().maxCoeff();
    const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, v, a_r);
    EXPECT_LT((Y * theta - tau).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_LT((inverse_dynamics_regressor_times(m, ws, layout, q, v, a_r, theta) - tau).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_LT((inverse_dynamics_regressor_transpose_times(m, ws, layout, q, v, a_r, s) - Y.transpose() * s).cwiseAbs().maxCoeff(),
              1e-13 * (1.0 + Y.cwiseAbs().maxCoeff()));
    const Eigen::VectorXd sl = slotine_li_torques(m, ws, q, v, v_r, a_r, theta.head(ni)) + joint_terms(v_r, a_r);
    const Eigen::MatrixXd Ysl = slotine_li_regressor(m, ws, layout, q, v, v_r, a_r);
    EXPECT_LT((Ysl * theta - sl).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + sl.cwiseAbs().maxCoeff()));
    EXPECT_LT((slotine_li_regressor_transpose_times(m, ws, layout, q, v, v_r, a_r, s) - Ysl.transpose() * s).cwiseAbs().maxCoeff(),
              1e-13 * (1.0 + Ysl.cwiseAbs().maxCoeff()));
    // The derivatives: the rigid-body ones plus the joint terms' diagonal (against central differences).
    Eigen::MatrixXd dq(n, n), dqd(n, n), dqdd(n, n);
    regressor_times_derivatives(m, ws, layout, q, v, a_r, theta, dq, dqd, dqdd);
    Eigen::MatrixXd fd_qd(n, n);
    for (int k = 0; k < n; ++k) {
      const Eigen::VectorXd e = 1e-6 * Eigen::VectorXd::Unit(n, k);
      const Eigen::VectorXd faster = inverse_dynamics_regressor_times(m, ws, layout, q, v + e, a_r, theta);
      fd_qd.col(k) = (faster - inverse_dynamics_regressor_times(m, ws, layout, q, v - e, a_r, theta)) / 2e-6;
    }
    EXPECT_LT(relative_error(dqd, fd_qd), 1e-7);
    Eigen::MatrixXd M_plus = mass_matrix(m, ws, q);
    M_plus.diagonal() += Ia;
    EXPECT_LT(relative_error(dqdd, M_plus), 1e-13);
    // layout.parameters(): each coordinate of a joint takes the joint's damping.
    ModelBuilder b("damped");
    b.add_link(LinkSpec{"world"});
    b.add_link("ball", 1.0, Eigen::Vector3d(0.0, 0.0, -0.2), Eigen::Matrix3d::Identity() * 0.01);
    JointSpec j;
    j.name = "ball_joint";
    j.type = JointType::Spherical;
    j.parent = "world";
    j.child = "ball";
    j.dynamics.damping = 0.7;
    b.add_joint(j);
    const Model damped = b.build();
    const ParameterLayout damped_layout = ParameterLayout::with_joint_parameters(damped, o);
    const Eigen::VectorXd damped_theta = damped_layout.parameters(damped);
    for (const char* axis : {"_x", "_y", "_z"})
      EXPECT_EQ(damped_theta[damped_layout.column(std::string("ball_joint.Fv") + axis)], 0.7);
  }
}

TEST(FloatingBase, FilteredRegressorWithJointColumnsOnAFloatingTree) {
  // W theta is the filtered torque of the rigid body plus the joint terms on every coordinate.
  const Model m = floating_tree(JointType::Spherical);
  JointParameterOptions o;
  o.viscous = o.offset = o.armature = true;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  const int n = m.nv(), ni = layout.num_inertial();
  Eigen::VectorXd theta = layout.parameters(m);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  for (int c = ni; c < layout.size(); ++c) theta[c] = u(rng);
  const Eigen::VectorXd Fv = joint_group(layout, theta, 0), Fo = joint_group(layout, theta, 1);
  const Eigen::VectorXd Ia = joint_group(layout, theta, 2);
  Workspace ws(m);
  const double dt = 1e-3;
  FilteredRegressor filter(m, layout, 5.0, dt);
  Eigen::VectorXd q = random_configuration(m, rng), v = random_velocity(m, rng, 0.5);
  Eigen::VectorXd tau_f = Eigen::VectorXd::Zero(n), p_previous;
  double gap = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::MatrixXd& W = filter.update(q, v);
    // The momentum with the armature, M qd + Ia qd, and its backward difference.
    const Eigen::VectorXd p = mass_matrix(m, ws, q) * v + Ia.cwiseProduct(v);
    if (k > 0) {
      const Eigen::VectorXd tau = (p - p_previous) / dt + gravity_torques(m, ws, q) -
                                  coriolis_transpose_times_velocity(m, ws, q, v) + Fv.cwiseProduct(v) + Fo;
      tau_f = filter.pole() * tau_f + (1.0 - filter.pole()) * tau;
    }
    p_previous = p;
    if (k > 0) gap = std::max(gap, relative_error(W * theta, tau_f));
    q = integrate(m, q, v, dt);
    v += dt * random_velocity(m, rng, 3.0);
  }
  EXPECT_LT(gap, 1e-10);
}

TEST(FloatingBase, FunctionsWithoutMultiCoordinateJointsSayWhich) {
  const Model m = floating_tree();
  Workspace ws(m);
  const Eigen::VectorXd q = neutral_configuration(m), v = Eigen::VectorXd::Zero(m.nv());
  const ParameterLayout inertial = ParameterLayout::inertial(m);
  const BaseParameters base = compute_base_parameters(m, inertial);
  try {
    control::regressor_correction(m, inertial, base);
    ADD_FAILURE() << "a regressor correction was made for a floating model";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("regressor_correction(): differentiates in x = [q; qd; qdd]"));
  }
  try {
    optimize_excitation(m, inertial, base);
    ADD_FAILURE() << "an excitation was optimised for a floating model";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("optimize_excitation()"));
    EXPECT_THAT(e.what(), HasSubstr("floating joint 'root'"));
  }
  try {
    control::SemiParametricController(m, inertial, base,
                                      control::TrackingGains::uniform(m.nv(), 1.0, 1.0), nullptr);
    ADD_FAILURE() << "semi-parametric control was set up for a floating model";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("SemiParametricController(): filters its samples' q"));
  }
}

}  // namespace
}  // namespace ardl::test
