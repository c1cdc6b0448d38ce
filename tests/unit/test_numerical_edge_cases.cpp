// Numerical edge cases: a singular configuration (the LWR IV stretched out), joints at rest for
// the Coulomb columns, (near-)zero masses, massless bodies between joints and the 203-DOF chain.
// What the library returns in each case is documented in docs/numerical_behaviour.md; the
// figures quoted there are printed by these tests.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

const Model& lwr() {
  static const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  return m;
}

/// cond_2(M) of a symmetric positive definite M.
double condition_number(const Eigen::MatrixXd& M) {
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
  return e.maxCoeff() / e.minCoeff();
}

/// max |FD(tau) - M^-1 (tau - h)| / max |qdd|, the articulated-body solution against a Cholesky
/// solve of the mass matrix, and the residual |ID(FD(tau)) - tau| / max |tau|.
struct ForwardDynamicsCheck {
  double against_cholesky, residual, condition;
};

ForwardDynamicsCheck check_forward_dynamics(const Model& m, const Eigen::VectorXd& theta,
                                            const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& tau) {
  Workspace ws(m);
  const Eigen::VectorXd qdd = forward_dynamics(m, ws, q, qd, tau, theta);
  const Eigen::MatrixXd M = mass_matrix(m, ws, q, theta);
  const Eigen::VectorXd h = inverse_dynamics(m, ws, q, qd, Eigen::VectorXd::Zero(m.nv()), theta);
  const Eigen::VectorXd qdd_llt = M.llt().solve(tau - h);
  const Eigen::VectorXd tau_back = inverse_dynamics(m, ws, q, qd, qdd, theta);
  return {(qdd - qdd_llt).cwiseAbs().maxCoeff() / qdd_llt.cwiseAbs().maxCoeff(),
          (tau_back - tau).cwiseAbs().maxCoeff() / tau.cwiseAbs().maxCoeff(), condition_number(M)};
}

// --- the LWR IV stretched out (q = 0): a kinematic singularity, not a dynamic one -------------

TEST(NumericalEdgeCases, StretchedLwrJacobianHasRankThreeAndDynamicsStayRegular) {
  const Model& m = lwr();
  Workspace ws(m);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq());
  const int ee = m.frame_index("lwr_link_7");
  const Eigen::MatrixXd J = frame_jacobian(m, ws, q, ee, ReferenceFrame::LocalWorldAligned);
  // Joints 1, 3, 5, 7 turn about one line through the flange: equal columns. Joints 2, 4, 6 turn
  // about parallel axes: [y; h x] for three heights h span two directions. Rank 1 + 2 = 3.
  EXPECT_LT((J.col(2) - J.col(0)).norm(), 1e-15);
  EXPECT_LT((J.col(4) - J.col(0)).norm(), 1e-15);
  EXPECT_LT((J.col(6) - J.col(0)).norm(), 1e-15);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  EXPECT_GT(sv[2], 1e-2 * sv[0]);
  EXPECT_LT(sv[3], 1e-15 * sv[0]) << sv.transpose();

  // The dynamics have no singularity there: M positive definite, forward and inverse dynamics
  // inverse to each other, Jdot equal to the derivative of J along qd.
  const Eigen::MatrixXd M = mass_matrix(m, ws, q);
  ASSERT_EQ(M.llt().info(), Eigen::Success);
  std::mt19937 rng(4);
  const Eigen::VectorXd qd = random_vector(rng, m.nv()), tau = random_vector(rng, m.nv(), 20.0);
  const ForwardDynamicsCheck fd = check_forward_dynamics(m, m.parameters(), q, qd, tau);
  std::printf("stretched LWR IV: cond(M) = %.3g, ABA vs Cholesky %.2g, ID(FD) residual %.2g\n",
              fd.condition, fd.against_cholesky, fd.residual);
  EXPECT_LT(fd.against_cholesky, 1e-11);
  EXPECT_LT(fd.residual, 1e-13);
  const double h = 1e-6;
  const Eigen::MatrixXd Jp = frame_jacobian(m, ws, q + h * qd, ee, ReferenceFrame::LocalWorldAligned);
  const Eigen::MatrixXd Jm = frame_jacobian(m, ws, q - h * qd, ee, ReferenceFrame::LocalWorldAligned);
  const Eigen::MatrixXd Jdot =
      frame_jacobian_time_derivative(m, ws, q, qd, ee, ReferenceFrame::LocalWorldAligned);
  EXPECT_LT(relative_error(Jdot, (Jp - Jm) / (2 * h)), 1e-8);

  // The regressor and the base parameters hold there too (sin = 0, cos = 1 exactly).
  const ParameterLayout layout = ParameterLayout::inertial(m);
  const BaseParameters base = compute_base_parameters(m, layout);
  Workspace wr(m, layout);
  const Eigen::VectorXd qdd = random_vector(rng, m.nv());
  const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, wr, layout, q, qd, qdd);
  const Eigen::VectorXd theta = layout.parameters(m);
  const Eigen::VectorXd tau_id = inverse_dynamics(m, ws, q, qd, qdd);
  EXPECT_LT(relative_error(Y * theta, tau_id), 1e-13);
  EXPECT_LT(relative_error(base.reduce(Y) * base.project(theta), tau_id), 1e-11);
}


