// Analytical derivatives of inverse dynamics against central differences, on the bundled
// robots, random trees with prismatic joints, and the 29-arm chain (203 joints).
#include <cstdio>
#include <functional>

#include "support/test_helpers.hpp"
#include "../../src/algorithms/dynamics_derivatives_reference.hpp"

namespace ardl::test {
namespace {

using TorqueFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                     const Eigen::VectorXd&)>;

/// Central differences of tau(q, qd, qdd) along every coordinate of q, qd and qdd.
struct Differences {
  Eigen::MatrixXd dq, dqd, dqdd;
};

Differences central_differences(const TorqueFunction& tau, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, double h) {
  const Eigen::Index n = qd.size();
  Differences d{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n)};
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(n, k);
    d.dq.col(k) = (tau(q + e, qd, qdd) - tau(q - e, qd, qdd)) / (2 * h);
    d.dqd.col(k) = (tau(q, qd + e, qdd) - tau(q, qd - e, qdd)) / (2 * h);
    d.dqdd.col(k) = (tau(q, qd, qdd + e) - tau(q, qd, qdd - e)) / (2 * h);
  }
  return d;
}

std::vector<TestRobot> derivative_robots() {
  std::vector<TestRobot> r;
  r.push_back({"kuka_lwr4", io::load_urdf(model_path("kuka_lwr4.urdf")), ""});
  r.push_back({"franka_panda", io::load_urdf(model_path("franka_panda.urdf")), ""});
  for (int k = 0; k < 4; ++k)  // one chain, the rest trees
    r.push_back(random_test_robot(4200u + 31u * static_cast<unsigned>(k), 6 + 3 * k, k != 1));
  r.push_back({"lwr4_chain29", io::load_urdf(chain_path(29)), ""});
  return r;
}

const std::vector<TestRobot>& robots() {
  static const std::vector<TestRobot> r = derivative_robots();
  return r;
}

class DynamicsDerivatives : public ::testing::TestWithParam<int> {
 protected:
  const TestRobot& robot() const { return robots()[GetParam()]; }
  /// Fewer states for the 203-joint chain (each costs 4 n inverse dynamics).
  int trials() const { return robot().model.nv() > 50 ? 1 : 3; }
};

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;

TEST_P(DynamicsDerivatives, InverseDynamicsDerivativesMatchCentralDifferences) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(11);
  const int n = m.nv();
  Eigen::MatrixXd dq(n, n), dqd(n, n);
  double worst = 0;
  for (int t = 0; t < trials(); ++t) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                          qdd = random_vector(rng, n);
    inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq, dqd);
    Workspace fd_ws(m);
    const Differences fd = central_differences(
        [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
          return Eigen::VectorXd(inverse_dynamics(m, fd_ws, a, b, c));
        },
        q, qd, qdd, kStep);
    const double eq = relative_error(dq, fd.dq), eqd = relative_error(dqd, fd.dqd);
    EXPECT_LT(eq, kTolerance) << robot().label;
    EXPECT_LT(eqd, kTolerance) << robot().label;
    worst = std::max({worst, eq, eqd});
  }
  std::printf("[ %s ] max relative error vs central differences: %.2e\n", robot().label.c_str(), worst);
}

TEST_P(DynamicsDerivatives, NonPhysicalThetaMatchesCentralDifferences) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(12);
  const int n = m.nv();
  // A parameter difference: random signs, negative masses, inertias that are no inertias.
  const Eigen::VectorXd theta = random_vector(rng, m.num_parameters(), 2.0);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                        qdd = random_vector(rng, n);
  Eigen::MatrixXd dq(n, n), dqd(n, n);
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, theta, dq, dqd);
  Workspace fd_ws(m);
  const Differences fd = central_differences(
      [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
        return Eigen::VectorXd(inverse_dynamics(m, fd_ws, a, b, c, theta));
      },
      q, qd, qdd, kStep);
  EXPECT_LT(relative_error(dq, fd.dq), kTolerance) << robot().label;
  EXPECT_LT(relative_error(dqd, fd.dqd), kTolerance) << robot().label;
}

