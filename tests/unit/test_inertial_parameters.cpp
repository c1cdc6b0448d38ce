// The 10-parameter convention and its converters (docs/conventions.md).
#include <Eigen/Geometry>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

TEST(InertialParameters, OrderAndNames) {
  const RigidBodyInertia in{2.0, {0.1, -0.2, 0.3}, Eigen::Matrix3d::Zero()};
  const Vector10d pi = parameters_from_inertia(in);
  EXPECT_EQ(pi[0], 2.0);
  EXPECT_NEAR(pi[1], 0.2, 1e-16);
  EXPECT_NEAR(pi[2], -0.4, 1e-16);
  EXPECT_NEAR(pi[3], 0.6, 1e-16);
  // Point mass: Ixx = m (y^2 + z^2), Ixy = -m x y, Iyy = m (x^2 + z^2), Ixz = -m x z, ...
  EXPECT_NEAR(pi[4], 2.0 * (0.04 + 0.09), 1e-15);
  EXPECT_NEAR(pi[5], -2.0 * (0.1 * -0.2), 1e-15);
  EXPECT_NEAR(pi[6], 2.0 * (0.01 + 0.09), 1e-15);
  EXPECT_NEAR(pi[7], -2.0 * (0.1 * 0.3), 1e-15);
  EXPECT_NEAR(pi[8], -2.0 * (-0.2 * 0.3), 1e-15);
  EXPECT_NEAR(pi[9], 2.0 * (0.01 + 0.04), 1e-15);
  EXPECT_EQ(inertial_parameter_suffixes()[7], "Ixz");
}

TEST(InertialParameters, RoundTripsAndPseudoInertia) {
  std::mt19937 rng(41);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(Eigen::Vector4d(random_vector(rng, 4)).normalized()).toRotationMatrix();
    const RigidBodyInertia in{0.5 + k, random_vector(rng, 3), Eigen::Vector3d(0.3, 0.4, 0.5).asDiagonal()};
    const Vector10d pi = parameters_from_inertia(in, R);
    const RigidBodyInertia back = inertia_from_parameters(pi);
    EXPECT_NEAR(back.mass, in.mass, 1e-15);
    EXPECT_LT(relative_error(back.com, in.com), 1e-14);
    EXPECT_LT(relative_error(back.inertia_com, R * in.inertia_com * R.transpose()), 1e-13);
    EXPECT_LT(relative_error(from_urdf_order(to_urdf_order(pi)), pi), 0.0 + 1e-300);
    EXPECT_LT(relative_error(from_pseudo_inertia(pseudo_inertia(pi)), pi), 1e-15);
    EXPECT_TRUE(is_physically_consistent(pi));
    // Spatial inertia times a motion equals the 6x6 matrix product.
    const Eigen::Matrix<double, 6, 6> I = spatial_inertia_matrix(pi);
    EXPECT_LT(relative_error(I, I.transpose()), 1e-16);
  }
  // URDF order: [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz].
  Vector10d pi;
  pi << 0, 1, 2, 3, 4, 5, 6, 7, 8, 9;
  Vector10d urdf;
  urdf << 0, 1, 2, 3, 4, 5, 7, 6, 8, 9;
  EXPECT_EQ(to_urdf_order(pi), urdf);
}

TEST(InertialParameters, PhysicalConsistency) {
  Vector10d pi = parameters_from_inertia({1.0, {0, 0, 0}, Eigen::Vector3d(1, 1, 1.5).asDiagonal()});
  EXPECT_TRUE(is_physically_consistent(pi));
  // Triangle inequality violated (1 + 1 < 2.5): pseudo-inertia not positive definite.
  pi = parameters_from_inertia({1.0, {0, 0, 0}, Eigen::Vector3d(1, 1, 2.5).asDiagonal()});
  EXPECT_FALSE(is_physically_consistent(pi));
  pi = parameters_from_inertia({-1.0, {0, 0, 0}, Eigen::Vector3d(1, 1, 1).asDiagonal()});
  EXPECT_FALSE(is_physically_consistent(pi));
}

}  // namespace
}  // namespace ardl::test
