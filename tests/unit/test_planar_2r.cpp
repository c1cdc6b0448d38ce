// Closed-form planar 2R arm (Spong, Hutchinson & Vidyasagar; Slotine & Li): rods of mass m_i,
// length l_i, COM at l_ci, inertia I_i about the COM; joints about z, gravity along -y.
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

struct Arm2R {
  double m1 = 1.3, m2 = 0.8, l1 = 0.7, lc1 = 0.3, lc2 = 0.25, I1 = 0.06, I2 = 0.03, g0 = 9.81;

  Model model() const {
    // Thin cylinders along x: moments (I_axis_small, I, I) about the COM; the z one is what counts.
    return planar_2r_model({m1, m2, l1, {lc1, 0, 0}, {lc2, 0, 0},
                            Eigen::Vector3d(0.001, I1, I1).asDiagonal(),
                            Eigen::Vector3d(0.001, I2, I2).asDiagonal(), {0, -g0, 0}});
  }
  Eigen::Matrix2d M(const Eigen::Vector2d& q) const {
    const double c2 = std::cos(q[1]);
    const double a = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    const double b = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    const double d = I2 + m2 * lc2 * lc2;
    return (Eigen::Matrix2d() << a, b, b, d).finished();
  }
  // Christoffel form: h = m2 l1 lc2 sin q2.
  Eigen::Matrix2d C(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) const {
    const double h = m2 * l1 * lc2 * std::sin(q[1]);
    return (Eigen::Matrix2d() << -h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], 0).finished();
  }
  Eigen::Vector2d g(const Eigen::Vector2d& q) const {
    const double c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
    return {(m1 * lc1 + m2 * l1) * g0 * c1 + m2 * lc2 * g0 * c12, m2 * lc2 * g0 * c12};
  }
};

TEST(Planar2R, MatchesClosedForm) {
  const Arm2R arm;
  const Model m = arm.model();
  Workspace ws(m);
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d q = random_vector(rng, 2, 3.0), qd = random_vector(rng, 2, 2.0),
                          qdd = random_vector(rng, 2, 2.0);
    const Eigen::Matrix2d M = arm.M(q), C = arm.C(q, qd);
    const Eigen::Vector2d g = arm.g(q);
    EXPECT_LT(relative_error(mass_matrix(m, ws, q), M), 1e-14);
    EXPECT_LT(relative_error(coriolis_matrix(m, ws, q, qd), C), 1e-14);
    EXPECT_LT(relative_error(gravity_torques(m, ws, q), g), 1e-14);
    EXPECT_LT(relative_error(inverse_dynamics(m, ws, q, qd, qdd), M * qdd + C * qd + g), 1e-14);
    EXPECT_LT(relative_error(forward_dynamics(m, ws, q, qd, M * qdd + C * qd + g), qdd), 1e-12);
    EXPECT_NEAR(kinetic_energy(m, ws, q, qd), 0.5 * qd.dot(M * qd), 1e-14);
    // Potential energy: sum m g y_com.
    const double y1 = arm.lc1 * std::sin(q[0]);
    const double y2 = arm.l1 * std::sin(q[0]) + arm.lc2 * std::sin(q[0] + q[1]);
    EXPECT_NEAR(potential_energy(m, ws, q), arm.g0 * (arm.m1 * y1 + arm.m2 * y2), 1e-13);
  }
}

TEST(Planar2R, EndPointJacobianMatchesClosedForm) {
  const Arm2R arm;
  const Model m = arm.model();
  Workspace ws(m);
  const int link2 = m.frame_index("link2");
  const Eigen::Vector2d q(0.4, -1.1);
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s12 = std::sin(q[0] + q[1]),
               c12 = std::cos(q[0] + q[1]);
  const Pose X = frame_pose(m, ws, q, link2);
  EXPECT_NEAR(X.translation.x(), arm.l1 * c1, 1e-15);
  EXPECT_NEAR(X.translation.y(), arm.l1 * s1, 1e-15);
  const Eigen::MatrixXd J = frame_jacobian(m, ws, q, link2, ReferenceFrame::LocalWorldAligned);
  Eigen::MatrixXd J_ref = Eigen::MatrixXd::Zero(6, 2);
  J_ref.row(2) << 1, 1;                  // angular z
  J_ref.row(3) << -arm.l1 * s1, 0;       // origin of link2 is the elbow
  J_ref.row(4) << arm.l1 * c1, 0;
  EXPECT_LT(relative_error(J, J_ref), 1e-15);
  (void)s12;
  (void)c12;
}

}  // namespace
}  // namespace ardl::test
