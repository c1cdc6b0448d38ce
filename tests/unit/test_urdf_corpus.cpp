// The loading policy on files written the way real robot descriptions are (tests/data/corpus):
// what loads, what is recorded as a diagnostic, what strict loading refuses, and that every
// loaded model's regressor, base parameters and dynamics hold their identities.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <fstream>
#include <sstream>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using Kind = ModelDiagnostic::Kind;
using ::testing::HasSubstr;

std::string corpus(const std::string& name) {
  return std::string(ARDL_TEST_DATA_DIR) + "/corpus/" + name;
}

struct CorpusCase {
  const char* file;
  int nv;
  /// Expected diagnostics: kind and element, in the order found.
  std::vector<std::pair<Kind, std::string>> diagnostics;
};

const std::vector<CorpusCase>& cases() {
  static const std::vector<CorpusCase> c = {
      {"kinematics_only_arm.urdf", 6, {{Kind::MasslessSubtree, "link 'link_1'"}}},
      {"gripper_massless_fingers.urdf", 3,
       {{Kind::MasslessSubtree, "link 'finger_left'"}, {Kind::MasslessSubtree, "link 'finger_right'"}}},
      {"zero_mass_frames.urdf", 2, {{Kind::MasslessSubtree, "link 'tool'"}}},
      {"massless_leaf.urdf", 2, {{Kind::MasslessSubtree, "link 'link2'"}}},
      {"point_mass_and_rod.urdf", 2, {}},
      {"cad_inertia_errors.urdf", 4,
       {{Kind::ImpossibleInertia, "link 'l1'"}, {Kind::ImpossibleInertia, "link 'l2'"},
        {Kind::ImpossibleInertia, "link 'l3'"}}},
      {"triangle_inequality.urdf", 2, {{Kind::ImpossibleInertia, "link 'link2'"}}},
      {"negative_principal_moment.urdf", 2, {{Kind::ImpossibleInertia, "link 'link2'"}}},
      {"sensor_no_moving_joint.urdf", 0, {}},
      {"skewed_axes.urdf", 3, {}},
      {"non_unit_axis.urdf", 2, {{Kind::NormalizedAxis, "joint 'joint2'"}}},
      {"mobile_manipulator_large_limits.urdf", 6, {}},
      {"zero_width_limits.urdf", 3,
       {{Kind::ZeroWidthLimits, "joint 'j1'"}, {Kind::ZeroWidthLimits, "joint 'j2'"},
        {Kind::ZeroWidthLimits, "joint 'j3'"}}},
      {"quadruped_fixed_trunk.urdf", 12, {}},
  };
  return c;
}

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, LoadsWithTheExpectedDiagnostics) {
  const CorpusCase& c = GetParam();
  std::vector<ModelDiagnostic> logged;
  ModelCheckOptions options;
  options.on_diagnostic = [&](const ModelDiagnostic& d) { logged.push_back(d); };
  ::testing::internal::CaptureStderr();
  const Model m = io::load_urdf(corpus(c.file), options);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(m.nv(), c.nv);
  ASSERT_EQ(m.diagnostics().size(), c.diagnostics.size());
  ASSERT_EQ(logged.size(), c.diagnostics.size());
  for (std::size_t k = 0; k < c.diagnostics.size(); ++k) {
    const ModelDiagnostic& d = m.diagnostics()[k];
    EXPECT_EQ(d.kind, c.diagnostics[k].first) << d.to_string();
    EXPECT_EQ(d.element, c.diagnostics[k].second) << d.to_string();
    EXPECT_EQ(d.file, corpus(c.file));
    EXPECT_GT(d.line, 0);
    EXPECT_EQ(logged[k].to_string(), d.to_string());
  }
}

