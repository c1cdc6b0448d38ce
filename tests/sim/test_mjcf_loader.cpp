// MJCF files loaded through MuJoCo's compiler (ardl::sim::load_mjcf): MuJoCo's own M and bias
// forces are the oracle; what ARDL cannot represent is a ModelError naming the element.
#include <cstdio>
#include <fstream>

#include "ardl/sim/mjcf.hpp"
#include "ardl/sim/mujoco_parity.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

/// `xml` written to a file of its own (MuJoCo compiles files).
std::string mjcf_file(const std::string& name, const std::string& xml) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << xml;
  return path;
}

TEST(Mjcf, BundledRobotsMatchMujocoAndTheirUrdf) {
  for (const char* robot : {"kuka_lwr4", "franka_panda"}) {
    const std::string xml = model_path(std::string(robot) + ".xml");
    const Model m = sim::load_mjcf(xml);
    const Model urdf = io::load_urdf(model_path(std::string(robot) + ".urdf"));
    ASSERT_EQ(m.nv(), urdf.nv()) << robot;
    for (int i = 0; i < m.nv(); ++i) EXPECT_EQ(m.body(i).joint_name, urdf.body(i).joint_name);
    EXPECT_EQ(m.lower_position_limits(), urdf.lower_position_limits()) << robot;
    EXPECT_EQ(m.damping(), urdf.damping()) << robot;
    EXPECT_EQ(m.friction(), urdf.friction()) << robot;
    const sim::MujocoParity p = sim::compare_with_mujoco(m, xml, 30);
    EXPECT_LT(p.mass_matrix_error, 1e-12) << robot;
    EXPECT_LT(p.bias_error, 1e-12) << robot;
    // The two files of one robot agree to the digits they are written with.
    const sim::MujocoParity q = sim::compare_with_mujoco(urdf, xml, 30);
    EXPECT_LT(q.mass_matrix_error, 1e-6) << robot;
    std::printf("[ %s ] MJCF model vs MuJoCo: M %.1e, bias %.1e (URDF model: %.1e, %.1e)\n", robot,
                p.mass_matrix_error, p.bias_error, q.mass_matrix_error, q.bias_error);
  }
}

// Joint anchors away from the body origin, two joints in one body (hinge then slide), an
// unlimited hinge, a welded body, inertias MuJoCo infers from geoms, armature, a site.
const char* kTree = R"(<mujoco model="tree">
  <option gravity="0.3 -0.2 -9.81"/>
  <worldbody>
    <body name="a" pos="0.1 0 0.2" quat="0.9 0.1 0.3 0.2">
      <joint name="ja" type="hinge" axis="0.3 0.4 0.8" pos="0.05 -0.02 0.1" range="-2 2" limited="true"
             damping="0.4" frictionloss="0.2" armature="0.05"/>
      <geom type="capsule" size="0.04 0.15" pos="0 0 0.1" density="800"/>
      <body name="b" pos="0 0.1 0.3" euler="0.3 -0.2 0.5">
        <joint name="jb1" type="hinge" axis="1 0 0" pos="0.02 0 0"/>
        <joint name="jb2" type="slide" axis="0 0.6 0.8" pos="0 0.03 0.01" range="-0.1 0.2" limited="true"/>
        <inertial pos="0.01 0.05 0.02" quat="0.8 0.2 0.1 0.3" mass="1.3" diaginertia="0.02 0.015 0.01"/>
        <site name="tool" pos="0.1 0.2 0.05"/>
        <body name="c" pos="0.2 0 0" euler="0.1 0.2 0.3">
          <geom type="box" size="0.05 0.03 0.02" density="1000"/>
        </body>
      </body>
      <body name="d" pos="-0.1 0 0.1">
        <joint name="jd" type="hinge" axis="0 1 0"/>
        <geom type="sphere" size="0.05" pos="0.1 0 0" density="500"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST(Mjcf, TreeWithAnchorsSeveralJointsPerBodyAndGeomInertiasMatchesMujoco) {
  const std::string xml = mjcf_file("mjcf_tree.xml", kTree);
  const Model m = sim::load_mjcf(xml);
  ASSERT_EQ(m.nv(), 4);
  EXPECT_EQ(m.body(0).joint_name, "ja");
  EXPECT_EQ(m.body(0).joint_type, JointType::Revolute);
  EXPECT_EQ(m.body(1).name, "b/jb1");  // the massless link the first of b's joints moves
  EXPECT_EQ(m.body(2).joint_type, JointType::Prismatic);
  EXPECT_EQ(m.body(3).joint_type, JointType::Continuous);
  EXPECT_EQ(m.gravity(), Eigen::Vector3d(0.3, -0.2, -9.81));
  EXPECT_EQ(m.damping()[0], 0.4);
  EXPECT_EQ(m.friction()[0], 0.2);
  EXPECT_EQ(m.armature()[0], 0.05);
  EXPECT_EQ(m.upper_position_limits()[2], 0.2);
  EXPECT_GE(m.frame_index("tool"), 0);
  EXPECT_EQ(m.frames()[m.frame_index("c")].body, m.body_index("b"));  // c is welded to b
  const sim::MujocoParity p = sim::compare_with_mujoco(m, xml, 40, 3);
  EXPECT_LT(p.mass_matrix_error, 1e-12);
  EXPECT_LT(p.bias_error, 1e-12);
  std::printf("[ tree ] MJCF model vs MuJoCo: M %.1e, bias %.1e\n", p.mass_matrix_error, p.bias_error);
}

TEST(Mjcf, WhatArdlCannotRepresentIsAModelErrorNamingTheElement) {
  const std::string body = R"(<body name="a"><joint name="j" axis="0 0 1"/><geom size="0.1"/>
      <body name="b" pos="0 0 0.3"><joint name="k" axis="0 1 0"/><geom size="0.1"/></body></body>)";
  const std::pair<std::string, std::string> cases[] = {
      {"<mujoco><worldbody>" + body + "</worldbody><tendon><fixed name=\"couple\"><joint joint=\"j\" coef=\"1\"/>"
       "<joint joint=\"k\" coef=\"-1\"/></fixed></tendon></mujoco>",
       "tendon 'couple': tendons are not supported"},
      {"<mujoco><worldbody>" + body + "</worldbody><equality><joint name=\"same\" joint1=\"j\" joint2=\"k\"/>"
       "</equality></mujoco>",
       "equality 'same': equality constraints are not supported"},
      {"<mujoco><worldbody><body name=\"f\"><joint name=\"j\" axis=\"0 0 1\"/>", "MuJoCo could not load the file"},
  };
  int k = 0;
  for (const auto& [xml, message] : cases) {
    const std::string path = mjcf_file("mjcf_bad" + std::to_string(k++) + ".xml", xml);
    try {
      sim::load_mjcf(path);
      ADD_FAILURE() << "accepted " << xml;
    } catch (const ModelError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
      EXPECT_EQ(e.file(), path);
    }
  }
  EXPECT_THROW(sim::load_mjcf("/nonexistent/robot.xml"), ModelError);
}

}  // namespace
}  // namespace ardl::test
