#include "ardl/learning/sobol_sequence.hpp"

#include <string>

#include "ardl/core/errors.hpp"

namespace ardl::learning {
namespace {

// One row of new-joe-kuo-6.21201 (Joe & Kuo 2008): degree s of the primitive polynomial, its
// coefficients a (the s - 1 inner bits, highest first) and the initial direction numbers m_1..m_s.
struct DirectionRow {
  int s;
  std::uint32_t a;
  std::uint32_t m[8];
};

// Dimensions 2..40 of new-joe-kuo-6.21201 (published data of Joe & Kuo 2008,
// https://web.maths.unsw.edu.au/~fkuo/sobol/). Dimension 1 has all m_i = 1.
constexpr DirectionRow kJoeKuo[] = {
    {1, 0, {1}},  // d = 2
    {2, 1, {1, 3}},  // d = 3
    {3, 1, {1, 3, 1}},  // d = 4
    {3, 2, {1, 1, 1}},  // d = 5
    {4, 1, {1, 1, 3, 3}},  // d = 6
    {4, 4, {1, 3, 5, 13}},  // d = 7
    {5, 2, {1, 1, 5, 5, 17}},  // d = 8
    {5, 4, {1, 1, 5, 5, 5}},  // d = 9
    {5, 7, {1, 1, 7, 11, 19}},  // d = 10
    {5, 11, {1, 1, 5, 1, 1}},  // d = 11
    {5, 13, {1, 1, 1, 3, 11}},  // d = 12
    {5, 14, {1, 3, 5, 5, 31}},  // d = 13
    {6, 1, {1, 3, 3, 9, 7, 49}},  // d = 14
    {6, 13, {1, 1, 1, 15, 21, 21}},  // d = 15
    {6, 16, {1, 3, 1, 13, 27, 49}},  // d = 16
    {6, 19, {1, 1, 1, 15, 7, 5}},  // d = 17
    {6, 22, {1, 3, 1, 15, 13, 25}},  // d = 18
    {6, 25, {1, 1, 5, 5, 19, 61}},  // d = 19
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},  // d = 20
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},  // d = 21
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},  // d = 22
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},  // d = 23
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},  // d = 24
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},  // d = 25
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},  // d = 26
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},  // d = 27
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},  // d = 28
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},  // d = 29
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},  // d = 30
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},  // d = 31
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},  // d = 32
    {7, 50, {1, 3, 1, 3, 5, 53, 69}},  // d = 33
    {7, 55, {1, 1, 5, 5, 23, 33, 13}},  // d = 34
    {7, 56, {1, 1, 7, 7, 1, 61, 123}},  // d = 35
    {7, 59, {1, 1, 7, 9, 13, 61, 49}},  // d = 36
    {7, 62, {1, 3, 3, 5, 3, 55, 33}},  // d = 37
    {8, 14, {1, 3, 1, 15, 31, 13, 49, 245}},  // d = 38
    {8, 21, {1, 3, 5, 15, 31, 59, 63, 97}},  // d = 39
    {8, 22, {1, 3, 1, 11, 11, 11, 77, 249}},  // d = 40
};
static_assert(sizeof(kJoeKuo) / sizeof(kJoeKuo[0]) == SobolSequence::max_dimensions - 1);

}  // namespace

SobolSequence::SobolSequence(int dimensions) : dimensions_(dimensions) {
  if (dimensions < 1 || dimensions > max_dimensions) {
    throw InvalidArgumentError("SobolSequence: dimensions must be in [1, " +
                               std::to_string(max_dimensions) + "], got " +
                               std::to_string(dimensions));
  }
  directions_.resize(static_cast<std::size_t>(dimensions));
  for (int i = 0; i < 32; ++i) directions_[0][static_cast<std::size_t>(i)] = 1u << (31 - i);
  for (int d = 1; d < dimensions; ++d) {
    const DirectionRow& row = kJoeKuo[d - 1];
    auto& v = directions_[static_cast<std::size_t>(d)];
    const int s = row.s;
    for (int i = 0; i < s && i < 32; ++i) v[static_cast<std::size_t>(i)] = row.m[i] << (31 - i);
    // Bratley & Fox (1988): v_i = v_{i-s} ^ (v_{i-s} >> s) ^ sum_k a_k v_{i-k}.
    for (int i = s; i < 32; ++i) {
      std::uint32_t value = v[static_cast<std::size_t>(i - s)] ^ (v[static_cast<std::size_t>(i - s)] >> s);
      for (int k = 1; k < s; ++k) {
        if ((row.a >> (s - 1 - k)) & 1u) value ^= v[static_cast<std::size_t>(i - k)];
      }
      v[static_cast<std::size_t>(i)] = value;
    }
  }
  state_.assign(static_cast<std::size_t>(dimensions), 0u);
}

void SobolSequence::restart() {
  index_ = 0;
  state_.assign(state_.size(), 0u);
}

void SobolSequence::next(Eigen::Ref<Eigen::VectorXd> point) {
  if (point.size() != dimensions_) {
    throw DimensionError("SobolSequence::next: point must have size " +
                         std::to_string(dimensions_) + ", got " + std::to_string(point.size()));
  }
  if (index_ >= 0xFFFFFFFFull) {
    throw InvalidArgumentError("SobolSequence::next: the 2^32 - 1 points of 32-bit coordinates are used up");
  }
  constexpr double scale = 1.0 / 4294967296.0;
  for (int d = 0; d < dimensions_; ++d) point[d] = scale * state_[static_cast<std::size_t>(d)];
  // Gray code: the next state flips the direction number of the lowest zero bit of the index.
  std::uint64_t n = index_;
  int c = 0;
  while (n & 1u) {
    n >>= 1;
    ++c;
  }
  for (int d = 0; d < dimensions_; ++d) {
    state_[static_cast<std::size_t>(d)] ^= directions_[static_cast<std::size_t>(d)][static_cast<std::size_t>(c)];
  }
  ++index_;
}

}  // namespace ardl::learning