TEST_P(DynamicsDerivatives, RegressorTimesDerivativesWithEveryJointColumn) {
  const Model& m = robot().model;
  JointParameterOptions o;
  o.viscous = o.coulomb = o.offset = o.armature = true;
  o.coulomb_width = 0.5;  // the tanh is resolved by the difference step
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  Workspace ws(m, layout);
  std::mt19937 rng(13);
  const int n = m.nv();
  const Eigen::VectorXd theta = random_vector(rng, layout.size(), 2.0);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                        qdd = random_vector(rng, n);
  Eigen::MatrixXd dq(n, n), dqd(n, n), dqdd(n, n);
  regressor_times_derivatives(m, ws, layout, q, qd, qdd, theta, dq, dqd, dqdd);
  Workspace fd_ws(m, layout);
  const Differences fd = central_differences(
      [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
        return Eigen::VectorXd(inverse_dynamics_regressor_times(m, fd_ws, layout, a, b, c, theta));
      },
      q, qd, qdd, kStep);
  EXPECT_LT(relative_error(dq, fd.dq), kTolerance) << robot().label;
  EXPECT_LT(relative_error(dqd, fd.dqd), kTolerance) << robot().label;
  EXPECT_LT(relative_error(dqdd, fd.dqdd), kTolerance) << robot().label;
  // d tau / d qdd is M(q; inertial part of theta) plus the armature on the diagonal.
  Eigen::MatrixXd M(n, n);
  mass_matrix_into(m, fd_ws, q, theta.head(m.num_parameters()), M);
  for (int j = 0; j < n; ++j) M(j, j) += theta[layout.joint_column(j, "Ia")];
  EXPECT_LT(relative_error(dqdd, M), 1e-12) << robot().label;
  // The inertial layout gives inverse_dynamics_derivatives.
  const ParameterLayout inertial = ParameterLayout::inertial(m);
  Eigen::MatrixXd dq0(n, n), dqd0(n, n), dqdd0(n, n);
  regressor_times_derivatives(m, ws, inertial, q, qd, qdd, theta.head(m.num_parameters()), dq0,
                              dqd0, dqdd0);
  Eigen::MatrixXd dq1(n, n), dqd1(n, n);
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, theta.head(m.num_parameters()), dq1, dqd1);
  EXPECT_EQ(dq0, dq1);
  EXPECT_EQ(dqd0, dqd1);
  // The torque of the same pass is Y theta, every joint column included; the derivatives are
  // those of the form without it.
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd dq2(n, n), dqd2(n, n), dqdd2(n, n);
  regressor_times_derivatives(m, ws, layout, q, qd, qdd, theta, tau, dq2, dqd2, dqdd2);
  const Eigen::VectorXd expected = inverse_dynamics_regressor_times(m, fd_ws, layout, q, qd, qdd, theta);
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, expected.cwiseAbs().maxCoeff()))
      << robot().label;
  EXPECT_EQ(dq2, dq);
  EXPECT_EQ(dqd2, dqd);
  EXPECT_EQ(dqdd2, dqdd);
  Eigen::VectorXd short_tau(n - 1);
  EXPECT_THROW(regressor_times_derivatives(m, ws, layout, q, qd, qdd, theta, short_tau, dq2, dqd2, dqdd2),
               DimensionError);
}


// The fast pass (reduced P, scalar recursion, eight rows at a time) against the reference (one
// 6 x 6 P per body, Eigen spatial types), entry by entry, with a physical and a non-physical theta.
TEST_P(DynamicsDerivatives, FastPassMatchesReferenceEntryByEntry) {
  const Model& m = robot().model;
  Workspace ws(m), ref_ws(m);
  std::mt19937 rng(16);
  const int n = m.nv();
  const ParameterLayout inertial = ParameterLayout::inertial(m);
  double worst = 0;
  for (int t = 0; t < 3; ++t) {
    const Eigen::VectorXd theta =
        t == 0 ? Eigen::VectorXd(m.parameters()) : random_vector(rng, m.num_parameters(), 2.0);
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                          qdd = random_vector(rng, n);
    Eigen::MatrixXd dq(n, n), dqd(n, n), M(n, n), dq_ref(n, n), dqd_ref(n, n), M_ref(n, n);
    regressor_times_derivatives(m, ws, inertial, q, qd, qdd, theta, dq, dqd, M);
    Eigen::Ref<Eigen::MatrixXd> M_ref_ref(M_ref);
    detail::rnea_derivatives_reference(m, ref_ws.scratch(), q, qd, qdd, theta.data(), dq_ref,
                                       dqd_ref, &M_ref_ref);
    for (const auto& [a, b] : {std::pair<const Eigen::MatrixXd*, const Eigen::MatrixXd*>{&dq, &dq_ref},
                               {&dqd, &dqd_ref}, {&M, &M_ref}}) {
      const double e = relative_error(*a, *b);
      EXPECT_LT(e, 1e-12) << robot().label;
      worst = std::max(worst, e);
    }
    // Zero exactly where the reference is (joints on different branches).
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        if (dq_ref(j, k) == 0.0 && dqd_ref(j, k) == 0.0 && M_ref(j, k) == 0.0)
          EXPECT_TRUE(dq(j, k) == 0.0 && dqd(j, k) == 0.0 && M(j, k) == 0.0)
              << robot().label << " (" << j << ", " << k << ")";
  }
  std::printf("[ %s ] fast vs reference, worst entry / largest entry: %.2e\n",
              robot().label.c_str(), worst);
}