// --- joints at rest: the Coulomb columns -------------------------------------------------------

TEST(NumericalEdgeCases, CoulombColumnsAreZeroAtRestOddAndSaturateWithoutOverflow) {
  const Model& m = lwr();
  JointParameterOptions o;
  o.viscous = o.coulomb = true;
  o.coulomb_widths = {0.01, 0.02, 1e-300, 0.01, 0.01, 0.01, 0.01};  // joint 3: a sign function
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  Workspace ws(m, layout);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = random_configuration(m, rng), qdd = random_vector(rng, m.nv());
  const auto coulomb = [&](const Eigen::VectorXd& qd) {
    const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
    Eigen::VectorXd c(m.nv());
    for (int j = 0; j < m.nv(); ++j) c[j] = Y(j, layout.joint_column(j, "Fc"));
    return c;
  };
  const int n = m.nv();
  // At rest every Coulomb entry is exactly 0 (tanh(0 / width)): a sample at rest carries no
  // information on Fc, whatever the width, and nothing divides by the velocity.
  EXPECT_EQ(coulomb(Eigen::VectorXd::Zero(n)), Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd qd = random_vector(rng, n);
  EXPECT_EQ(coulomb(-qd), -coulomb(qd));
  // Far above the width the entry is +-1 exactly; the width 1e-300 overflows qd / width to inf
  // for |qd| > 1e8 * 1e-300 and still gives +-1.
  const Eigen::VectorXd fast = 10.0 * Eigen::VectorXd::Ones(n);
  EXPECT_EQ(coulomb(fast), Eigen::VectorXd::Ones(n));
  Eigen::VectorXd tiny = Eigen::VectorXd::Zero(n);
  tiny[2] = 1e-200;
  EXPECT_EQ(coulomb(tiny)[2], 1.0);
  EXPECT_TRUE(coulomb(1e-320 * Eigen::VectorXd::Ones(n)).allFinite());

  // Data taken with every joint at rest (accelerating from standstill): the friction columns
  // are zero and least squares names them in its rank error instead of returning an arbitrary
  // Fv, Fc.
  const BaseParameters base = compute_base_parameters(m, layout);
  RegressionProblem problem;
  const int samples = 40;
  problem.W = Eigen::MatrixXd::Zero(samples * n, base.size());
  problem.T = Eigen::VectorXd::Zero(samples * n);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd qk = random_configuration(m, rng), qddk = random_vector(rng, n);
    problem.W.middleRows(k * n, n) =
        base.reduce(inverse_dynamics_regressor(m, ws, layout, qk, Eigen::VectorXd::Zero(n), qddk));
  }
  std::string friction_columns;
  int count = 0;
  for (int c = 0; c < base.size(); ++c)
    if (base.names()[c].find(".Fc") != std::string::npos || base.names()[c].find(".Fv") != std::string::npos) {
      friction_columns += (friction_columns.empty() ? "" : ", ") + std::to_string(c);
      ++count;
    }
  EXPECT_EQ(count, 2 * n);
  try {
    least_squares(problem);
    ADD_FAILURE() << "least_squares accepted data without any velocity";
  } catch (const InvalidArgumentError& e) {
    std::printf("data at rest: %s\n", e.what());
    EXPECT_THAT(e.what(), ::testing::HasSubstr("rank " + std::to_string(base.size() - 2 * n)));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("zero in every row: columns " + friction_columns));
  }
}

