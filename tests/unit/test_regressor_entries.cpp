// The regressor entry kernels (src/regressors/regressor_entries.hpp) against the plain product
// axes.row(j) K_i, for every variant: short chains (portable and, where built, AVX-512), row
// runs of 8 with tails, with and without the structural zeros, and a selection of the columns.
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../../src/regressors/regressor_entries.hpp"

namespace ardl::test {
namespace {

struct Problem {
  Problem(int n, unsigned seed) : axes(n, 6), blocks(n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < 6; ++k) axes(r, k) = u(rng);
    for (int e = 0; e < detail::BodyForceBlocks::kBlockRows; ++e)
      for (int i = 0; i < n; ++i) blocks.K[e * blocks.stride + i] = u(rng);
  }
  /// Entry (j, 10 i + c) of a chain: axes.row(j) K_i for j <= i, else 0.
  Eigen::MatrixXd expected() const {
    const int n = static_cast<int>(axes.rows());
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, 10 * n);
    for (int i = 0; i < n; ++i) {
      const detail::BodyBlock K(blocks, i);
      for (int c = 0; c < 10; ++c)
        for (int j = 0; j <= i; ++j)
          for (int k = 0; k < (c < 4 ? 6 : 3); ++k) Y(j, 10 * i + c) += axes(j, k) * K(k, c);
    }
    return Y;
  }
  detail::AxisMatrix axes;
  detail::BodyForceBlocks blocks;
};

Eigen::MatrixXd nan_matrix(int rows, int cols) {
  return Eigen::MatrixXd::Constant(rows, cols, std::numeric_limits<double>::quiet_NaN());
}

template <int N>
void check_short_chain() {
  const Problem p(N, 100 + N);
  const Eigen::MatrixXd expected = p.expected();
  Eigen::MatrixXd Y = nan_matrix(N, 10 * N);
  detail::short_chain<N>(p.axes, p.blocks, Y.data(), Y.outerStride(), nullptr);
  EXPECT_LT((Y - expected).cwiseAbs().maxCoeff(), 1e-15) << "portable, N = " << N;
  // A selection of the columns in another order (every third one, last first): each lands in
  // its place and nothing else is written.
  std::vector<int> columns(10 * N, -1);
  std::vector<int> kept;
  for (int c = 10 * N - 1; c >= 0; c -= 3) kept.push_back(c);
  for (std::size_t j = 0; j < kept.size(); ++j) columns[kept[j]] = static_cast<int>(j);
  const int k = static_cast<int>(kept.size());
  Eigen::MatrixXd expected_kept(N, k + 1);
  for (int j = 0; j < k; ++j) expected_kept.col(j) = expected.col(kept[j]);
  Eigen::MatrixXd selected = nan_matrix(N, k + 1);
  detail::short_chain<N>(p.axes, p.blocks, selected.data(), selected.outerStride(), columns.data());
  EXPECT_LT((selected.leftCols(k) - expected_kept.leftCols(k)).cwiseAbs().maxCoeff(), 1e-15)
      << "portable, selected columns, N = " << N;
  EXPECT_TRUE(selected.col(k).array().isNaN().all());
#ifdef __AVX512F__
  Y = nan_matrix(N, 10 * N);
  detail::short_chain_avx512<N>(p.axes, p.blocks, Y.data(), Y.outerStride(), nullptr);
  EXPECT_LT((Y - expected).cwiseAbs().maxCoeff(), 1e-15) << "AVX-512, N = " << N;
  selected = nan_matrix(N, k + 1);
  detail::short_chain_avx512<N>(p.axes, p.blocks, selected.data(), selected.outerStride(), columns.data());
  EXPECT_LT((selected.leftCols(k) - expected_kept.leftCols(k)).cwiseAbs().maxCoeff(), 1e-15)
      << "AVX-512, selected columns, N = " << N;
  EXPECT_TRUE(selected.col(k).array().isNaN().all());
#endif
  // Into a block of a taller matrix: nothing outside the block is touched.
  Eigen::MatrixXd tall = nan_matrix(N + 3, 10 * N);
  ASSERT_TRUE(detail::short_chain(p.axes, p.blocks, N, tall.data() + 1, tall.outerStride()));
  EXPECT_LT((tall.middleRows(1, N) - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(tall.row(0).array().isNaN().all() && tall.bottomRows(2).array().isNaN().all());
}

TEST(RegressorEntries, ShortChainsEqualThePlainProduct) {
  check_short_chain<1>();
  check_short_chain<2>();
  check_short_chain<3>();
  check_short_chain<4>();
  check_short_chain<5>();
  check_short_chain<6>();
  check_short_chain<7>();
  check_short_chain<8>();
}

TEST(RegressorEntries, RowRunsEqualThePlainProductWithAndWithoutZeros) {
  for (int n : {9, 16, 23}) {
    const Problem p(n, 200 + n);
    const Eigen::MatrixXd expected = p.expected();
    Eigen::MatrixXd Y = nan_matrix(n, 10 * n);
    for (int i = 0; i < n; ++i)
      detail::chain_block(p.axes, i + 1, n, detail::BodyBlock(p.blocks, i), Y.col(10 * i).data(),
                          Y.outerStride(), true);
    EXPECT_LT((Y - expected).cwiseAbs().maxCoeff(), 1e-15) << n;
    Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(n, 10 * n);
    for (int i = 0; i < n; ++i)
      detail::chain_block(p.axes, i + 1, n, detail::BodyBlock(p.blocks, i), Z.col(10 * i).data(),
                          Z.outerStride(), false);
    EXPECT_LT((Z - expected).cwiseAbs().maxCoeff(), 1e-15) << n;
  }
}

}  // namespace
}  // namespace ardl::test
