// Poses, velocities, Jacobians and their time derivatives against finite differences.
#include <Eigen/Geometry>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

/// Rotation vector of R (so that R = exp([w]x)), for small rotations.
Eigen::Vector3d log_rotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

class Kinematics : public ::testing::TestWithParam<int> {
 protected:
  static const std::vector<TestRobot>& robots() {
    static const std::vector<TestRobot> r = all_robots();
    return r;
  }
  const Model& model() const { return robots()[GetParam()].model; }
};

TEST_P(Kinematics, JacobianMatchesFiniteDifferencesOfFramePose) {
  const Model& m = model();
  Workspace ws(m);
  std::mt19937 rng(21);
  const double h = 1e-6;
  for (int f = 0; f < static_cast<int>(m.frames().size()); f += 2) {
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv());
    const Pose X0 = frame_pose(m, ws, q, f);
    const Pose Xp = frame_pose(m, ws, q + h * qd, f), Xm = frame_pose(m, ws, q - h * qd, f);
    // World-aligned: angular velocity from dR/dt R^T, linear from dp/dt.
    Eigen::Matrix<double, 6, 1> v_fd;
    v_fd << log_rotation(Xp.rotation * Xm.rotation.transpose()) / (2 * h),
        (Xp.translation - Xm.translation) / (2 * h);
    const Eigen::MatrixXd J = frame_jacobian(m, ws, q, f, ReferenceFrame::LocalWorldAligned);
    EXPECT_LT(relative_error(J * qd, v_fd), 1e-7) << m.frames()[f].name;
    const Motion v = frame_velocity(m, ws, q, qd, f, ReferenceFrame::LocalWorldAligned);
    EXPECT_LT(relative_error(v.vector(), J * qd), 1e-13);
    // Local: the same velocity in the frame's axes.
    const Eigen::MatrixXd JL = frame_jacobian(m, ws, q, f, ReferenceFrame::Local);
    Eigen::Matrix<double, 6, 1> v_local;
    v_local << X0.rotation.transpose() * v_fd.head<3>(), X0.rotation.transpose() * v_fd.tail<3>();
    EXPECT_LT(relative_error(JL * qd, v_local), 1e-7);
    EXPECT_LT(relative_error(frame_velocity(m, ws, q, qd, f).vector(), JL * qd), 1e-13);
  }
}

TEST_P(Kinematics, JacobianTimeDerivativeMatchesFiniteDifferences) {
  const Model& m = model();
  Workspace ws(m);
  std::mt19937 rng(22);
  const double h = 1e-6;
  for (auto ref : {ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned}) {
    for (int f = 1; f < static_cast<int>(m.frames().size()); f += 3) {
      const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv());
      const Eigen::MatrixXd Jp = frame_jacobian(m, ws, q + h * qd, f, ref);
      const Eigen::MatrixXd Jm = frame_jacobian(m, ws, q - h * qd, f, ref);
      const Eigen::MatrixXd Jdot = frame_jacobian_time_derivative(m, ws, q, qd, f, ref);
      EXPECT_LT(relative_error(Jdot, (Jp - Jm) / (2 * h)), 1e-7) << m.frames()[f].name;
    }
  }
}

TEST_P(Kinematics, BodyPosesComposeJointPlacements) {
  // Forward kinematics equals the frame poses of the bodies' own link frames.
  const Model& m = model();
  Workspace ws(m);
  std::mt19937 rng(23);
  const Eigen::VectorXd q = random_configuration(m, rng);
  const std::vector<Pose> poses = forward_kinematics(m, ws, q);
  for (int i = 0; i < m.num_bodies(); ++i) {
    const Pose X = frame_pose(m, ws, q, m.frame_index(m.body(i).name));
    EXPECT_LT(relative_error(X.homogeneous(), poses[i].homogeneous()), 1e-15);
    EXPECT_LT(relative_error(X.rotation.transpose() * X.rotation, Eigen::Matrix3d::Identity()), 1e-14);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, Kinematics, ::testing::Range(0, 7));

TEST(KinematicsLwr4, FlangeAtZeroIsAt1_1785m) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  Workspace ws(m);
  const Pose X = frame_pose(m, ws, Eigen::VectorXd::Zero(7), m.frame_index("lwr_link_7"));
  EXPECT_NEAR(X.translation.z(), 1.1785, 1e-15);
  EXPECT_NEAR(X.translation.head<2>().norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace ardl::test