// --- (near-)zero masses -------------------------------------------------------------------------

/// The LWR IV's parameters with the wrist body's 10 scaled by `s` (mass, first moments, inertia).
Eigen::VectorXd with_light_wrist(double s) {
  Eigen::VectorXd theta = lwr().parameters();
  theta.segment<10>(60) *= s;
  return theta;
}

TEST(NumericalEdgeCases, NearZeroWristMassKeepsForwardDynamicsAccurateToItsConditioning) {
  const Model& m = lwr();
  std::mt19937 rng(6);
  for (const double s : {1e-3, 1e-6, 1e-9}) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          tau = random_vector(rng, m.nv(), 5.0);
    const ForwardDynamicsCheck fd = check_forward_dynamics(m, with_light_wrist(s), q, qd, tau);
    std::printf("wrist parameters x %.0e: cond(M) = %.3g, ABA vs Cholesky %.2g, ID(FD) residual %.2g\n",
                s, fd.condition, fd.against_cholesky, fd.residual);
    // The two solutions differ by what the conditioning allows; ABA's torque residual (its
    // backward error) stays at rounding level.
    EXPECT_LT(fd.against_cholesky, 100 * fd.condition * 1e-16);
    EXPECT_LT(fd.residual, 1e-12);
  }
}

TEST(NumericalEdgeCases, MasslessWristMakesForwardDynamicsRaiseNamingTheJoint) {
  const Model& m = lwr();
  Workspace ws(m);
  std::mt19937 rng(7);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        tau = random_vector(rng, m.nv());
  const Eigen::VectorXd theta = with_light_wrist(0.0);
  // M, bias forces and regressors are defined (M has a zero last row and column).
  const Eigen::MatrixXd M = mass_matrix(m, ws, q, theta);
  EXPECT_EQ(M.row(6).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(inverse_dynamics(m, ws, q, qd, tau, theta).allFinite());
  try {
    forward_dynamics(m, ws, q, qd, tau, theta);
    ADD_FAILURE() << "forward dynamics of a singular M returned";
  } catch (const PhysicalConsistencyError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'lwr_joint_7'"));
  }
}

TEST(NumericalEdgeCases, NegativeArticulatedInertiaIsReportedAsUnphysicalParameters) {
  const Model& m = lwr();
  Workspace ws(m);
  Eigen::VectorXd theta = m.parameters();
  theta.segment<6>(64) << -1.0, 0.0, -1.0, 0.0, 0.0, -1.0;  // link 7: I = -1 (Ixx .. Izz)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv());
  try {
    forward_dynamics(m, ws, zero, zero, zero, theta);
    ADD_FAILURE() << "forward dynamics accepted a negative inertia";
  } catch (const PhysicalConsistencyError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("joint 'lwr_joint_7' is "));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("negative (the inertial parameters are not physical)"));
  }
}

// --- massless bodies between joints --------------------------------------------------------------

/// base -> j1 (z) -> link1 -> j2 (x) -> massless "cross" -> j3 (axis3) -> link3: a universal
/// joint for axis3 = y, two coaxial joints turning the same body for axis3 = x.
Model two_axis_wrist(const Eigen::Vector3d& axis3) {
  ModelBuilder b("two_axis_wrist");
  b.add_link("base", 1.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity());
  b.add_link("link1", 2.0, {0.0, 0.0, 0.1}, Eigen::Vector3d(0.02, 0.02, 0.01).asDiagonal());
  LinkSpec cross;
  cross.name = "cross";  // no inertial: massless
  b.add_link(cross);
  b.add_link("link3", 1.5, {0.02, 0.01, 0.15}, Eigen::Vector3d(0.02, 0.03, 0.01).asDiagonal());
  JointSpec j;
  j.name = "j1";
  j.parent = "base";
  j.child = "link1";
  j.limits = {-3.0, 3.0, 2.0, 100.0};
  b.add_joint(j);
  j.name = "j2";
  j.parent = "link1";
  j.child = "cross";
  j.axis = Eigen::Vector3d::UnitX();
  j.origin.translation = {0.0, 0.0, 0.2};
  b.add_joint(j);
  j.name = "j3";
  j.parent = "cross";
  j.child = "link3";
  j.axis = axis3;
  j.origin.translation.setZero();
  b.add_joint(j);
  return b.build();
}

