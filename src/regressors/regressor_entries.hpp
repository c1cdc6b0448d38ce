// Entry kernels of the regressors. With the joint axes (rows of `axes`) and the body force
// blocks K_i in base coordinates, the block of body i in the row of joint j is axes.row(j) K_i;
// for a chain whose ancestors of body i are the joints 0..i, the rows 0..i of body i's ten
// columns are one (i + 1) x 6 by 6 x 10 product, written in register-sized row blocks.
#pragma once

#include <algorithm>
#include <type_traits>

#include <Eigen/Core>
#ifdef __AVX512F__
#include <immintrin.h>
#endif

#include "../kernels/axis_products.hpp"
#include "../workspace/scratch.hpp"

namespace ardl::detail {

/// Calls f(std::integral_constant<int, m>) for m in [1, 8] (fixed-size kernels for a run-time
/// row count); false for any other m.
template <class F>
inline bool with_row_count(Eigen::Index m, F&& f) {
  switch (m) {
    case 1: f(std::integral_constant<int, 1>{}); return true;
    case 2: f(std::integral_constant<int, 2>{}); return true;
    case 3: f(std::integral_constant<int, 3>{}); return true;
    case 4: f(std::integral_constant<int, 4>{}); return true;
    case 5: f(std::integral_constant<int, 5>{}); return true;
    case 6: f(std::integral_constant<int, 6>{}); return true;
    case 7: f(std::integral_constant<int, 7>{}); return true;
    case 8: f(std::integral_constant<int, 8>{}); return true;
    default: return false;
  }
}

/// Body i's block in s.blocks (a structure of arrays: entry e at K[e * stride]): the four
/// columns m, h (6 entries each) and the moment rows of the six rotational-inertia columns (3
/// entries each; their force rows are zero).
struct BodyBlock {
  BodyBlock(const BodyForceBlocks& b, Eigen::Index i) : K(b.K.data() + i), stride(b.stride) {}
  double operator()(int row, int col) const {
    return col < 4 ? K[(6 * col + row) * stride] : K[(24 + 3 * (col - 4) + row) * stride];
  }
  const double* K;
  Eigen::Index stride;
};

/// Rows [r0, r0 + M) of one body's ten columns (y: their first column, ld: column stride), with
/// the entries of K broadcast straight from the structure of arrays: for the short row runs.
template <int M>
inline void block_rows(const AxisMatrix& axes, Eigen::Index r0, const BodyBlock& K, double* y,
                       Eigen::Index ld) {
  using Column = Eigen::Matrix<double, M, 1>;
  Column a[6];
  for (int k = 0; k < 6; ++k) a[k] = axes.col(k).template segment<M>(r0);
  for (int c = 0; c < 4; ++c)
    Eigen::Map<Column>(y + r0 + c * ld) = a[0] * K(0, c) + a[1] * K(1, c) + a[2] * K(2, c) +
                                          a[3] * K(3, c) + a[4] * K(4, c) + a[5] * K(5, c);
  for (int c = 4; c < 10; ++c)
    Eigen::Map<Column>(y + r0 + c * ld) = a[0] * K(0, c) + a[1] * K(1, c) + a[2] * K(2, c);
}

/// The same block as fixed-size matrices (copied once per body): for runs of 8 rows, where the
/// fixed-size products schedule better than the broadcasts from strided memory.
struct FixedBodyBlock {
  explicit FixedBodyBlock(const BodyBlock& K) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 6; ++r) mass_and_first_moment(r, c) = K(r, c);
    for (int c = 0; c < 6; ++c)
      for (int r = 0; r < 3; ++r) rotational(r, c) = K(r, 4 + c);
  }
  Eigen::Matrix<double, 6, 4> mass_and_first_moment;
  Eigen::Matrix<double, 3, 6> rotational;
};

