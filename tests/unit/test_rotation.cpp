// SO(3)'s exponential, logarithm and right Jacobian (ardl/spatial/rotation.hpp) against
// independent oracles: Eigen's angle-axis rotation, the inverse identities, and central finite
// differences of the defining relations; at small angles (the series branches), near pi, and
// with the quaternion's sign flipped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "support/test_helpers.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/spatial/rotation.hpp"

namespace {

using ardl::test::central_difference;
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Rotation vectors over every branch: zero, tiny, the series thresholds from both sides,
/// ordinary angles, and angles just below pi.
std::vector<Vector3d> sample_vectors() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vector3d> out{Vector3d::Zero()};
  for (double theta : {1e-12, 1e-7, 0.99e-4, 1.01e-4, 0.99e-2, 1.01e-2, 0.3, 1.0, 2.0, 3.0,
                       M_PI - 1e-6, M_PI - 1e-9})
    for (int k = 0; k < 4; ++k) {
      Vector3d a(u(rng), u(rng), u(rng));
      out.push_back(theta * a.normalized());
    }
  return out;
}

Matrix3d angle_axis(const Vector3d& w) {
  const double theta = w.norm();
  if (theta == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

TEST(Rotation, ExponentialEqualsTheAngleAxisRotation) {
  for (const Vector3d& w : sample_vectors()) {
    EXPECT_LT((ardl::rotation_exp(w) - angle_axis(w)).cwiseAbs().maxCoeff(), 2e-15) << w.transpose();
    const Eigen::Quaterniond q = ardl::quaternion_exp(w);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << w.transpose();
    EXPECT_LT((q.toRotationMatrix() - angle_axis(w)).cwiseAbs().maxCoeff(), 2e-15) << w.transpose();
  }
}

TEST(Rotation, LogarithmInvertsTheExponentialBelowPi) {
  for (const Vector3d& w : sample_vectors()) {
    const double scale = std::max(1.0, w.norm());
    EXPECT_LT((ardl::rotation_log(ardl::rotation_exp(w)) - w).norm(), 2e-15 * scale)
        << w.transpose();
    const Eigen::Quaterniond q = ardl::quaternion_exp(w);
    EXPECT_LT((ardl::quaternion_log(q) - w).norm(), 2e-15 * scale) << w.transpose();
    // -q is the same rotation: the same logarithm.
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_LT((ardl::quaternion_log(minus_q) - w).norm(), 2e-15 * scale) << w.transpose();
  }
}

TEST(Rotation, LogarithmAtAndPastPiIsTheShorterRotation) {
  const Vector3d a = Vector3d(1.0, -2.0, 0.5).normalized();
  // Exactly pi: either axis sign; the exponential gives R back.
  const Matrix3d R = angle_axis(M_PI * a);
  const Vector3d w = ardl::rotation_log(R);
  EXPECT_NEAR(w.norm(), M_PI, 2e-15);
  EXPECT_LT((ardl::rotation_exp(w) - R).cwiseAbs().maxCoeff(), 2e-15);
  // Past pi the logarithm is the rotation the other way round, of 2 pi - theta.
  for (double theta : {M_PI + 1e-9, M_PI + 0.5, 2.0 * M_PI - 0.1}) {
    const Vector3d expected = -(2.0 * M_PI - theta) * a;
    EXPECT_LT((ardl::rotation_log(angle_axis(theta * a)) - expected).norm(), 1e-14) << theta;
    EXPECT_LT((ardl::quaternion_log(ardl::quaternion_exp(theta * a)) - expected).norm(), 1e-14) << theta;
  }
}

TEST(Rotation, RightJacobianIsTheDerivativeOfTheExponentialInTheBodyFrame) {
  for (const Vector3d& w : sample_vectors()) {
    if (w.norm() > 3.0) continue;  // the difference below crosses pi
    const Matrix3d R = ardl::rotation_exp(w);
    // exp(w + dw) = exp(w) exp(J_r dw): J_r = d/d(dw) log(R^T exp(w + dw)).
    const Matrix3d fd = central_difference(
        [&](const Vector3d& x) { return ardl::rotation_log(R.transpose() * ardl::rotation_exp(x)); }, w, 1e-6);
    const Matrix3d Jr = ardl::rotation_right_jacobian(w);
    EXPECT_LT((Jr - fd).cwiseAbs().maxCoeff(), 2e-9) << w.transpose();
    // The inverse: d/dd log(exp(w) exp(d)) at d = 0, and J_r J_r^-1 = 1.
    const Matrix3d fd_inverse = central_difference(
        [&](const Vector3d& d) { return ardl::rotation_log(R * ardl::rotation_exp(d)); }, Vector3d::Zero(), 1e-6);
    const Matrix3d Jr_inverse = ardl::rotation_right_jacobian_inverse(w);
    EXPECT_LT((Jr_inverse - fd_inverse).cwiseAbs().maxCoeff(), 2e-8) << w.transpose();
    EXPECT_LT((Jr * Jr_inverse - Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14) << w.transpose();
  }
}

TEST(Rotation, JacobianSeriesAndClosedFormsAgreeAtTheirThresholds) {
  const Vector3d a = Vector3d(0.3, 0.4, -0.5).normalized();
  for (double theta : {1e-2, 1e-4}) {
    const Vector3d below = std::nextafter(theta, 0.0) * a, above = theta * a;
    EXPECT_LT((ardl::rotation_right_jacobian(below) - ardl::rotation_right_jacobian(above)).cwiseAbs().maxCoeff(), 2e-15);
    EXPECT_LT((ardl::rotation_right_jacobian_inverse(below) - ardl::rotation_right_jacobian_inverse(above)).cwiseAbs().maxCoeff(), 2e-15);
    EXPECT_LT((ardl::rotation_exp(below) - ardl::rotation_exp(above)).cwiseAbs().maxCoeff(), 2e-15);
  }
}

TEST(Rotation, BadInputsAreTypedErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ardl::rotation_exp(Vector3d(0.0, nan, 0.0)), ardl::NonFiniteError);
  EXPECT_THROW(ardl::quaternion_exp(Vector3d(INFINITY, 0.0, 0.0)), ardl::NonFiniteError);
  EXPECT_THROW(ardl::rotation_right_jacobian(Vector3d(nan, 0.0, 0.0)), ardl::NonFiniteError);
  EXPECT_THROW(ardl::rotation_log(Matrix3d::Constant(nan)), ardl::NonFiniteError);
  EXPECT_THROW(ardl::quaternion_log(Eigen::Quaterniond(nan, 0.0, 0.0, 0.0)), ardl::NonFiniteError);
  // Not unit, not a rotation (scaled, a reflection), J_r^-1 at its singularity.
  try {
    ardl::quaternion_log(Eigen::Quaterniond(1.0, 0.0, 0.0, 1e-4));
    FAIL() << "a non-unit quaternion was accepted";
  } catch (const ardl::InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("|q| is 1.000000005"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ardl::quaternion_log(Eigen::Quaterniond(1.0 + 1e-10, 0.0, 0.0, 0.0)));
  EXPECT_THROW(ardl::rotation_log(1.001 * Matrix3d::Identity()), ardl::InvalidArgumentError);
  EXPECT_THROW(ardl::rotation_log(Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal().toDenseMatrix()),
               ardl::InvalidArgumentError);
  EXPECT_THROW(ardl::rotation_right_jacobian_inverse(Vector3d(2.0 * M_PI, 0.0, 0.0)),
               ardl::InvalidArgumentError);
}

}  // namespace