TEST(NumericalEdgeCases, MasslessBodyOfAUniversalJointLeavesTheDynamicsRegular) {
  const Model m = two_axis_wrist(Eigen::Vector3d::UnitY());
  ASSERT_EQ(m.nv(), 3);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, 3),
                          tau = random_vector(rng, 3);
    const ForwardDynamicsCheck fd = check_forward_dynamics(m, m.parameters(), q, qd, tau);
    EXPECT_LT(fd.against_cholesky, 1e-13);
    EXPECT_LT(fd.residual, 1e-14);
  }
}

TEST(NumericalEdgeCases, CoaxialJointsAroundAMasslessBodyMakeForwardDynamicsRaise) {
  // j2 and j3 turn link3 about the same line: M has two equal rows, singular in exact arithmetic;
  // rounding leaves an articulated inertia about j2 of either sign, around 1e-17 of its size.
  const Model m = two_axis_wrist(Eigen::Vector3d::UnitX());
  Workspace ws(m);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, 3),
                          tau = random_vector(rng, 3);
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    EXPECT_LT((M.row(1) - M.row(2)).norm(), 1e-15 * M.norm());
    try {
      const Eigen::VectorXd qdd = forward_dynamics(m, ws, q, qd, tau);
      ADD_FAILURE() << "forward dynamics returned " << qdd.transpose() << " for a singular M";
    } catch (const PhysicalConsistencyError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("M is singular to working precision along joint 'j2'"));
    }
  }
}

TEST(NumericalEdgeCases, NearlyCoaxialJointsStaySolvableToTheirConditioning) {
  // Tilted by 1e-4 rad the two axes span a plane again: M is regular (cond 1e8 to 1e9) and
  // forward dynamics returns the solution to that accuracy.
  const Model m = two_axis_wrist(Eigen::Vector3d(1.0, 1e-4, 0.0));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, 3),
                          tau = random_vector(rng, 3);
    const ForwardDynamicsCheck fd = check_forward_dynamics(m, m.parameters(), q, qd, tau);
    std::printf("axes 1e-4 rad apart: cond(M) = %.3g, ABA vs Cholesky %.2g, ID(FD) residual %.2g\n",
                fd.condition, fd.against_cholesky, fd.residual);
    EXPECT_GT(fd.condition, 1e6);
    // qdd is of size cond |tau|: ID(qdd) sums terms that large, so the torque residual is of
    // size cond eps too.
    EXPECT_LT(fd.against_cholesky, 100 * fd.condition * 1e-16);
    EXPECT_LT(fd.residual, 100 * fd.condition * 1e-16);
  }
}

// --- the 203-DOF chain ----------------------------------------------------------------------------

TEST(NumericalEdgeCases, LongChainMassMatrixConditioningAndForwardDynamicsAccuracy) {
  const Model m = io::load_urdf(chain_path(29));
  ASSERT_EQ(m.nv(), 203);
  std::mt19937 rng(10);
  double worst_condition = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          tau = random_vector(rng, m.nv(), 10.0);
    const ForwardDynamicsCheck fd = check_forward_dynamics(m, m.parameters(), q, qd, tau);
    std::printf("203-DOF chain: cond(M) = %.3g, ABA vs Cholesky %.2g, ID(FD) residual %.2g\n",
                fd.condition, fd.against_cholesky, fd.residual);
    worst_condition = std::max(worst_condition, fd.condition);
    EXPECT_LT(fd.against_cholesky, 100 * fd.condition * 1e-16);
    EXPECT_LT(fd.residual, 1e-11);
  }
  EXPECT_LT(worst_condition, 1e12);
}

}  // namespace
}  // namespace ardl::test
