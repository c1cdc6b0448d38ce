// Spatial algebra against its 6x6 matrix definitions (docs/algorithms.md §1.1).
#include <Eigen/Geometry>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

Matrix6d crm(const Vector6d& v) {
  Matrix6d X;
  X << skew(v.head<3>()), Eigen::Matrix3d::Zero(), skew(v.tail<3>()), skew(v.head<3>());
  return X;
}

Transform random_transform(std::mt19937& rng) {
  const Eigen::Quaterniond q(Eigen::Vector4d(random_vector(rng, 4)).normalized());
  return {q.toRotationMatrix(), random_vector(rng, 3)};
}

TEST(Spatial, TransformOperationsMatchMatrices) {
  std::mt19937 rng(31);
  for (int k = 0; k < 20; ++k) {
    const Transform X = random_transform(rng), Y = random_transform(rng);
    const Vector6d m = random_vector(rng, 6), f = random_vector(rng, 6);
    const Matrix6d Xm = X.matrix();
    EXPECT_LT(relative_error(X.apply(Motion::from_vector(m)).vector(), Xm * m), 1e-15);
    EXPECT_LT(relative_error(X.apply(Force::from_vector(f)).vector(), Xm.inverse().transpose() * f), 1e-14);
    EXPECT_LT(relative_error(X.apply_transpose(Force::from_vector(f)).vector(), Xm.transpose() * f), 1e-15);
    EXPECT_LT(relative_error(X.apply_inverse(Motion::from_vector(m)).vector(), Xm.inverse() * m), 1e-14);
    EXPECT_LT(relative_error((X * Y).matrix(), Xm * Y.matrix()), 1e-14);
    EXPECT_LT(relative_error(X.inverse().matrix(), Xm.inverse()), 1e-14);
    // Cross products: v x m = crm(v) m, v x* f = -crm(v)^T f; power is invariant.
    EXPECT_LT(relative_error(cross(Motion::from_vector(m), Motion::from_vector(f)).vector(), crm(m) * f), 1e-15);
    EXPECT_LT(relative_error(cross(Motion::from_vector(m), Force::from_vector(f)).vector(),
                             -crm(m).transpose() * f), 1e-15);
    EXPECT_NEAR(dot(X.apply(Motion::from_vector(m)), X.apply(Force::from_vector(f))), m.dot(f), 1e-13);
  }
}

TEST(Spatial, ParametersTransformLikeSpatialInertia) {
  // transform_parameters(F in B, pi_F) = X^T I_F X with X = F_X_B.
  std::mt19937 rng(32);
  for (int k = 0; k < 10; ++k) {
    const Transform X = random_transform(rng);
    const Vector10d pi = parameters_from_inertia({1.7, random_vector(rng, 3), Eigen::Vector3d(0.2, 0.3, 0.4).asDiagonal()});
    const Pose F_in_B{X.rotation.transpose(), X.translation};
    const Vector10d pB = transform_parameters(F_in_B.rotation, F_in_B.translation, pi);
    EXPECT_LT(relative_error(spatial_inertia_matrix(pB),
                             X.matrix().transpose() * spatial_inertia_matrix(pi) * X.matrix()), 1e-14);
  }
}

}  // namespace
}  // namespace ardl::test