TEST_P(Corpus, StrictLoadingRefusesExactlyTheImpossibleInertias) {
  const CorpusCase& c = GetParam();
  bool impossible = false;
  for (const auto& d : c.diagnostics) impossible = impossible || d.first == Kind::ImpossibleInertia;
  ModelCheckOptions strict;
  strict.strict = true;
  if (impossible)
    EXPECT_THROW(io::load_urdf(corpus(c.file), strict), PhysicalConsistencyError);
  else
    EXPECT_NO_THROW(io::load_urdf(corpus(c.file), strict));
}

/// Rank of the column-normalised stacked regressor by SVD: an oracle independent of the pivoted
/// QR that compute_base_parameters uses. States: q in [-1, 1] (inside every corpus range, away
/// from the extreme limits), qd and qdd in [-1, 1].
int svd_rank(const Model& m, const ParameterLayout& layout, int samples) {
  std::mt19937 rng(99);
  Workspace ws(m, layout);
  Eigen::MatrixXd W(samples * m.nv(), layout.size());
  for (int k = 0; k < samples; ++k)
    inverse_dynamics_regressor_into(m, ws, layout, random_vector(rng, m.nv()), random_vector(rng, m.nv()),
                                    random_vector(rng, m.nv()), W.middleRows(k * m.nv(), m.nv()));
  for (Eigen::Index c = 0; c < W.cols(); ++c)
    if (W.col(c).norm() > 1e-9) W.col(c).normalize(); else W.col(c).setZero();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  return static_cast<int>((s.array() > 1e-8 * s[0]).count());
}

TEST_P(Corpus, RegressorBaseParametersAndDynamicsHoldTheirIdentities) {
  const CorpusCase& c = GetParam();
  const Model m = io::load_urdf(corpus(c.file));
  if (m.nv() == 0) GTEST_SKIP() << "0 DOF: covered by ZeroDofModelWorksEverywhere";
  const ParameterLayout layout = ParameterLayout::inertial(m);
  const BaseParameters base = compute_base_parameters(m, layout);
  EXPECT_EQ(base.size(), svd_rank(m, layout, 200)) << c.file;
  Workspace ws(m, layout);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 10; ++k) {
    // States away from the sampler's: large angles and offsets, as a user's data might have.
    const Eigen::VectorXd q = random_vector(rng, m.nv(), 3.0), qd = random_vector(rng, m.nv(), 2.0),
                          qdd = random_vector(rng, m.nv(), 2.0);
    Eigen::VectorXd theta(layout.size());
    for (auto& x : theta) x = normal(rng);
    const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
    const double size = (Y.cwiseAbs() * theta.cwiseAbs()).maxCoeff();
    EXPECT_LT((Y * theta - base.reduce(Y) * base.project(theta)).cwiseAbs().maxCoeff(), 1e-10 * size)
        << c.file;
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd);
    EXPECT_LT(relative_error(Y * m.parameters(), tau), 1e-12) << c.file;
    const Eigen::MatrixXd M = mass_matrix(m, ws, q);
    EXPECT_LT(relative_error(M, M.transpose()), 1e-14);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(),
              -1e-12 * std::max(1.0, M.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, Corpus, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) {
                           const std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(CorpusPolicy, MasslessSubtreesLoadAndForwardDynamicsRaisesAtCallTime) {
  const Model m = io::load_urdf(corpus("gripper_massless_fingers.urdf"));
  Workspace ws(m);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv());
  EXPECT_THAT([&] { forward_dynamics(m, ws, z, z, z); },
              ::testing::ThrowsMessage<PhysicalConsistencyError>(HasSubstr("finger_")));
  // The regressor is defined: identification starts here.
  EXPECT_NO_THROW(inverse_dynamics_regressor(m, ws, ParameterLayout::inertial(m), z, z, z));
}

