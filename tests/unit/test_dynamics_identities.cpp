// Identities of the rigid-body algorithms on the bundled robots, a 3-arm chain and random trees
// with prismatic joints and rotated inertial frames.
#include <Eigen/Cholesky>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

class DynamicsIdentities : public ::testing::TestWithParam<int> {
 protected:
  static const std::vector<TestRobot>& robots() {
    static const std::vector<TestRobot> r = all_robots();
    return r;
  }
  const TestRobot& robot() const { return robots()[GetParam()]; }
};

TEST_P(DynamicsIdentities, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRneaColumns) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    EXPECT_LT(relative_error(M, M.transpose()), 1e-15);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    // Column k of M is RNEA(q, 0, e_k) - g.
    const Eigen::VectorXd g = gravity_torques(m, ws, q);
    Eigen::MatrixXd cols(m.nv(), m.nv());
    for (int k = 0; k < m.nv(); ++k)
      cols.col(k) = inverse_dynamics(m, ws, q, Eigen::VectorXd::Zero(m.nv()),
                                     Eigen::VectorXd::Unit(m.nv(), k)) - g;
    EXPECT_LT(relative_error(M, cols), 1e-12) << robot().label;
  }
}

TEST_P(DynamicsIdentities, InverseDynamicsEqualsMqddPlusCqdPlusG) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          qdd = random_vector(rng, m.nv());
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd);
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    const Eigen::MatrixXd C = coriolis_matrix(m, ws, q, qd);
    const Eigen::VectorXd g = gravity_torques(m, ws, q);
    EXPECT_LT(relative_error(M * qdd + C * qd + g, tau), 1e-12) << robot().label;
    const Eigen::VectorXd cqd = coriolis_times_velocity(m, ws, q, qd);
    EXPECT_LT(relative_error(C * qd, cqd), 1e-12);
    const Eigen::VectorXd ctqd = coriolis_transpose_times_velocity(m, ws, q, qd);
    EXPECT_LT(relative_error(C.transpose() * qd, ctqd), 1e-12);
  }
}

TEST_P(DynamicsIdentities, CoriolisMatrixIsChristoffelAndMdotMinus2CIsSkew) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv());
    const Eigen::MatrixXd C = coriolis_matrix(m, ws, q, qd);
    // Copies: each call returns a reference to the same workspace member.
    const Eigen::MatrixXd Mp = mass_matrix(m, ws, q + h * qd), Mm = mass_matrix(m, ws, q - h * qd);
    const Eigen::MatrixXd Mdot = (Mp - Mm) / (2 * h);
    EXPECT_LT(relative_error(C + C.transpose(), Mdot), 1e-7) << robot().label;
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd x = random_vector(rng, m.nv());
      const double scale = std::max(1.0, Mdot.norm() * x.squaredNorm());
      EXPECT_LT(std::abs(x.dot((Mdot - 2 * C) * x)) / scale, 1e-7);
    }
    // Symmetry in the velocity arguments holds only for the Christoffel choice.
    const Eigen::VectorXd u = random_vector(rng, m.nv()), w = random_vector(rng, m.nv());
    const Eigen::VectorXd Cu_w = coriolis_matrix(m, ws, q, u) * w;
    const Eigen::VectorXd Cw_u = coriolis_matrix(m, ws, q, w) * u;
    EXPECT_LT(relative_error(Cu_w, Cw_u), 1e-12) << robot().label;
  }
}

TEST_P(DynamicsIdentities, CoriolisMatrixMatchesChristoffelSymbolsOfFiniteDifferenceM) {
  const Model& m = robot().model;
  if (m.nv() > 12) GTEST_SKIP() << "O(n^3) finite differences: small robots only";
  Workspace ws(m);
  std::mt19937 rng(4);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv());
  const int n = m.nv();
  const double h = 1e-6;
  std::vector<Eigen::MatrixXd> dM(n);  // dM/dq_k
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k) * h;
    const Eigen::MatrixXd Mp = mass_matrix(m, ws, q + e), Mm = mass_matrix(m, ws, q - e);
    dM[k] = (Mp - Mm) / (2 * h);
  }
  Eigen::MatrixXd C_ref = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        C_ref(i, j) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd[k];
  EXPECT_LT(relative_error(coriolis_matrix(m, ws, q, qd), C_ref), 1e-7) << robot().label;
}

TEST_P(DynamicsIdentities, CoriolisTransposeTimesVelocityIsGradientOfKineticEnergy) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv());
  const double h = 1e-6;
  Eigen::VectorXd grad(m.nv());
  for (int k = 0; k < m.nv(); ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.nv(), k) * h;
    grad[k] = (kinetic_energy(m, ws, q + e, qd) - kinetic_energy(m, ws, q - e, qd)) / (2 * h);
  }
  EXPECT_LT(relative_error(coriolis_transpose_times_velocity(m, ws, q, qd), grad), 1e-7);
  EXPECT_NEAR(kinetic_energy(m, ws, q, qd), 0.5 * qd.dot(mass_matrix(m, ws, q) * qd),
              1e-12 * std::max(1.0, kinetic_energy(m, ws, q, qd)));
}

TEST_P(DynamicsIdentities, GravityIsGradientOfPotentialEnergy) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(6);
  const Eigen::VectorXd q = random_configuration(m, rng);
  const double h = 1e-6;
  Eigen::VectorXd grad(m.nv());
  for (int k = 0; k < m.nv(); ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.nv(), k) * h;
    grad[k] = (potential_energy(m, ws, q + e) - potential_energy(m, ws, q - e)) / (2 * h);
  }
  EXPECT_LT(relative_error(gravity_torques(m, ws, q), grad), 1e-7) << robot().label;
}

