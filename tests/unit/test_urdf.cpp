// Loading URDF: the bundled robots, fixed-joint merging, and each documented error.
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

std::string bad(const std::string& name) { return std::string(ARDL_TEST_DATA_DIR) + "/bad/" + name; }

TEST(Urdf, LoadsKukaLwr4) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  EXPECT_EQ(m.name(), "kuka_lwr4");
  EXPECT_EQ(m.nq(), 7);
  EXPECT_EQ(m.nv(), 7);
  EXPECT_EQ(m.base_name(), "lwr_link_0");
  EXPECT_EQ(m.base_mass(), 1.21032454350876);  // <link name="lwr_link_0"><mass>: not in the dynamics
  EXPECT_EQ(m.body(0).name, "lwr_link_1");
  EXPECT_EQ(m.body(6).joint_name, "lwr_joint_7");
  EXPECT_NEAR(m.total_mass(), 12.416003, 1e-6);  // moving mass, models/README.md
  EXPECT_NEAR(m.body(2).limits.upper, 2.9670597283903604, 0);
  EXPECT_EQ(m.body(1).limits.effort, 176.0);
  EXPECT_EQ(m.body(1).dynamics.damping, 0.2);
  EXPECT_EQ(m.body(1).dynamics.friction, 0.3);
  EXPECT_EQ(m.body(1).axis, Eigen::Vector3d(0, -1, 0));
  // The joint model: axis = -e_y, rpy = 0.
  EXPECT_EQ(m.joint_model(1).alignment(), AxisAlignment::Y);
  EXPECT_EQ(m.joint_model(1).axis_sign(), -1.0);
  EXPECT_FALSE(m.joint_model(1).placement_rotates());
  EXPECT_EQ(m.frames().size(), 8u);
  EXPECT_EQ(m.parameter_names()[17], "lwr_link_2.Ixz");
  // Link 7: mass and first moment from the file (COM (0, 0, -0.0158...)).
  const Vector10d p7 = m.body_parameters(6);
  EXPECT_DOUBLE_EQ(p7[0], 0.108688241139613);
  EXPECT_DOUBLE_EQ(p7[3], 0.108688241139613 * -0.015814675599801);
}

TEST(Urdf, LoadsFrankaPanda) {
  const Model m = io::load_urdf(model_path("franka_panda.urdf"));
  EXPECT_EQ(m.nv(), 7);
  EXPECT_NEAR(m.total_mass(), 16.062132, 1e-5);
  // panda_link8 is attached by a fixed joint: merged into link7, kept as a frame.
  EXPECT_FALSE(m.find_body("panda_link8"));
  ASSERT_TRUE(m.find_frame("panda_link8"));
  EXPECT_EQ(m.frames()[m.frame_index("panda_link8")].body, m.body_index("panda_link7"));
}

TEST(Urdf, GeneralAxesAndRotatedPlacementsAreMarked) {
  const Model m = io::load_urdf_string(R"(<robot name="r">
    <link name="base"/>
    <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
      <origin xyz="0 0 0.1" rpy="0.1 0 0"/><axis xyz="0.6 0.8 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/>
      <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  </robot>)");
  EXPECT_EQ(m.joint_model(0).alignment(), AxisAlignment::General);  // (0.6, 0.8, 0)
  EXPECT_TRUE(m.joint_model(0).placement_rotates());
  EXPECT_EQ(m.joint_model(1).alignment(), AxisAlignment::X);
  EXPECT_EQ(m.joint_model(1).axis_sign(), 1.0);
  EXPECT_FALSE(m.joint_model(1).placement_rotates());
}

TEST(Urdf, ChainOfArmsMergesFixedJunctions) {
  const Model m = io::load_urdf(chain_path(3));
  EXPECT_EQ(m.nv(), 21);
  EXPECT_EQ(m.num_bodies(), 21);
  EXPECT_NEAR(m.total_mass(), 12.416003 + 2 * 13.626328, 1e-5);
  // Only the first arm's link 0 is welded to the base; the others ride on the arm before them.
  EXPECT_EQ(m.base_mass(), 1.21032454350876);
  EXPECT_EQ(m.frames()[m.frame_index("a01_lwr_link_0")].body, m.body_index("a00_lwr_link_7"));
}