inline void block_rows8(const AxisMatrix& axes, Eigen::Index r0, const FixedBodyBlock& K,
                        double* y, Eigen::Index ld) {
  const Eigen::Matrix<double, 8, 6> a = axes.block<8, 6>(r0, 0);
  Eigen::Map<Eigen::Matrix<double, 8, 10>, 0, Eigen::OuterStride<>> out(y + r0, Eigen::OuterStride<>(ld));
  out.leftCols<4>().noalias() = a.lazyProduct(K.mass_and_first_moment);
  out.rightCols<6>().noalias() = a.leftCols<3>().lazyProduct(K.rotational);
}

#ifdef __AVX512F__
/// Up to eight rows of one body's ten columns: a[k] holds rows r..r+7 of axis column k (zero
/// where a row does not belong), and `rows` masks the rows stored. Column c goes to y + c ld, or
/// with `columns` to y + columns[c] ld (not computed where columns[c] is -1).
__attribute__((always_inline)) inline void block_columns_avx512(const __m512d (&a)[6],
                                                                const BodyBlock& K, __mmask8 rows,
                                                                double* y, Eigen::Index ld,
                                                                const int* columns = nullptr) {
  for (int c = 0; c < 10; ++c) {
    const int out = columns ? columns[c] : c;
    if (out < 0) continue;
    __m512d v = _mm512_mul_pd(a[0], _mm512_set1_pd(K(0, c)));
    v = _mm512_fmadd_pd(a[1], _mm512_set1_pd(K(1, c)), v);
    v = _mm512_fmadd_pd(a[2], _mm512_set1_pd(K(2, c)), v);
    if (c < 4) {
      v = _mm512_fmadd_pd(a[3], _mm512_set1_pd(K(3, c)), v);
      v = _mm512_fmadd_pd(a[4], _mm512_set1_pd(K(4, c)), v);
      v = _mm512_fmadd_pd(a[5], _mm512_set1_pd(K(5, c)), v);
    }
    _mm512_mask_storeu_pd(y + out * ld, rows, v);
  }
}

/// Rows [r0, r0 + m), m in [1, 8), of one body's ten columns in one masked 8-row block (masked
/// loads do not touch the rows beyond the axes' end).
inline void block_rows_masked(const AxisMatrix& axes, Eigen::Index r0, Eigen::Index m,
                              const BodyBlock& K, double* y, Eigen::Index ld) {
  const __mmask8 rows = static_cast<__mmask8>((1u << m) - 1u);
  __m512d a[6];
  for (int k = 0; k < 6; ++k) a[k] = _mm512_maskz_loadu_pd(rows, axes.col(k).data() + r0);
  block_columns_avx512(a, K, rows, y + r0, ld);
}

#endif

/// Rows [0, rows) of one body's ten columns from the first `rows` axes, and zeros in [rows, nv)
/// unless they are known to be there.
inline void chain_block(const AxisMatrix& axes, Eigen::Index rows, Eigen::Index nv,
                        const BodyBlock& K, double* y, Eigen::Index ld, bool write_zeros) {
  Eigen::Index r0 = 0;
  if (rows >= 8) {
    const FixedBodyBlock fixed(K);
    for (; r0 + 8 <= rows; r0 += 8) block_rows8(axes, r0, fixed, y, ld);
  }
  // The last rows - r0 < 8 rows: one masked block (AVX-512), else fixed-size kernels.
#ifdef __AVX512F__
  if (r0 < rows) block_rows_masked(axes, r0, rows - r0, K, y, ld);
#else
  with_row_count(rows - r0, [&](auto m) { block_rows<decltype(m)::value>(axes, r0, K, y, ld); });
#endif
  if (write_zeros && rows < nv)
    for (int c = 0; c < 10; ++c) std::fill(y + c * ld + rows, y + c * ld + nv, 0.0);
}

