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

TEST(GainKernels, ColumnDotsAndColumnSumsEqualTheMatrixProducts) {
  std::mt19937 rng(4);
  for (int b : kRows)
    for (int n : kColumns) {
      const Eigen::MatrixXd A = random_matrix(rng, b, n + 1);  // a column beyond n unread
      const Eigen::VectorXd x = random_matrix(rng, b, 1), w = random_matrix(rng, n, 1),
                            y = random_matrix(rng, b, 1);
      Eigen::VectorXd dots = Eigen::VectorXd::Constant(n + 1, 7.0);
      ardl::detail::columns_dot(b, n, A.data(), b, x.data(), dots.data());
      EXPECT_LT(relative_error(dots.head(n), A.leftCols(n).transpose() * x), 1e-14) << b << " x " << n;
      EXPECT_EQ(dots[n], 7.0) << "entries beyond n are not written";
      Eigen::VectorXd sums(b);
      ardl::detail::add_columns_times(b, n, A.data(), b, w.data(), y.data(), sums.data());
      EXPECT_LT(relative_error(sums, y + A.leftCols(n) * w), 1e-14) << b << " x " << n;
    }
}

TEST(GainKernels, SymmetricCrossProductIsTheLowerTriangleOfTheProductMirrored) {
  std::mt19937 rng(8);
  for (int b : kRows)
    for (int n : kColumns) {
      const Eigen::MatrixXd A = random_matrix(rng, b, n + 2), B = random_matrix(rng, b, n + 2);
      Eigen::MatrixXd S = Eigen::MatrixXd::Constant(n, n, 7.0);
      ardl::detail::symmetric_cross_product(b, n, A.data(), b, B.data(), b, S);
      const Eigen::MatrixXd product = A.leftCols(n).transpose() * B.leftCols(n);
      const Eigen::MatrixXd lower = product.triangularView<Eigen::Lower>();
      const Eigen::MatrixXd expected = lower + lower.transpose() - Eigen::MatrixXd(product.diagonal().asDiagonal());
      EXPECT_LT(relative_error(S, expected), 1e-14) << b << " x " << n;
      EXPECT_TRUE(S == S.transpose()) << b << " x " << n << ": bitwise symmetric";
    }
}

TEST(GainKernels, SolveWithTransposedLowerFromTheRightInvertsTheProduct) {
  std::mt19937 rng(6);
  for (int b : kRows)
    for (int n : kColumns) {
      Eigen::MatrixXd L = random_matrix(rng, n, n).triangularView<Eigen::Lower>();
      L.diagonal().array() = L.diagonal().array().abs() + 1.0;
      const Eigen::MatrixXd B = random_matrix(rng, b, n + 2);  // columns beyond n unread
      Eigen::MatrixXd U = Eigen::MatrixXd::Constant(b, n + 1, 7.0);
      Eigen::VectorXd scratch(n);
      ardl::detail::solve_transposed_lower_from_right(b, n, L, B.data(), b, U.data(), b, scratch.data());
      EXPECT_LT(relative_error(U.leftCols(n) * L.transpose(), B.leftCols(n)), 1e-14) << b << " x " << n;
      EXPECT_LT(relative_error(U.leftCols(n), B.leftCols(n) * L.inverse().transpose()), 1e-13) << b << " x " << n;
      EXPECT_TRUE((U.col(n).array() == 7.0).all()) << "columns beyond n are not written";
    }
}

}  // namespace