TEST(Urdf, RotatedInertialFrameIsApplied) {
  // The same body described with a rotated inertial frame and with the rotated tensor.
  const std::string a = R"(<robot name="r"><link name="b"/><link name="l"><inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.5 1.2"/><mass value="2"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
      <joint name="j" type="continuous"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/></joint></robot>)";
  const Model m = io::load_urdf_string(a);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d Ic = R * Eigen::Vector3d(0.05, 0.03, 0.04).asDiagonal() * R.transpose();
  const RigidBodyInertia back = inertia_from_parameters(m.body_parameters(0));
  EXPECT_LT(relative_error(back.inertia_com, Ic), 1e-15);
  EXPECT_LT(relative_error(back.com, Eigen::Vector3d(0.1, 0.2, 0.3)), 1e-15);
}

struct BadCase {
  const char* file;
  const char* message;
  bool physical;  // PhysicalConsistencyError (a ModelError too)
};

class BadUrdf : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadUrdf, RaisesModelErrorNamingFileAndElement) {
  const BadCase c = GetParam();
  const std::string path = bad(c.file);
  ::testing::internal::CaptureStderr();
  try {
    io::load_urdf(path);
    ADD_FAILURE() << "no exception for " << c.file;
  } catch (const PhysicalConsistencyError& e) {
    EXPECT_TRUE(c.physical) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.message));
    EXPECT_EQ(e.file(), path);
  } catch (const ModelError& e) {
    EXPECT_FALSE(c.physical) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.message));
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  // urdfdom's messages are folded into the exception, not printed.
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadUrdf,
    ::testing::Values(
        BadCase{"missing_link.urdf", "link_missing", false},
        BadCase{"negative_mass.urdf", "link 'link2': mass -0.5 is negative", true},
        BadCase{"unknown_joint_type.urdf", "screw", false},
        BadCase{"planar_joint.urdf", "joint 'joint2': joint type 'planar' is not supported", false},
        BadCase{"zero_axis.urdf", "joint 'joint2': axis (0, 0, 0) has no direction (norm 0)", false},
        BadCase{"bad_xml.urdf", "malformed XML", false},
        BadCase{"empty.urdf", "empty.urdf: the file is empty", false},
        BadCase{"duplicate_link.urdf", "link1", false},
        // urdfdom logs these and still returns a model with the inertial zeroed: its own
        // messages are the error.
        BadCase{"nan_mass.urdf", "mass [nan] is not a float", false},
        BadCase{"non_numeric_inertia.urdf", "inertia element ixx is not a valid double", false},
        BadCase{"malformed_inertial_origin.urdf", "Could not parse inertial element for Link [link2]", false},
        BadCase{"inverted_limits.urdf", "lower limit 2 is above upper limit -2", false},
        // Not a tree: refused before urdfdom sees them (it would leak their link graph).
        BadCase{"joint_to_itself.urdf", ":13: joint 'joint2': joint connects link 'link1' to itself", false},
        BadCase{"two_parents.urdf",
                ":19: joint 'joint3': link 'link2' is the child of two joints, 'joint2' (line 15) and this one",
                false},
        BadCase{"joint_cycle.urdf", "the joints form a cycle through link 'link", false},
        BadCase{"mimic_joint.urdf",
                ":25: joint 'finger_joint2': mimic joint (q = 1 q('finger_joint1') + 0): coupled "
                "coordinates are not supported",
                false}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(Urdf, MimicJointsLoadAsIndependentCoordinatesOnRequestWithADiagnostic) {
  ModelCheckOptions options;
  options.mimic_joints = MimicJoints::Independent;
  const Model m = io::load_urdf(bad("mimic_joint.urdf"), options);
  EXPECT_EQ(m.nv(), 2);
  ASSERT_EQ(m.diagnostics().size(), 1u);
  const ModelDiagnostic& d = m.diagnostics()[0];
  EXPECT_EQ(d.kind, ModelDiagnostic::Kind::MimicJoint);
  EXPECT_EQ(d.element, "joint 'finger_joint2'");
  EXPECT_EQ(d.line, 25);
  EXPECT_THAT(d.message, HasSubstr("q = 1 q('finger_joint1') + 0): loaded as an independent coordinate"));
  EXPECT_STREQ(to_string(d.kind), "mimic joint");
}

TEST(Urdf, MimicJointsNamingNoMovingJointAreRefusedUnderEitherPolicy) {
  const std::string head = R"(<robot name="r"><link name="b"/><link name="a"><inertial><mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <link name="c"><inertial><mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="b"/><child link="a"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="c"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/>)";
  ModelCheckOptions independent;
  independent.mimic_joints = MimicJoints::Independent;
  const std::pair<std::string, std::string> cases[] = {
      {R"(<mimic joint="nowhere"/>)", "<mimic> names joint 'nowhere', which does not exist"},
      {R"(<mimic joint="j2"/>)", "<mimic> names the joint itself"},
  };
  for (const auto& [mimic, message] : cases)
    for (const ModelCheckOptions& options : {ModelCheckOptions{}, independent}) {
      try {
        io::load_urdf_string(head + mimic + "</joint></robot>", "m.urdf", options);
        ADD_FAILURE() << "accepted " << mimic;
      } catch (const ModelError& e) {
        EXPECT_THAT(e.what(), HasSubstr("joint 'j2': " + message));
      }
    }
  // A multiplier of 2 and an offset are printed as written; the model is the same tree as
  // without the <mimic> element.
  const Model coupled = io::load_urdf_string(
      head + R"(<mimic joint="j1" multiplier="2" offset="0.5"/></joint></robot>)", "m.urdf", independent);
  EXPECT_THAT(coupled.diagnostics().at(0).message, HasSubstr("q = 2 q('j1') + 0.5"));
  const Model plain = io::load_urdf_string(head + "</joint></robot>");
  EXPECT_EQ(coupled.nv(), plain.nv());
  EXPECT_EQ(coupled.parameters(), plain.parameters());
}

TEST(Urdf, InvalidUtf8IsRefusedWithItsLineUnlessAnotherEncodingIsDeclared) {
  // urdfdom's TinyXML skips the bytes a UTF-8 lead byte announces: 0xf3 here swallows the '<' of
  // the next element, so it would read another tree than the one checked (the fuzzer's finding
  // tests/fuzz/regressions/invalid_utf8_reads_another_tree.urdf, which leaked in urdfdom).
  const std::string body = "<link name=\"base\"/>\n<link name=\"a\"/>\n"
                           "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/></joint>";
  try {
    io::load_urdf_string("<robot name=\"r\">\n<!-- first -->\n<!-- \xf3<x> -->\n" + body + "</robot>", "bytes.urdf");
    ADD_FAILURE() << "invalid UTF-8 accepted";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bytes.urdf:3: malformed XML: byte 0xf3 is not valid UTF-8"));
    EXPECT_EQ(e.line(), 3);
  }
  // Valid UTF-8 (a comment in German) and a declared single-byte encoding both load.
  EXPECT_EQ(io::load_urdf_string("<robot name=\"r\">\n<!-- Gelenk f\xc3\xbcr die Basis -->\n" + body + "</robot>").nv(), 1);
  EXPECT_EQ(io::load_urdf_string("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<robot name=\"r\">\n"
                                 "<!-- Gelenk f\xfcr die Basis -->\n" + body + "</robot>").nv(), 1);
}

TEST(Urdf, ErrorsCarryTheLineOfTheElement) {
  try {
    io::load_urdf(bad("negative_mass.urdf"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 11);  // <link name="link2">
    EXPECT_EQ(e.element(), "link 'link2'");
    EXPECT_THAT(e.what(), HasSubstr("negative_mass.urdf:11: link 'link2'"));
  }
  try {
    io::load_urdf(bad("bad_xml.urdf"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_GT(e.line(), 0);
  }
  // No line is known for an empty file: none is printed.
  try {
    io::load_urdf(bad("empty.urdf"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), -1);
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("empty.urdf:0")));
    EXPECT_THAT(e.what(), HasSubstr("empty.urdf: the file is empty"));
  }
}

TEST(Urdf, MissingFileAndNonUrdfText) {
  EXPECT_THAT([] { io::load_urdf("/nonexistent/robot.urdf"); },
              ::testing::ThrowsMessage<ModelError>(HasSubstr("/nonexistent/robot.urdf: cannot open the file")));
  EXPECT_THROW(io::load_urdf_string("<mujoco/>"), ModelError);
}

}  // namespace
}  // namespace ardl::test