/// A whole chain of N <= 8 joints: the axes padded to eight rows and, for body i, rows 0..i of
/// them unmasked, so each body's ten columns are one 8-row product in full SIMD lanes (the rows
/// below i come out as exact zeros, the structural ones). All bodies share the axis vectors, so
/// this needs a quarter of the multiply-adds of per-body row tails. Standard column 10 i + c goes
/// to column 10 i + c of y, or with `columns` to column columns[10 i + c] (none where it is -1).
template <int N>
inline void short_chain(const AxisMatrix& axes, const BodyForceBlocks& blocks, double* y,
                        Eigen::Index ld, const int* columns) {
  using Column = Eigen::Matrix<double, 8, 1>;
  Eigen::Matrix<double, 8, 6> padded = Eigen::Matrix<double, 8, 6>::Zero();
  padded.template topRows<N>() = axes.template topRows<N>();
  alignas(64) static constexpr double kRowsUpTo[8][8] = {
      {1, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 0, 0, 0, 0, 0},
      {1, 1, 1, 1, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 0, 0},
      {1, 1, 1, 1, 1, 1, 1, 0}, {1, 1, 1, 1, 1, 1, 1, 1}};
  for (int i = 0; i < N; ++i) {
    const Eigen::Map<const Column> mask(kRowsUpTo[i]);
    Column a[6];
    for (int k = 0; k < 6; ++k) a[k] = padded.col(k).cwiseProduct(mask);
    const BodyBlock K(blocks, i);
    for (int c = 0; c < 10; ++c) {
      const int out = columns ? columns[10 * i + c] : 10 * i + c;
      if (out < 0) continue;
      const Column v = c < 4 ? Column(a[0] * K(0, c) + a[1] * K(1, c) + a[2] * K(2, c) +
                                      a[3] * K(3, c) + a[4] * K(4, c) + a[5] * K(5, c))
                             : Column(a[0] * K(0, c) + a[1] * K(1, c) + a[2] * K(2, c));
      Eigen::Map<Eigen::Matrix<double, N, 1>>(y + out * ld) = v.template head<N>();
    }
  }
}

#ifdef __AVX512F__
/// short_chain with AVX-512 masked stores: each column's N rows in one store (the portable
/// version above splits a 7-row column into four pieces).
template <int N>
inline void short_chain_avx512(const AxisMatrix& axes, const BodyForceBlocks& blocks, double* y,
                               Eigen::Index ld, const int* columns) {
  constexpr __mmask8 kRows = static_cast<__mmask8>((1u << N) - 1u);
  __m512d padded[6];
  for (int k = 0; k < 6; ++k) padded[k] = _mm512_maskz_loadu_pd(kRows, axes.col(k).data());
  for (int i = 0; i < N; ++i) {
    const __mmask8 upto = static_cast<__mmask8>((2u << i) - 1u);  // rows 0..i
    __m512d a[6];
    for (int k = 0; k < 6; ++k) a[k] = _mm512_maskz_mov_pd(upto, padded[k]);
    if (columns)
      block_columns_avx512(a, BodyBlock(blocks, i), kRows, y, ld, columns + 10 * i);
    else
      block_columns_avx512(a, BodyBlock(blocks, i), kRows, y + 10 * i * ld, ld);
  }
}
#endif

/// short_chain for nv in [1, 8] (columns: as short_chain<N>, or nullptr); false (nothing
/// written) otherwise.
inline bool short_chain(const AxisMatrix& axes, const BodyForceBlocks& blocks, Eigen::Index nv,
                        double* y, Eigen::Index ld, const int* columns = nullptr) {
  return with_row_count(nv, [&](auto n) {
#ifdef __AVX512F__
    short_chain_avx512<decltype(n)::value>(axes, blocks, y, ld, columns);
#else
    short_chain<decltype(n)::value>(axes, blocks, y, ld, columns);
#endif
  });
}

/// One entry: axes.row(r) times column c of K.
inline double block_entry(const AxisMatrix& axes, Eigen::Index r, const BodyBlock& K, int c) {
  double sum = 0.0;
  for (int k = 0; k < (c < 4 ? 6 : 3); ++k) sum += axes(r, k) * K(k, c);
  return sum;
}

}  // namespace ardl::detail
