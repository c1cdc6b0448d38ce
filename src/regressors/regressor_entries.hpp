// Entry kernels of the regressors. With the joint axes (rows of `axes`) and the body force
// blocks K_i in base coordinates, the block of body i in the row of joint j is axes.row(j) K_i;
// for a chain whose ancestors of body i are the joints 0..i, the rows 0..i of body i's ten
// columns are one (i + 1) x 6 by 6 x 10 product, written in register-sized row blocks.
#pragma once

#include <algorithm>
#include <type_traits>

#include <Eigen/Core>

#include "../detail/axis_products.hpp"
#include "../detail/scratch.hpp"

namespace ardl::detail {

/// Body i's block, copied out of s.blocks (a structure of arrays) into fixed-size matrices: the
/// four columns m, h (6 x 4) and the moment rows of the six rotational-inertia columns (3 x 6;
/// their force rows are zero).
struct BodyBlock {
  BodyBlock(const BodyForceBlocks& b, Eigen::Index i) {
    using Stride = Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>;
    mass_and_first_moment = Eigen::Map<const Eigen::Matrix<double, 6, 4>, 0, Stride>(
        b.K.data() + i, Stride(6 * b.stride, b.stride));
    rotational = Eigen::Map<const Eigen::Matrix<double, 3, 6>, 0, Stride>(
        b.K.data() + 24 * b.stride + i, Stride(3 * b.stride, b.stride));
  }
  Eigen::Matrix<double, 6, 4> mass_and_first_moment;
  Eigen::Matrix<double, 3, 6> rotational;
};

/// Rows [r0, r0 + M) of one body's ten columns (y: their first column, ld: column stride).
template <int M>
inline void block_rows(const AxisMatrix& axes, Eigen::Index r0, const BodyBlock& K, double* y,
                       Eigen::Index ld) {
  const Eigen::Matrix<double, M, 6> a = axes.template block<M, 6>(r0, 0);
  // One row is a row vector, which Eigen stores row-major: its column stride is the inner one.
  using Stride = std::conditional_t<M == 1, Eigen::InnerStride<>, Eigen::OuterStride<>>;
  Eigen::Map<Eigen::Matrix<double, M, 10>, 0, Stride> out(y + r0, Stride(ld));
  out.template leftCols<4>().noalias() = a.lazyProduct(K.mass_and_first_moment);
  out.template rightCols<6>().noalias() = a.template leftCols<3>().lazyProduct(K.rotational);
}

/// Rows [0, rows) of one body's ten columns from the first `rows` axes, and zeros in [rows, nv)
/// unless they are known to be there.
inline void chain_block(const AxisMatrix& axes, Eigen::Index rows, Eigen::Index nv,
                        const BodyBlock& K, double* y, Eigen::Index ld, bool write_zeros) {
  Eigen::Index r0 = 0;
  for (; r0 + 8 <= rows; r0 += 8) block_rows<8>(axes, r0, K, y, ld);
  switch (rows - r0) {  // fixed-size tails: short chains are all tail
    case 1: block_rows<1>(axes, r0, K, y, ld); break;
    case 2: block_rows<2>(axes, r0, K, y, ld); break;
    case 3: block_rows<3>(axes, r0, K, y, ld); break;
    case 4: block_rows<4>(axes, r0, K, y, ld); break;
    case 5: block_rows<5>(axes, r0, K, y, ld); break;
    case 6: block_rows<6>(axes, r0, K, y, ld); break;
    case 7: block_rows<7>(axes, r0, K, y, ld); break;
    default: break;
  }
  if (write_zeros && rows < nv)
    for (int c = 0; c < 10; ++c) std::fill(y + c * ld + rows, y + c * ld + nv, 0.0);
}

/// One entry: axes.row(r) times column c of K.
inline double block_entry(const AxisMatrix& axes, Eigen::Index r, const BodyBlock& K, int c) {
  if (c < 4) return axes.row(r).dot(K.mass_and_first_moment.col(c).transpose());
  return axes.row(r).head<3>().dot(K.rotational.col(c - 4).transpose());
}

}  // namespace ardl::detail
