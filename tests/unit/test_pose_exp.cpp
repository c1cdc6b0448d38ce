// SE(3)'s exponential, logarithm and right Jacobian (ardl/spatial/pose_exp.hpp) against
// independent oracles: Eigen's matrix exponential of the 4 x 4 twist matrix, the inverse
// identities, and central finite differences of the defining relations, over every branch of
// the coefficients (zero, small angles on both sides of each series threshold, up to near pi).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <unsupported/Eigen/MatrixFunctions>

#include "support/test_helpers.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/spatial/pose_exp.hpp"

namespace {

using ardl::test::central_difference;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Vector6d as_vector(const ardl::Motion& m) {
  Vector6d v;
  v << m.angular, m.linear;
  return v;
}

ardl::Motion as_motion(const Vector6d& v) { return {v.head<3>(), v.tail<3>()}; }

std::vector<ardl::Motion> sample_twists() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ardl::Motion> out{ardl::Motion{}};
  for (double theta : {0.0, 1e-9, 0.99e-2, 1.01e-2, 0.1999, 0.2001, 0.4999, 0.5001, 1.5, 2.5, 3.0})
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      out.push_back({theta * a, 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng))});
    }
  return out;
}

Eigen::Matrix4d twist_matrix(const ardl::Motion& xi) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  X.topLeftCorner<3, 3>() = ardl::skew(xi.angular);
  X.topRightCorner<3, 1>() = xi.linear;
  return X;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(PoseExp, ExponentialEqualsTheMatrixExponential) {
  for (const ardl::Motion& xi : sample_twists()) {
    const Eigen::Matrix4d expected = twist_matrix(xi).exp();
    EXPECT_LT(max_abs(ardl::pose_exp(xi).homogeneous() - expected), 4e-15) << as_vector(xi).transpose();
  }
}

TEST(PoseExp, LogarithmInvertsTheExponentialBelowPi) {
  for (const ardl::Motion& xi : sample_twists()) {
    const ardl::Motion back = ardl::pose_log(ardl::pose_exp(xi));
    EXPECT_LT(max_abs(as_vector(back) - as_vector(xi)), 4e-15) << as_vector(xi).transpose();
  }
  const ardl::Pose T = ardl::pose_exp({Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(1.0, 2.0, 3.0)});
  const ardl::Pose identity = T * T.inverse();
  EXPECT_LT(max_abs(identity.homogeneous() - Eigen::Matrix4d::Identity()), 1e-15);
}

TEST(PoseExp, RightJacobianIsTheDerivativeOfTheExponentialInTheBodyFrame) {
  for (const ardl::Motion& xi : sample_twists()) {
    const ardl::Pose T_inverse = ardl::pose_exp(xi).inverse();
    const Matrix6d fd = central_difference(
        [&](const Vector6d& x) { return as_vector(ardl::pose_log(T_inverse * ardl::pose_exp(as_motion(x)))); },
        as_vector(xi), 1e-6);
    const Matrix6d Jr = ardl::pose_right_jacobian(xi);
    EXPECT_LT(max_abs(Jr - fd), 1e-8) << as_vector(xi).transpose();
    const ardl::Pose T = ardl::pose_exp(xi);
    const Matrix6d fd_inverse = central_difference(
        [&](const Vector6d& d) { return as_vector(ardl::pose_log(T * ardl::pose_exp(as_motion(d)))); },
        Vector6d::Zero(), 1e-6);
    const Matrix6d Jr_inverse = ardl::pose_right_jacobian_inverse(xi);
    EXPECT_LT(max_abs(Jr_inverse - fd_inverse), 1e-7) << as_vector(xi).transpose();
    EXPECT_LT(max_abs(Jr * Jr_inverse - Matrix6d::Identity()), 1e-14) << as_vector(xi).transpose();
  }
}

TEST(PoseExp, JacobianSeriesAndClosedFormsAgreeAtTheirThresholds) {
  const Eigen::Vector3d a = Eigen::Vector3d(0.3, 0.4, -0.5).normalized(), v(1.0, -2.0, 0.5);
  for (double theta : {1e-2, 0.2, 0.5}) {
    const ardl::Motion below{std::nextafter(theta, 0.0) * a, v}, above{theta * a, v};
    EXPECT_LT(max_abs(ardl::pose_right_jacobian(below) - ardl::pose_right_jacobian(above)), 5e-15) << theta;
    EXPECT_LT(max_abs(ardl::pose_right_jacobian_inverse(below) - ardl::pose_right_jacobian_inverse(above)), 5e-15)
        << theta;
  }
}

TEST(PoseExp, BadInputsAreTypedErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ardl::pose_exp({Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero()}), ardl::NonFiniteError);
  EXPECT_THROW(ardl::pose_right_jacobian({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, INFINITY, 0)}),
               ardl::NonFiniteError);
  ardl::Pose T;
  T.translation.x() = nan;
  EXPECT_THROW(ardl::pose_log(T), ardl::NonFiniteError);
  T.translation.x() = 0.0;
  T.rotation *= 1.01;
  EXPECT_THROW(ardl::pose_log(T), ardl::InvalidArgumentError);
  EXPECT_THROW(ardl::pose_right_jacobian_inverse({Eigen::Vector3d(0, 0, 7.0), Eigen::Vector3d::Zero()}),
               ardl::InvalidArgumentError);
}

}  // namespace
