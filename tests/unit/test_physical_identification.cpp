// Physically consistent identification with joint parameters: the bounds Fv, Fc, Ia >= 0, held
// parameters, per-parameter prior weights, and which parameters are identifiable alone. The data
// are the regressor's own torques of a known theta plus seeded noise (the oracle is theta).
#include <gtest/gtest.h>

#include <random>

#include "ardl/ardl.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

/// f() throws E with `part` in its message.
template <class E, class F>
void expect_error(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one with \"" << part << "\"";
  } catch (const E& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(part));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "another exception: " << e.what();
  }
}

struct IdentificationData {
  Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  ParameterLayout layout = ParameterLayout::with_joint_parameters(model, [] {
    JointParameterOptions o;
    o.viscous = o.coulomb = o.armature = true;
    o.coulomb_width = 0.05;
    return o;
  }());
  Eigen::VectorXd theta = layout.parameters(model);
  RegressionProblem problem;

  /// Fv = 0.1, Fc = 0.2 and Ia = 0 (on the bound) on every joint; 400 random states, torque
  /// noise of 0.05 N m.
  IdentificationData() {
    const int n = model.nv();
    for (int j = 0; j < n; ++j) {
      theta[layout.joint_column(j, "Fv")] = 0.1;
      theta[layout.joint_column(j, "Fc")] = 0.2;
      theta[layout.joint_column(j, "Ia")] = 0.0;
    }
    std::mt19937 rng(17);
    std::normal_distribution<double> noise(0.0, 0.05);
    const int N = 400;
    JointTrajectoryData data{Eigen::MatrixXd(n, N), Eigen::MatrixXd(n, N), Eigen::MatrixXd(n, N),
                             Eigen::MatrixXd(n, N)};
    Workspace ws(model, layout);
    for (int k = 0; k < N; ++k) {
      data.q.col(k) = random_configuration(model, rng);
      data.qd.col(k) = random_vector(rng, n, 2.0);
      data.qdd.col(k) = random_vector(rng, n, 5.0);
      data.tau.col(k) = inverse_dynamics_regressor(model, ws, layout, data.q.col(k), data.qd.col(k),
                                                    data.qdd.col(k)) * theta;
      for (int j = 0; j < n; ++j) data.tau(j, k) += noise(rng);
    }
    problem = stack_regressors(model, layout, data);
  }
};

const IdentificationData& setup() {
  static const IdentificationData s;
  return s;
}

std::vector<int> columns_of(const IdentificationData& s, const char* kind) {
  std::vector<int> c;
  for (int j = 0; j < s.model.nv(); ++j) c.push_back(s.layout.joint_column(j, kind));
  return c;
}

TEST(PhysicalIdentification, JointParametersStayNonNegativeWhereTheUnconstrainedFitGoesBelow) {
  const IdentificationData& s = setup();
  // The same objective without the bounds (the prior of the default start, weight 1e-8):
  // noise on armatures that are truly 0 drives some of them negative.
  const PhysicalIdentificationResult r = identify_physically_consistent(s.model, s.layout, s.problem);
  PhysicalIdentificationOptions o;
  const Eigen::MatrixXd G = s.problem.W.transpose() * s.problem.W;
  const double delta = o.regularization * G.diagonal().mean();
  Eigen::VectorXd prior = Eigen::VectorXd::Zero(s.layout.size());
  for (int i = 0; i < s.model.num_bodies(); ++i)
    prior.segment<10>(10 * i) = parameters_from_inertia({1.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity()});
  for (int k : columns_of(s, "Fv")) prior[k] = 1e-3;
  for (int k : columns_of(s, "Fc")) prior[k] = 1e-3;
  for (int k : columns_of(s, "Ia")) prior[k] = 1e-3;
  const Eigen::VectorXd free_fit =
      (G + delta * Eigen::MatrixXd::Identity(G.rows(), G.cols()))
          .ldlt()
          .solve(s.problem.W.transpose() * s.problem.T + delta * prior);
  double most_negative = 0.0;
  for (int k : columns_of(s, "Ia")) most_negative = std::min(most_negative, free_fit[k]);
  ASSERT_LT(most_negative, 0.0) << "the case the bound is for";

  EXPECT_TRUE(r.converged) << r.newton_iterations << " Newton iterations";
  for (const char* kind : {"Fv", "Fc", "Ia"})
    for (int k : columns_of(s, kind)) EXPECT_GE(r.theta[k], 0.0) << s.layout.names()[k];
  for (int i = 0; i < s.model.num_bodies(); ++i)
    EXPECT_TRUE(is_physically_consistent(r.theta.segment<10>(10 * i))) << "body " << i;
  // Friction is identifiable alone here and comes back close to the truth.
  for (int k : columns_of(s, "Fv")) EXPECT_NEAR(r.theta[k], 0.1, 0.02) << s.layout.names()[k];
  for (int k : columns_of(s, "Fc")) EXPECT_NEAR(r.theta[k], 0.2, 0.02) << s.layout.names()[k];
  // The bounds cost little fit: the noise level is 0.05.
  EXPECT_LT(r.residual_rms, 0.06);
}