TEST_P(DynamicsIdentities, ForwardDynamicsInvertsInverseDynamics) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                          qdd = random_vector(rng, m.nv());
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd);
    const Eigen::VectorXd qdd_back = forward_dynamics(m, ws, q, qd, tau);
    // Conditioning of M limits the accuracy of any solver; scale by cond(M).
    EXPECT_LT(relative_error(qdd_back, qdd), 1e-8) << robot().label;
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    EXPECT_LT(relative_error(M * qdd_back, M * qdd), 1e-10);
  }
}

TEST_P(DynamicsIdentities, PowerBalance_dEdtEqualsQdTransposeTau) {
  // Along a trajectory of M qdd + C qd + g = tau, d(T + V)/dt = qd^T tau.
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(8);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        tau = 10 * random_vector(rng, m.nv());
  const Eigen::VectorXd qdd = forward_dynamics(m, ws, q, qd, tau);
  auto energy = [&](double t) {
    // Second-order Taylor expansion of the trajectory through (q, qd, qdd).
    const Eigen::VectorXd qt = q + t * qd + 0.5 * t * t * qdd, qdt = qd + t * qdd;
    return kinetic_energy(m, ws, qt, qdt) + potential_energy(m, ws, qt);
  };
  // Central differences with one Richardson step (error O(h^4)): falling chains have large qdd.
  auto derivative = [](auto f, double h) {
    const double d1 = (f(h) - f(-h)) / (2 * h), d2 = (f(h / 2) - f(-h / 2)) / h;
    return (4 * d2 - d1) / 3;
  };
  const double h = 1e-4;
  const double dEdt = derivative(energy, h);
  EXPECT_NEAR(dEdt, qd.dot(tau), 1e-6 * std::max(1.0, std::abs(qd.dot(tau))));
  // Unforced (tau = g compensates nothing): tau = 0 conserves T + V.
  const Eigen::VectorXd qdd0 = forward_dynamics(m, ws, q, qd, Eigen::VectorXd::Zero(m.nv()));
  auto energy0 = [&](double t) {
    const Eigen::VectorXd qt = q + t * qd + 0.5 * t * t * qdd0, qdt = qd + t * qdd0;
    return kinetic_energy(m, ws, qt, qdt) + potential_energy(m, ws, qt);
  };
  EXPECT_NEAR(derivative(energy0, h), 0.0, 1e-6 * std::max(1.0, std::abs(energy0(0))));
}

TEST_P(DynamicsIdentities, SlotineLiTorquesEqualMqddrPlusCqdrPlusG) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(9);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        qd_r = random_vector(rng, m.nv()), qdd_r = random_vector(rng, m.nv());
  const Eigen::VectorXd ref = mass_matrix(m, ws, q) * qdd_r + coriolis_matrix(m, ws, q, qd) * qd_r +
                              gravity_torques(m, ws, q);
  EXPECT_LT(relative_error(slotine_li_torques(m, ws, q, qd, qd_r, qdd_r), ref), 1e-12);
  const Eigen::VectorXd sl = slotine_li_torques(m, ws, q, qd, qd, qdd_r);
  EXPECT_LT(relative_error(sl, inverse_dynamics(m, ws, q, qd, qdd_r)), 1e-12);
}

TEST_P(DynamicsIdentities, CallerParametersAreUsedAndLinear) {
  // A caller's theta (even a non-physical one) enters linearly: tau(a th1 + b th2) = a tau(th1) + b tau(th2).
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(10);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        qdd = random_vector(rng, m.nv());
  const Eigen::VectorXd th1 = random_vector(rng, m.num_parameters()),
                        th2 = m.parameters();
  const Eigen::VectorXd t1 = inverse_dynamics(m, ws, q, qd, qdd, th1);
  const Eigen::VectorXd t2 = inverse_dynamics(m, ws, q, qd, qdd, th2);
  const Eigen::VectorXd t12 = inverse_dynamics(m, ws, q, qd, qdd, 2.0 * th1 - 3.0 * th2);
  EXPECT_LT(relative_error(t12, 2.0 * t1 - 3.0 * t2), 1e-12);
  EXPECT_LT(relative_error(t2, inverse_dynamics(m, ws, q, qd, qdd)), 1e-15);
  const Model m1 = m.with_parameters(th1);
  Workspace ws1(m1);
  EXPECT_LT(relative_error(mass_matrix(m, ws, q, th1), mass_matrix(m1, ws1, q)), 1e-15);
  EXPECT_LT(relative_error(coriolis_matrix(m, ws, q, qd, th1), coriolis_matrix(m1, ws1, q, qd)), 1e-15);
  EXPECT_LT(relative_error(gravity_torques(m, ws, q, th1), gravity_torques(m1, ws1, q)), 1e-15);
  // and the caller's theta really differs from the nominal one here
  EXPECT_GT(relative_error(mass_matrix(m, ws, q, th1), mass_matrix(m, ws1, q)), 1e-3);
}

std::string robot_name(const ::testing::TestParamInfo<int>& info) {
  static const char* names[] = {"lwr4", "panda", "chain3", "random_chain", "random_tree_a",
                                "random_tree_b", "random_tree_c"};
  return names[info.param];
}

INSTANTIATE_TEST_SUITE_P(Robots, DynamicsIdentities, ::testing::Range(0, 7), robot_name);

}  // namespace
}  // namespace ardl::test
