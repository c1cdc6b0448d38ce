// The joint model (X_J(q) X_T, S, classification) against Eigen's angle-axis rotation, and the
// topology and address arrays the Model computes once at build.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "ardl/model/joint_model.hpp"
#include "ardl/model/model_builder.hpp"

namespace ardl {
namespace {

Transform random_placement(std::mt19937& rng, bool rotates) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d r(u(rng), u(rng), u(rng));
  if (!rotates) return {Eigen::Matrix3d::Identity(), r};
  const Eigen::Quaterniond e = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  return {e.toRotationMatrix(), r};
}

/// X_J(q) X_T from the definition: E = R_J(q)^T E_T, R_J = AngleAxis(q, a); translation r_T.
Transform expected_revolute(const Eigen::Vector3d& a, const Transform& XT, double q) {
  const Eigen::Matrix3d RJ = Eigen::AngleAxisd(q, a).toRotationMatrix();
  return {RJ.transpose() * XT.rotation, XT.translation};
}

TEST(JointModel, RevoluteTransformEqualsAngleAxisForEveryAxisClass) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  std::vector<std::pair<Eigen::Vector3d, AxisAlignment>> axes;
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0})
      axes.push_back({sign * Eigen::Vector3d::Unit(k), static_cast<AxisAlignment>(k)});
  axes.push_back({Eigen::Vector3d(0.6, 0.8, 0.0), AxisAlignment::General});
  axes.push_back({Eigen::Vector3d(1, -2, 3).normalized(), AxisAlignment::General});
  for (const auto& [a, alignment] : axes)
    for (bool rotates : {false, true}) {
      const Transform XT = random_placement(rng, rotates);
      const JointModel J(JointType::Revolute, a, XT, 0, 0);
      EXPECT_EQ(J.alignment(), alignment);
      EXPECT_EQ(J.placement_rotates(), rotates);
      EXPECT_EQ(J.axis_sign(), alignment == AxisAlignment::General ? 1.0 : a.sum());
      for (int trial = 0; trial < 5; ++trial) {
        const double q = angle(rng);
        const Transform X = J.transform(&q);
        const Transform E = expected_revolute(a, XT, q);
        EXPECT_LT((X.rotation - E.rotation).cwiseAbs().maxCoeff(), 4e-16) << a.transpose();
        EXPECT_EQ(X.translation, E.translation);
        // The body axis is fixed by the rotation about it: X maps S to S.
        const Motion S = J.motion_subspace();
        EXPECT_LT((X.apply_inverse(S).angular - XT.apply_inverse(S).angular).norm(), 1e-15);
      }
    }
}

TEST(JointModel, PrismaticTransformTranslatesAlongTheAxisInParentCoordinates) {
  std::mt19937 rng(4);
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(Eigen::Vector3d(1, 2, 2) / 3.0)}) {
    const Transform XT = random_placement(rng, true);
    const JointModel J(JointType::Prismatic, a, XT, 0, 0);
    const double q = 0.37;
    const Transform X = J.transform(&q);
    EXPECT_EQ(X.rotation, XT.rotation);
    EXPECT_LT((X.translation - (XT.translation + XT.rotation.transpose() * (q * a))).norm(), 1e-16);
    const Motion S = J.motion_subspace();
    EXPECT_EQ(S.angular, Eigen::Vector3d::Zero());
    EXPECT_EQ(S.linear, a);
    EXPECT_FALSE(J.rotational());
  }
}

TEST(JointModel, VelocityReadsTheJointsVelocityAddress) {
  const JointModel J(JointType::Continuous, Eigen::Vector3d::UnitY(), Transform{}, 2, 1);
  const double v[3] = {5.0, -2.0, 7.0};
  const Motion vJ = J.velocity(v);
  EXPECT_EQ(vJ.angular, Eigen::Vector3d(0, -2, 0));
  EXPECT_EQ(vJ.linear, Eigen::Vector3d::Zero());
  EXPECT_EQ(J.idx_q(), 2);
  EXPECT_EQ(J.idx_v(), 1);
  EXPECT_EQ(J.nq(), 1);
  EXPECT_EQ(J.nv(), 1);
}

/// base - a - b - c (chain of three), and d, e on a; f fixed to c (merged).
Model branched_model() {
  ModelBuilder b("branched");
  for (const char* link : {"base", "a", "b", "c", "d", "e", "f"})
    b.add_link(link, 1.0, Eigen::Vector3d::Zero(), 0.1 * Eigen::Matrix3d::Identity());
  auto joint = [&](const char* name, JointType type, const char* parent, const char* child) {
    JointSpec j;
    j.name = name, j.type = type, j.parent = parent, j.child = child;
    j.origin.translation = Eigen::Vector3d(0, 0, 0.1);
    b.add_joint(j);
  };
  joint("ja", JointType::Revolute, "base", "a");
  joint("jb", JointType::Prismatic, "a", "b");
  joint("jc", JointType::Continuous, "b", "c");
  joint("jf", JointType::Fixed, "c", "f");
  joint("jd", JointType::Revolute, "a", "d");
  joint("je", JointType::Revolute, "d", "e");
  return b.build();
}

TEST(ModelTopology, ComputedOnceAtBuild) {
  const Model m = branched_model();
  ASSERT_EQ(m.num_bodies(), 5);  // a b c d e (f merged into c)
  EXPECT_EQ(m.parents(), (std::vector<int>{-1, 0, 1, 0, 3}));
  EXPECT_EQ(m.depths(), (std::vector<int>{0, 1, 2, 1, 2}));
  EXPECT_EQ(m.subtree_ends(), (std::vector<int>{5, 3, 3, 5, 5}));
  EXPECT_EQ(m.chain_prefix(), 3);  // a, b, c; d's parent is a
  EXPECT_FALSE(m.is_chain());
  EXPECT_EQ(m.idx_qs(), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(m.idx_vs(), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(m.nqs(), (std::vector<int>(5, 1)));
  EXPECT_EQ(m.nvs(), (std::vector<int>(5, 1)));
  EXPECT_EQ(m.nq(), 5);
  EXPECT_EQ(m.nv(), 5);
  for (int i = 0; i < m.num_bodies(); ++i) {
    EXPECT_EQ(m.joint_model(i).type(), m.body(i).joint_type);
    EXPECT_EQ(m.joint_model(i).axis(), m.body(i).axis);
    EXPECT_EQ(m.parents()[i], m.body(i).parent);
    EXPECT_EQ(m.subtree_ends()[i], m.body(i).subtree_end);
  }
}

TEST(ModelTopology, ASerialChainIsAChain) {
  ModelBuilder b("chain");
  b.add_link("base", 1.0, Eigen::Vector3d::Zero(), 0.1 * Eigen::Matrix3d::Identity());
  for (int i = 0; i < 4; ++i) {
    const std::string link = "l" + std::to_string(i);
    b.add_link(link, 1.0, Eigen::Vector3d::Zero(), 0.1 * Eigen::Matrix3d::Identity());
    JointSpec j;
    j.name = "j" + std::to_string(i);
    j.parent = i == 0 ? "base" : "l" + std::to_string(i - 1);
    j.child = link;
    b.add_joint(j);
  }
  const Model m = b.build();
  EXPECT_TRUE(m.is_chain());
  EXPECT_EQ(m.chain_prefix(), 4);
  EXPECT_EQ(m.depths(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(Model().is_chain());  // no bodies
}

}  // namespace
}  // namespace ardl
