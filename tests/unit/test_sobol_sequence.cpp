// The Sobol' sequence: known first points, the stratification of its 1-D projections, distinct
// points, bad input.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "ardl/core/errors.hpp"
#include "ardl/learning/sobol_sequence.hpp"

namespace ardl::test {
namespace {

using learning::SobolSequence;

TEST(SobolSequence, FirstPointsOfDimensionsOneToThree) {
  // Unscrambled Sobol' points in Gray-code order with the Joe & Kuo (2008) direction numbers (the
  // same values as scipy.stats.qmc.Sobol(3, scramble=False)).
  const double expected[8][3] = {{0, 0, 0},           {0.5, 0.5, 0.5},     {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75},  {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125},
                                 {0.625, 0.125, 0.875}, {0.125, 0.625, 0.375}};
  for (int d = 1; d <= 3; ++d) {
    SobolSequence s(d);
    Eigen::VectorXd x(d);
    for (int n = 0; n < 8; ++n) {
      s.next(x);
      for (int i = 0; i < d; ++i) EXPECT_EQ(x[i], expected[n][i]) << "d " << d << " point " << n;
    }
    EXPECT_EQ(s.index(), 8u);
  }
}

TEST(SobolSequence, FortyDimensionsAgainstReferencePoints) {
  // Points 37 and 999 of the 40-dimensional sequence times 1024 (scipy.stats.qmc.Sobol(40,
  // scramble=False), which uses the same published table): exercises every table row.
  const int p37[40] = {944, 656, 592, 944, 784, 304, 176, 816, 624, 176, 16, 80, 592, 880,
                       112, 496, 816, 432, 48, 144, 976, 80, 560, 656, 304, 368, 816, 400,
                       528, 112, 368, 144, 624, 368, 880, 752, 912, 688, 976, 80};
  const int p999[40] = {161, 931, 83, 1013, 991, 865, 879, 729, 833, 647, 23, 453, 485, 969,
                        851, 571, 289, 673, 695, 39, 343, 371, 397, 361, 789, 353, 233, 171,
                        381, 797, 983, 85, 495, 799, 757, 341, 549, 147, 763, 811};
  SobolSequence s(40);
  Eigen::VectorXd x(40);
  for (int n = 0; n < 1000; ++n) {
    s.next(x);
    if (n == 37 || n == 999) {
      const int* ref = n == 37 ? p37 : p999;
      for (int i = 0; i < 40; ++i) EXPECT_EQ(x[i] * 1024.0, ref[i]) << "point " << n << " dim " << i;
    }
  }
}

TEST(SobolSequence, DyadicStratificationOfEveryProjection) {
  // Every block of 2^m consecutive points from the start (m = 1..10) puts exactly one point in
  // each interval [i / 2^m, (i + 1) / 2^m) of every coordinate.
  const int d = SobolSequence::max_dimensions;
  SobolSequence s(d);
  const int total = 1 << 10;
  Eigen::MatrixXd points(d, total);
  Eigen::VectorXd x(d);
  for (int n = 0; n < total; ++n) {
    s.next(x);
    points.col(n) = x;
    for (int i = 0; i < d; ++i) {
      ASSERT_GE(x[i], 0.0);
      ASSERT_LT(x[i], 1.0);
    }
  }
  for (int m = 1; m <= 10; ++m) {
    const int size = 1 << m;
    for (int start = 0; start + size <= total; start += size) {
      for (int i = 0; i < d; ++i) {
        std::vector<int> count(static_cast<std::size_t>(size), 0);
        for (int n = start; n < start + size; ++n) ++count[static_cast<std::size_t>(points(i, n) * size)];
        for (int c : count) ASSERT_EQ(c, 1) << "m " << m << " start " << start << " dim " << i;
      }
    }
  }
}

TEST(SobolSequence, PointsAreDistinctAndRestartRepeats) {
  const int d = 21;
  SobolSequence s(d);
  std::set<std::vector<double>> seen;
  Eigen::VectorXd x(d), first(d);
  for (int n = 0; n < 4096; ++n) {
    s.next(x);
    if (n == 5) first = x;
    EXPECT_TRUE(seen.insert(std::vector<double>(x.data(), x.data() + d)).second) << n;
  }
  s.restart();
  for (int n = 0; n <= 5; ++n) s.next(x);
  EXPECT_EQ(x, first);
}

TEST(SobolSequence, BadInput) {
  EXPECT_THROW(SobolSequence(0), InvalidArgumentError);
  EXPECT_THROW(SobolSequence(SobolSequence::max_dimensions + 1), InvalidArgumentError);
  SobolSequence s(3);
  Eigen::VectorXd x(2);
  EXPECT_THROW(s.next(x), DimensionError);
}

}  // namespace
}  // namespace ardl::test
