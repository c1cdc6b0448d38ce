// Building models in code: fixed-joint merging, topology and validation errors.
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

JointSpec joint(const std::string& name, const std::string& parent, const std::string& child,
                JointType type = JointType::Revolute) {
  JointSpec j;
  j.name = name;
  j.parent = parent;
  j.child = child;
  j.type = type;
  return j;
}

const Eigen::Matrix3d kI = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();

TEST(ModelBuilder, FixedJointIsMergedIntoParentWithSameDynamics) {
  // A: link1 carries a tool through a fixed joint. B: the tool's inertia pre-merged by hand.
  Pose tool_pose;
  tool_pose.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  tool_pose.translation = {0.1, -0.2, 0.3};
  ModelBuilder a("a");
  a.add_link("base", 1, Eigen::Vector3d::Zero(), kI)
      .add_link("link1", 2, {0.1, 0, 0}, kI)
      .add_link("tool", 0.5, {0, 0.05, 0}, kI * 0.1)
      .add_link("link2", 1, {0, 0, 0.1}, kI);
  auto j1 = joint("j1", "base", "link1");
  auto jt = joint("jt", "link1", "tool", JointType::Fixed);
  jt.origin = tool_pose;
  auto j2 = joint("j2", "tool", "link2");
  j2.axis = Eigen::Vector3d(0, 1, 0);
  j2.origin.translation = {0, 0, 0.2};
  a.add_joint(j1).add_joint(jt).add_joint(j2);
  const Model ma = a.build();
  ASSERT_EQ(ma.nv(), 2);
  EXPECT_EQ(ma.frames()[ma.frame_index("tool")].body, 0);

  const Vector10d tool_in_link1 = transform_parameters(
      tool_pose.rotation, tool_pose.translation, parameters_from_inertia({0.5, {0, 0.05, 0}, kI * 0.1}));
  const RigidBodyInertia merged =
      inertia_from_parameters(parameters_from_inertia({2, {0.1, 0, 0}, kI}) + tool_in_link1);
  ModelBuilder b("b");
  b.add_link("base", 1, Eigen::Vector3d::Zero(), kI)
      .add_link("link1", merged.mass, merged.com, merged.inertia_com)
      .add_link("link2", 1, {0, 0, 0.1}, kI);
  auto j2b = joint("j2", "link1", "link2");
  j2b.axis = Eigen::Vector3d(0, 1, 0);
  j2b.origin = tool_pose * j2.origin;
  b.add_joint(j1).add_joint(j2b);
  const Model mb = b.build();

  Workspace wa(ma), wb(mb);
  const Eigen::Vector2d q(0.3, -0.4), qd(1.0, 0.5), qdd(-0.2, 0.7);
  EXPECT_LT(relative_error(inverse_dynamics(ma, wa, q, qd, qdd), inverse_dynamics(mb, wb, q, qd, qdd)), 1e-14);
  EXPECT_LT(relative_error(mass_matrix(ma, wa, q), mass_matrix(mb, wb, q)), 1e-14);
}

