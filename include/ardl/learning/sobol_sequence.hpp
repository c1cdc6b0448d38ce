// The Sobol' low-discrepancy sequence in Gray-code order, with the direction numbers of Joe & Kuo
// (2008): the centres of the RBF network (docs/algorithms.md §8).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ardl::learning {

/// Points of the Sobol' sequence in [0,1)^d, unscrambled, in Gray-code order (Antonov & Saleev
/// 1979): point n+1 is point n with the direction number of the lowest zero bit of n xor-ed in,
/// so the first 2^m points are those of the natural order, permuted. The first point is the
/// origin. Dimension 1 is the van der Corput sequence in base 2; dimensions 2 to max_dimensions
/// use the primitive polynomials and initial direction numbers of the table new-joe-kuo-6.21201
/// of S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better two-dimensional
/// projections", SIAM J. Sci. Comput. 30(5):2635-2654, 2008 (entered as published data).
/// Coordinates have 32 bits; 2^32 - 1 points can be drawn.
class SobolSequence {
 public:
  /// Number of dimensions the built-in table supports.
  static constexpr int max_dimensions = 40;

  /// The sequence in `dimensions` dimensions, at its first point (the origin).
  /// @throws InvalidArgumentError unless 1 <= dimensions <= max_dimensions.
  explicit SobolSequence(int dimensions);

  /// Number of dimensions.
  int dimensions() const { return dimensions_; }
  /// How many points next() has written since construction or the last restart().
  std::uint64_t index() const { return index_; }

  /// Writes the next point (size dimensions()) and advances. No allocation.
  /// @throws DimensionError for a wrong size; InvalidArgumentError after 2^32 - 1 points.
  void next(Eigen::Ref<Eigen::VectorXd> point);

  /// Back to the first point.
  void restart();

 private:
  int dimensions_;
  std::uint64_t index_ = 0;
  std::vector<std::array<std::uint32_t, 32>> directions_;  // v_i << (32 - i), i = 1..32
  std::vector<std::uint32_t> state_;
};

}  // namespace ardl::learning