TEST(PhysicalIdentification, StoppedByTheIterationLimitIsNotConverged) {
  const IdentificationData& s = setup();
  const PhysicalIdentificationResult full = identify_physically_consistent(s.model, s.layout, s.problem);
  ASSERT_TRUE(full.converged);
  ASSERT_GT(full.newton_iterations, 12);
  // Every limit below what the solution took ends unconverged, whichever centring it cuts.
  for (int limit : {1, 5, full.newton_iterations / 2, full.newton_iterations - 1}) {
    PhysicalIdentificationOptions o;
    o.max_newton_iterations = limit;
    const PhysicalIdentificationResult r = identify_physically_consistent(s.model, s.layout, s.problem, o);
    EXPECT_EQ(r.newton_iterations, limit);
    EXPECT_FALSE(r.converged) << "stopped after " << limit << " of " << full.newton_iterations;
  }
}

TEST(PhysicalIdentification, HeldParametersKeepTheirValue) {
  const IdentificationData& s = setup();
  PhysicalIdentificationOptions o;
  o.initial = identify_physically_consistent(s.model, s.layout, s.problem).theta;
  for (int k : columns_of(s, "Ia")) {
    o.initial[k] = 0.05;
    o.fixed.push_back(k);
  }
  const PhysicalIdentificationResult r = identify_physically_consistent(s.model, s.layout, s.problem, o);
  for (int k : columns_of(s, "Ia")) EXPECT_EQ(r.theta[k], 0.05) << s.layout.names()[k];
  for (int i = 0; i < s.model.num_bodies(); ++i)
    EXPECT_TRUE(is_physically_consistent(r.theta.segment<10>(10 * i))) << "body " << i;
}

TEST(PhysicalIdentification, PriorWeightsHoldAParameterNearItsPrior) {
  const IdentificationData& s = setup();
  PhysicalIdentificationOptions o;
  o.initial = identify_physically_consistent(s.model, s.layout, s.problem).theta;
  o.prior = o.initial;
  const int k = s.layout.joint_column(0, "Fv");
  o.prior[k] = 0.3;  // the data say 0.1
  o.prior_weights = Eigen::VectorXd::Ones(s.layout.size());
  o.prior_weights[k] = 1e12;
  const PhysicalIdentificationResult r = identify_physically_consistent(s.model, s.layout, s.problem, o);
  EXPECT_NEAR(r.theta[k], 0.3, 1e-3);
  o.prior_weights[k] = 1.0;
  EXPECT_NEAR(identify_physically_consistent(s.model, s.layout, s.problem, o).theta[k], 0.1, 0.02);
}

TEST(PhysicalIdentification, BadOptionsNameWhatIsWrong) {
  const IdentificationData& s = setup();
  const int p = s.layout.size();
  PhysicalIdentificationOptions o;
  o.prior_weights = Eigen::VectorXd::Ones(p);
  o.prior_weights[3] = -1.0;
  expect_error<InvalidArgumentError>([&] { identify_physically_consistent(s.model, s.layout, s.problem, o); }, "prior_weights[3]");
  o.prior_weights = Eigen::VectorXd::Ones(p - 1);
  expect_error<DimensionError>([&] { identify_physically_consistent(s.model, s.layout, s.problem, o); }, "prior_weights has size");
  o = {};
  o.fixed = {p};
  expect_error<InvalidArgumentError>([&] { identify_physically_consistent(s.model, s.layout, s.problem, o); }, "options.fixed holds index");
  o = {};
  o.initial = identify_physically_consistent(s.model, s.layout, s.problem).theta;
  const int ia = s.layout.joint_column(2, "Ia");
  o.initial[ia] = -0.1;
  o.fixed = {ia};
  expect_error<PhysicalConsistencyError>([&] { identify_physically_consistent(s.model, s.layout, s.problem, o); }, "lwr_joint_3.Ia is held at");
  o.initial[ia] = std::nan("");
  EXPECT_THROW(identify_physically_consistent(s.model, s.layout, s.problem, o), NonFiniteError);
}

TEST(BaseParameters, IdentifiableAloneMeansAGroupOfOne) {
  const IdentificationData& s = setup();
  const BaseParameters base = compute_base_parameters(s.model, s.layout);
  const std::vector<int> alone = base.identifiable_alone();
  for (int k = 0; k < s.layout.size(); ++k) {
    const bool is_alone = std::find(alone.begin(), alone.end(), k) != alone.end();
    EXPECT_EQ(base.identifiable_alone(k), is_alone);
    // Alone: column k of K is a unit vector whose row has no other entry.
    const Eigen::VectorXd col = base.regrouping_matrix().col(k);
    Eigen::Index i = 0;
    const bool unit = col.cwiseAbs().maxCoeff(&i) == 1.0 && col.cwiseAbs().sum() == 1.0 &&
                      base.regrouping_matrix().row(i).cwiseAbs().sum() == 1.0;
    EXPECT_EQ(is_alone, unit) << s.layout.names()[k];
  }
  for (int k : columns_of(s, "Fv")) EXPECT_TRUE(base.identifiable_alone(k)) << s.layout.names()[k];
  // Joint 1's rotor turns with link 1 about the same axis: its armature is grouped with Izz.
  const int ia1 = s.layout.joint_column(0, "Ia");
  EXPECT_FALSE(base.identifiable_alone(ia1));
  EXPECT_THROW(base.identifiable_alone(-1), InvalidArgumentError);
  EXPECT_THROW(base.identifiable_alone(s.layout.size()), InvalidArgumentError);
}

}  // namespace
}  // namespace ardl::test