TEST(CorpusPolicy, ZeroMassInertialBlocksEqualNoInertialBlock) {
  std::ifstream in(corpus("zero_mass_frames.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string stripped = text.str();
  const std::string zero = R"(<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>)";
  for (std::size_t at; (at = stripped.find(zero)) != std::string::npos;) stripped.erase(at, zero.size());
  ASSERT_EQ(stripped.find("mass value=\"0\""), std::string::npos);
  const Model a = io::load_urdf(corpus("zero_mass_frames.urdf"));
  const Model b = io::load_urdf_string(stripped);
  EXPECT_EQ(a.parameters(), b.parameters());
  EXPECT_EQ(a.diagnostics().size(), b.diagnostics().size());
}

TEST(CorpusPolicy, SkewedAxesAreNormalisedExactly) {
  const Model m = io::load_urdf(corpus("skewed_axes.urdf"));
  for (const Body& b : m.bodies()) EXPECT_NEAR(b.axis.norm(), 1.0, 1e-15) << b.joint_name;
  EXPECT_LT((m.body(0).axis - Eigen::Vector3d(0, 1, 1).normalized()).norm(), 1e-6);
}

TEST(CorpusPolicy, LinksWeldedToTheBaseAreNotJudged) {
  // The pedestal violates the triangle inequality but never enters the dynamics.
  const Model m = io::load_urdf(corpus("cad_inertia_errors.urdf"));
  for (const auto& d : m.diagnostics()) EXPECT_THAT(d.element, ::testing::Not(HasSubstr("pedestal")));
  EXPECT_THAT(m.diagnostics()[0].message, HasSubstr("(0.001, 0.001, 0.004) violate the triangle inequality"));
  EXPECT_THAT(m.diagnostics()[1].message, HasSubstr("not positive semi-definite"));
  EXPECT_THAT(m.diagnostics()[2].message, HasSubstr("mass 0 with a non-zero rotational inertia"));
}

TEST(CorpusPolicy, ZeroDofModelWorksEverywhere) {
  const Model m = io::load_urdf(corpus("sensor_no_moving_joint.urdf"));
  ASSERT_EQ(m.nv(), 0);
  EXPECT_EQ(m.frames().size(), 3u);
  const ParameterLayout layout = ParameterLayout::inertial(m);
  Workspace ws(m, layout);
  const Eigen::VectorXd z(0);
  EXPECT_EQ(inverse_dynamics(m, ws, z, z, z).size(), 0);
  EXPECT_EQ(mass_matrix(m, ws, z).size(), 0);
  EXPECT_EQ(coriolis_matrix(m, ws, z, z).size(), 0);
  EXPECT_EQ(gravity_torques(m, ws, z).size(), 0);
  EXPECT_EQ(forward_dynamics(m, ws, z, z, z).size(), 0);
  EXPECT_EQ(inverse_dynamics_regressor(m, ws, layout, z, z, z).size(), 0);
  EXPECT_EQ(slotine_li_regressor_transpose_times(m, ws, layout, z, z, z, z, z).size(), 0);
  const Eigen::MatrixXd J = frame_jacobian(m, ws, z, m.frame_index("optical_frame"));
  EXPECT_EQ(J.rows(), 6);
  EXPECT_EQ(J.cols(), 0);
  const BaseParameters base = compute_base_parameters(m, layout);
  EXPECT_EQ(base.size(), 0);
  FilteredRegressor filtered(m, layout, base, 5.0, 1e-3);
  EXPECT_EQ(filtered.update(z, z).size(), 0);
}

TEST(CorpusPolicy, ZeroWidthLimitsAreSampledAsNoLimits) {
  // Sampling lower = upper = 0 literally put every state at q = 0, where more parameters look
  // dependent than anywhere else (a base that broke its own identity off q = 0).
  const Model m = io::load_urdf(corpus("zero_width_limits.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(m);
  EXPECT_EQ(compute_base_parameters(m, layout).size(), svd_rank(m, layout, 200));
  EXPECT_EQ(m.body(0).limits.lower, 0.0);  // kept as written
}

}  // namespace
}  // namespace ardl::test