TEST_P(DynamicsDerivatives, VelocityIdentities) {
  const Model& m = robot().model;
  Workspace ws(m);
  std::mt19937 rng(14);
  const int n = m.nv();
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                        qdd = random_vector(rng, n), zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd dq(n, n), dqd(n, n);
  // At rest: no velocity term, and d g / d q is the Hessian of the potential energy (symmetric).
  inverse_dynamics_derivatives(m, ws, q, zero, zero, dq, dqd);
  EXPECT_EQ(dqd.cwiseAbs().maxCoeff(), 0.0) << robot().label;
  EXPECT_LT(relative_error(dq, dq.transpose()), 1e-12) << robot().label;
  // C(q, qd) qd is quadratic in qd: (d tau / d qd) qd = 2 C(q, qd) qd, whatever qdd.
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq, dqd);
  const Eigen::VectorXd cqd = coriolis_times_velocity(m, ws, q, qd);
  EXPECT_LT(relative_error(dqd * qd, 2 * cqd), 1e-12) << robot().label;
}

INSTANTIATE_TEST_SUITE_P(Robots, DynamicsDerivatives, ::testing::Range(0, 7),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return robots()[info.param].label;
                         });

TEST(DynamicsDerivativesApi, RandomRobotsHavePrismaticJointsAndBranches) {
  int prismatic = 0, branches = 0;
  for (const TestRobot& r : robots()) {
    if (r.label.rfind("random_", 0) != 0) continue;
    std::vector<int> children(r.model.num_bodies(), 0);
    for (const Body& b : r.model.bodies()) {
      prismatic += b.joint_type == JointType::Prismatic;
      if (b.parent >= 0 && ++children[b.parent] == 2) ++branches;
    }
  }
  EXPECT_GT(prismatic, 2);
  EXPECT_GT(branches, 2);
}

TEST(DynamicsDerivativesApi, LeavesWorkspaceResultsAndWritesEveryEntry) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  Workspace ws(m);
  std::mt19937 rng(15);
  const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv()),
                        qdd = random_vector(rng, m.nv());
  const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd);
  Eigen::MatrixXd dq = Eigen::MatrixXd::Constant(m.nv(), m.nv(), 7.0), dqd = dq;
  Eigen::MatrixXd dq_ref(m.nv(), m.nv()), dqd_ref(m.nv(), m.nv());
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq, dqd);
  EXPECT_EQ(ws.tau(), tau);
  dq_ref.setZero();
  dqd_ref.setZero();
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, dq_ref, dqd_ref);
  EXPECT_EQ(dq, dq_ref);
  EXPECT_EQ(dqd, dqd_ref);
  // Blocks of a larger matrix (an outer stride) are outputs too.
  Eigen::MatrixXd G(m.nv(), 3 * m.nv());
  inverse_dynamics_derivatives(m, ws, q, qd, qdd, G.leftCols(m.nv()), G.middleCols(m.nv(), m.nv()));
  EXPECT_EQ(G.leftCols(m.nv()), dq_ref);
  EXPECT_EQ(G.middleCols(m.nv(), m.nv()), dqd_ref);
}

}  // namespace
}  // namespace ardl::test