TEST(ModelBuilder, TreeNumberingIsDepthFirstWithParentsFirst) {
  ModelBuilder b("tree");
  for (const char* n : {"base", "a", "b", "c", "d"}) b.add_link(n, 1, Eigen::Vector3d::Zero(), kI);
  b.add_joint(joint("ja", "base", "a")).add_joint(joint("jb", "base", "b"));
  b.add_joint(joint("jc", "a", "c")).add_joint(joint("jd", "b", "d"));
  const Model m = b.build();
  ASSERT_EQ(m.nv(), 4);
  for (int i = 0; i < m.num_bodies(); ++i) EXPECT_LT(m.body(i).parent, i);
  EXPECT_EQ(m.body(m.body_index("c")).parent, m.body_index("a"));
  EXPECT_EQ(m.body(m.body_index("d")).parent, m.body_index("b"));
  // Different branches do not couple in M.
  Workspace ws(m);
  const Eigen::MatrixXd M = mass_matrix(m, ws, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
  EXPECT_EQ(M(m.body_index("c"), m.body_index("d")), 0.0);
  EXPECT_EQ(M(m.body_index("a"), m.body_index("b")), 0.0);
}

TEST(ModelBuilder, TopologyErrors) {
  auto base = [] {
    ModelBuilder b("t");
    b.add_link("base", 1, Eigen::Vector3d::Zero(), kI).add_link("l1", 1, Eigen::Vector3d::Zero(), kI);
    return b;
  };
  {
    auto b = base();
    b.add_joint(joint("j", "base", "nowhere"));
    EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("child link 'nowhere' not found")));
  }
  {
    auto b = base();
    b.add_link("l2", 1, Eigen::Vector3d::Zero(), kI);
    b.add_joint(joint("j", "base", "l1"));
    EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("not connected into one tree")));
  }
  {
    auto b = base();
    b.add_joint(joint("j", "base", "l1")).add_joint(joint("j", "l1", "base"));
    EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("duplicate joint name")));
  }
  {
    auto b = base();
    b.add_link("l2", 1, Eigen::Vector3d::Zero(), kI);
    b.add_joint(joint("j0", "base", "l1")).add_joint(joint("j1", "l2", "l1"));
    EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("is the child of two joints")));
  }
  {
    // No moving joint: a 0-DOF model (sensors, joint-less grippers), not an error.
    auto b = base();
    b.add_joint(joint("j", "base", "l1", JointType::Fixed));
    const Model m = b.build();
    EXPECT_EQ(m.nv(), 0);
    EXPECT_EQ(m.frames().size(), 2u);
  }
  {
    auto b = base();
    auto j = joint("j", "base", "l1");
    j.origin.rotation = Eigen::Matrix3d::Identity() * 2;
    b.add_joint(j);
    EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<ModelError>(HasSubstr("not a rotation matrix")));
  }
}

TEST(ModelBuilder, ImpossibleInertiaIsADiagnosticOrAStrictError) {
  ModelBuilder b("p");
  b.add_link("base", 1, Eigen::Vector3d::Zero(), kI);
  b.add_link("l1", 1, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 3).asDiagonal());
  b.add_joint(joint("j", "base", "l1"));
  std::vector<std::string> logged;
  ModelCheckOptions options;
  options.on_diagnostic = [&](const ModelDiagnostic& d) { logged.push_back(d.to_string()); };
  const Model m = b.build(options);
  ASSERT_EQ(m.diagnostics().size(), 1u);
  EXPECT_EQ(m.diagnostics()[0].kind, ModelDiagnostic::Kind::ImpossibleInertia);
  EXPECT_EQ(m.diagnostics()[0].element, "link 'l1'");
  EXPECT_THAT(m.diagnostics()[0].message, HasSubstr("(1, 1, 3) violate the triangle inequality"));
  EXPECT_EQ(logged, std::vector<std::string>{m.diagnostics()[0].to_string()});
  // The nominal parameters are the file's, unchanged: the prior identification corrects.
  EXPECT_EQ(m.body_parameters(0)[9], 3.0);
  options.strict = true;
  EXPECT_THAT([&] { b.build(options); },
              ::testing::ThrowsMessage<PhysicalConsistencyError>(HasSubstr("triangle inequality")));
}

TEST(ModelBuilder, NegativeAndNonFiniteMassesAreErrorsInEveryMode) {
  for (double mass : {-1e-3, std::nan(""), double(INFINITY)}) {
    ModelBuilder b("p");
    b.add_link("base", 1, Eigen::Vector3d::Zero(), kI);
    b.add_link("l1", mass, Eigen::Vector3d::Zero(), kI);
    b.add_joint(joint("j", "base", "l1"));
    EXPECT_THROW(b.build(), PhysicalConsistencyError) << mass;
    ModelCheckOptions strict;
    strict.strict = true;
    EXPECT_THROW(b.build(strict), PhysicalConsistencyError) << mass;
  }
}

TEST(ModelBuilder, MessagesPrintTheDecidingDigits) {
  // An axis that is nearly, but not exactly, zero-length is refused with its real norm.
  ModelBuilder b("p");
  b.add_link("base", 1, Eigen::Vector3d::Zero(), kI);
  b.add_link("l1", 1, Eigen::Vector3d::Zero(), kI);
  auto j = joint("j", "base", "l1");
  j.axis = Eigen::Vector3d(0, 0, 1.2345678e-7);
  b.add_joint(j);
  EXPECT_THAT([&] { b.build(); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("axis (0, 0, 1.2345678e-07) has no direction (norm 1.2345678e-07)")));
}

}  // namespace
}  // namespace ardl::test
