// The composite gain update's kernels (src/control/gain_kernels.hpp) against Eigen's plain
// products, over sizes that reach every path: fewer than 8 rows (one row at a time), whole
// packets, an overlapping last packet, column blocks narrower than 8, and the downdate's lower
// triangle with its copy onto the upper one, and the downdate fused with the next product.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "../../src/control/gain_kernels.hpp"

namespace {

Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return u(rng); });
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

constexpr int kRows[] = {1, 3, 7, 8, 13, 16, 43, 70};
constexpr int kColumns[] = {1, 2, 5, 7, 8, 9, 12, 17};

TEST(GainKernels, ThinProductEqualsTheMatrixProduct) {
  std::mt19937 rng(3);
  for (int b : kRows)
    for (int n : kColumns) {
      const Eigen::MatrixXd P = random_matrix(rng, b, b), X = random_matrix(rng, b, n + 1);
      Eigen::MatrixXd Y = Eigen::MatrixXd::Constant(b, n + 1, 7.0);
      ardl::detail::thin_product(P, X, n, Y);
      EXPECT_LT(relative_error(Y.leftCols(n), P * X.leftCols(n)), 1e-14) << b << " x " << n;
      EXPECT_TRUE((Y.col(n).array() == 7.0).all()) << "columns beyond n are not written";
    }
}

TEST(GainKernels, SmallRightProductEqualsTheMatrixProduct) {
  std::mt19937 rng(4);
  for (int b : kRows)
    for (int n : kColumns) {
      const Eigen::MatrixXd U = random_matrix(rng, b, n + 2), T = random_matrix(rng, n, n);
      Eigen::MatrixXd V(b, n);
      ardl::detail::small_right_product(U, T, V);
      EXPECT_LT(relative_error(V, U.leftCols(n) * T), 1e-14) << b << " x " << n;
    }
}

TEST(GainKernels, DowndateEqualsTheFormulaAndStaysExactlySymmetric) {
  std::mt19937 rng(5);
  for (int b : kRows)
    for (int n : kColumns) {
      const Eigen::MatrixXd A = random_matrix(rng, b, b);
      Eigen::MatrixXd P = A * A.transpose() + Eigen::MatrixXd::Identity(b, b);
      P = (0.5 * (P + P.transpose())).eval();
      const Eigen::MatrixXd U = 0.3 * random_matrix(rng, b, n);
      const double scale = 1.0 / 0.999;
      const Eigen::MatrixXd expected = scale * (P - U * U.transpose());
      for (int step = 0; step < 3; ++step) ardl::detail::scaled_downdate(P, U, step == 0 ? scale : 1.0);
      const Eigen::MatrixXd expected3 = expected - 2.0 * U * U.transpose();
      EXPECT_LT(relative_error(P, expected3), 1e-13) << b << " x " << n;
      EXPECT_TRUE(P == P.transpose()) << b << " x " << n << ": bitwise symmetric";
    }
}

TEST(GainKernels, FusedDowndateAndProductEqualTheTwoPassesBitForBit) {
  std::mt19937 rng(7);
  for (int b : kRows)
    for (int n = 1; n <= ardl::detail::kFusedDowndateColumns; ++n) {
      const Eigen::MatrixXd A = random_matrix(rng, b, b);
      Eigen::MatrixXd P = A * A.transpose() + Eigen::MatrixXd::Identity(b, b);
      P = (0.5 * (P + P.transpose())).eval();
      const Eigen::MatrixXd U = 0.3 * random_matrix(rng, b, n + 1);  // a column beyond n unread
      const Eigen::MatrixXd X = random_matrix(rng, b, n + 2);
      const double scale = 1.0 / 0.999;
      const Eigen::MatrixXd expected_P = scale * (P - U.leftCols(n) * U.leftCols(n).transpose());
      Eigen::MatrixXd P_two = P, Y_two(b, n + 2);
      ardl::detail::scaled_downdate(P_two, U.leftCols(n).eval(), scale);
      ardl::detail::thin_product(P_two, X, n + 2, Y_two);
      Eigen::MatrixXd Y = Eigen::MatrixXd::Constant(b, n + 2, 7.0);
      ardl::detail::downdate_then_multiply(P, U, n, scale, X, Y);
      EXPECT_TRUE(P == P_two) << b << " x " << n << ": the downdate of scaled_downdate";
      EXPECT_TRUE(Y == Y_two) << b << " x " << n << ": the product of thin_product";
      EXPECT_TRUE(P == P.transpose()) << b << " x " << n << ": bitwise symmetric";
      EXPECT_LT(relative_error(P, expected_P), 1e-13) << b << " x " << n;
      EXPECT_LT(relative_error(Y, expected_P * X), 1e-13) << b << " x " << n;
    }
}

TEST(GainKernels, InverseTransposeOfLowerEqualsTheInverse) {
  std::mt19937 rng(6);
  for (int n : kColumns) {
    Eigen::MatrixXd L = random_matrix(rng, n, n).triangularView<Eigen::Lower>();
    L.diagonal().array() = L.diagonal().array().abs() + 1.0;
    Eigen::MatrixXd T(n, n);
    ardl::detail::inverse_transpose_of_lower(L, T);
    EXPECT_LT(relative_error(T, L.inverse().transpose()), 1e-13) << n;
  }
}

}  // namespace
