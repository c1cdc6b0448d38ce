// Register-blocked dense kernels of the composite gain update (CompositeAdaptiveController):
// the thin products P W^T (b x b times b x nv) and P - U U^T, nv small. Eigen's
// general products reach the same speed only with blocking buffers, which they allocate on the
// heap beyond 128 KiB; these allocate nothing at any size.
#pragma once

#include <Eigen/Core>

namespace ardl::detail {

/// C(0:m, 0:NR) = beta C + alpha sum_d A(0:m, d) B(d, 0:NR) for column-major A (leading
/// dimension lda) and C (ldc), and B(d, c) = b[d * b_step + c * b_stride]. beta = 0 overwrites C
/// without reading it. Rows go in packets of 8 (one AVX-512 register; narrower instruction sets
/// split it), RP packets at a time with NR accumulators each (RP NR independent chains hide the
/// latency of the multiply-adds). The m % 8 rows left over are computed as the last full packet
/// [m - 8, m) and only its new rows stored; below 8 rows, one row at a time.
template <int NR, int RP>
inline void block_multiply_add(int m, int depth, const double* A, Eigen::Index lda, const double* b,
                               Eigen::Index b_step, Eigen::Index b_stride, double alpha, double beta,
                               double* C, Eigen::Index ldc) {
  using Packet = Eigen::Array<double, 8, 1>;
  // acc[r][c] = sum_d A(i + 8 r .. +8, d) B(d, c) for `rp` packets from row i.
  auto accumulate = [&](int i, int rp, Packet (*acc)[NR]) {
    for (int r = 0; r < rp; ++r)
      for (int c = 0; c < NR; ++c) acc[r][c].setZero();
    for (int d = 0; d < depth; ++d) {
      const double* bd = b + d * b_step;
      for (int r = 0; r < rp; ++r) {
        const Packet a = Eigen::Map<const Packet>(A + i + 8 * r + d * lda);
        for (int c = 0; c < NR; ++c) acc[r][c] += a * bd[c * b_stride];
      }
    }
  };
  // beta C + alpha acc is written alpha (acc + (beta / alpha) C): a sum with one product, which
  // the compiler fuses the same way in every instantiation (with two products it may fuse either
  // one, and equal inputs would give different bits in different places). Every entry of a
  // packet row, the lanes of the last (overlapping) packet included, comes from this one packet
  // expression.
  const double ratio = alpha != 0.0 ? beta / alpha : 0.0;
  auto store = [&](int row, const Packet& acc, int c, int first_lane) {
    Eigen::Map<Packet> out(C + row + c * ldc);
    const Packet value = beta == 0.0   ? Packet(alpha * acc)
                         : alpha == 0.0 ? Packet(beta * out)
                                        : Packet(alpha * (acc + ratio * out));
    if (first_lane == 0) {
      out = value;
      return;
    }
    // The lanes below first_lane are rows this pass has stored already: they keep their value.
    // A fixed trip count with a condition (a copy of lanes first_lane..7 compiles to a call of
    // memcpy per column).
    for (int lane = 0; lane < 8; ++lane)
      if (lane >= first_lane) C[row + lane + c * ldc] = value[lane];
  };
  int i = 0;
  for (; i + 8 * RP <= m; i += 8 * RP) {
    Packet acc[RP][NR];
    accumulate(i, RP, acc);
    for (int r = 0; r < RP; ++r)
      for (int c = 0; c < NR; ++c) store(i + 8 * r, acc[r][c], c, 0);
  }
  for (; i + 8 <= m; i += 8) {
    Packet acc[1][NR];
    accumulate(i, 1, acc);
    for (int c = 0; c < NR; ++c) store(i, acc[0][c], c, 0);
  }
  if (i == m) return;
  if (m >= 8) {
    Packet acc[1][NR];
    accumulate(m - 8, 1, acc);
    for (int c = 0; c < NR; ++c) store(m - 8, acc[0][c], c, 8 - (m - i));
    return;
  }
  for (; i < m; ++i) {
    double acc[NR] = {};
    for (int d = 0; d < depth; ++d)
      for (int c = 0; c < NR; ++c) acc[c] += A[i + d * lda] * b[d * b_step + c * b_stride];
    for (int c = 0; c < NR; ++c) {
      double& out = C[i + c * ldc];
      out = beta == 0.0 ? alpha * acc[c] : alpha == 0.0 ? beta * out : alpha * (acc[c] + ratio * out);
    }
  }
}

/// The same for a run-time width nr: blocks of 8 columns, then the rest, with about 16
/// accumulators in flight. Nine columns left are one block of 9: a block of 8 and one of 1 would
/// read A twice, the second time with too few accumulators to hide the multiply-adds' latency
/// (the composite gain step's P [W^T v g] has nine columns at seven joints).
inline void multiply_add(int m, int nr, int depth, const double* A, Eigen::Index lda, const double* b,
                         Eigen::Index b_step, Eigen::Index b_stride, double alpha, double beta,
                         double* C, Eigen::Index ldc) {
  for (int c0 = 0, w = 0; c0 < nr; c0 += w) {
    w = nr - c0 == 9 ? 9 : nr - c0 < 8 ? nr - c0 : 8;
    const double* bc = b + c0 * b_stride;
    double* Cc = C + c0 * ldc;
    switch (w) {
      case 1: block_multiply_add<1, 4>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 2: block_multiply_add<2, 4>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 3: block_multiply_add<3, 4>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 4: block_multiply_add<4, 4>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 5: block_multiply_add<5, 3>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 6: block_multiply_add<6, 2>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 7: block_multiply_add<7, 2>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      case 8: block_multiply_add<8, 2>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
      default: block_multiply_add<9, 2>(m, depth, A, lda, bc, b_step, b_stride, alpha, beta, Cc, ldc); break;
    }
  }
}

/// Y(:, 0:n) = P X(:, 0:n) (P: b x b, X and Y: b rows, at least n columns; column-major and
/// contiguous).
inline void thin_product(const Eigen::MatrixXd& P, const Eigen::MatrixXd& X, int n, Eigen::MatrixXd& Y) {
  const int b = static_cast<int>(P.rows());
  // B(d, c) = X(d, c): step 1 along d, stride b between columns.
  multiply_add(b, n, b, P.data(), b, X.data(), 1, X.rows(), 1.0, 0.0, Y.data(), Y.rows());
}

/// V = U T (U: b x n or wider, only its first n columns read; T: n x n; V: b x n).
inline void small_right_product(const Eigen::MatrixXd& U, const Eigen::MatrixXd& T, Eigen::MatrixXd& V) {
  const int b = static_cast<int>(U.rows()), n = static_cast<int>(T.rows());
  multiply_add(b, n, n, U.data(), b, T.data(), 1, T.rows(), 1.0, 0.0, V.data(), V.rows());
}

/// Copies the lower triangle of the square P onto its upper triangle.
inline void mirror_lower(Eigen::MatrixXd& P) {
  const Eigen::Index b = P.rows();
  for (Eigen::Index j = 1; j < b; ++j)
    for (Eigen::Index i = 0; i < j; ++i) P(i, j) = P(j, i);
}

/// P <- scale (P - U U^T) (P: b x b, U: b x n), in column blocks of 8; a symmetric P stays
/// exactly symmetric. The lower triangle (with the entries above the diagonal inside each
/// diagonal block) is computed, n multiply-adds per entry, eight to a packet, and then copied
/// onto the upper one.
inline void scaled_downdate(Eigen::MatrixXd& P, const Eigen::MatrixXd& U, double scale) {
  const int b = static_cast<int>(P.rows()), n = static_cast<int>(U.cols());
  for (int j0 = 0; j0 < b; j0 += 8) {
    const int w = b - j0 < 8 ? b - j0 : 8;
    // Rows j0..b of P's columns j0..j0+w: A = U(j0:b, :), B(d, c) = U(j0 + c, d).
    multiply_add(b - j0, w, n, U.data() + j0, U.rows(), U.data() + j0, U.rows(), 1, -scale, scale,
                 P.data() + j0 + static_cast<Eigen::Index>(j0) * b, b);
  }
  mirror_lower(P);
}

/// T = L^{-T} for the lower-triangular L (n x n) by forward substitution on L X = 1, X = L^{-1},
/// written transposed. T must be n x n; no allocation.
inline void inverse_transpose_of_lower(const Eigen::MatrixXd& L, Eigen::MatrixXd& T) {
  const Eigen::Index n = L.rows();
  T.setZero();
  // Column c of X = L^{-1} is row c of T: X(i, c) = (delta_ic - sum_{c<=k<i} L(i, k) X(k, c)) / L(i, i).
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index i = c; i < n; ++i) {
      double x = i == c ? 1.0 : 0.0;
      for (Eigen::Index k = c; k < i; ++k) x -= L(i, k) * T(c, k);
      T(c, i) = x / L(i, i);
    }
}

}  // namespace ardl::detail
