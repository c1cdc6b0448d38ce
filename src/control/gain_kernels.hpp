// Register-blocked dense kernels of the composite gain update (CompositeAdaptiveController):
// the thin products P W^T (b x b times b x nv) and P - U U^T, nv small, and the b x nv
// products and solves around them. Eigen's
// general products reach the same speed only with blocking buffers, which they allocate on the
// heap beyond 128 KiB; these allocate nothing at any size.
#pragma once

#include <type_traits>

#include <Eigen/Core>

namespace ardl::detail {

/// out[lane] = value[lane] for lanes first_lane..7 of a packet of 8 (the lanes below keep what
/// out holds): a fixed trip count with a condition (a copy of lanes first_lane..7 compiles to a
/// call of memcpy).
inline void store_upper_lanes(double* out, const Eigen::Array<double, 8, 1>& value, int first_lane) {
  for (int lane = 0; lane < 8; ++lane)
    if (lane >= first_lane) out[lane] = value[lane];
}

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
    store_upper_lanes(C + row + c * ldc, value, first_lane);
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
/// (the composite gain step's P [W^T, v, Y_b^T s] has nine columns at seven joints).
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

/// Copies the lower triangle of the square P onto its upper triangle.
inline void mirror_lower(Eigen::MatrixXd& P) {
  const Eigen::Index b = P.rows();
  for (Eigen::Index j = 1; j < b; ++j)
    for (Eigen::Index i = 0; i < j; ++i) P(i, j) = P(j, i);
}

/// P <- scale (P - U U^T) (P: b x b, U: b x n, or its first `columns` columns), in column
/// blocks of 8; a symmetric P stays exactly symmetric. The lower triangle (with the entries
/// above the diagonal inside each diagonal block) is computed, n multiply-adds per entry, eight
/// to a packet, and then copied onto the upper one.
inline void scaled_downdate(Eigen::MatrixXd& P, const Eigen::MatrixXd& U, double scale, int columns = -1) {
  const int b = static_cast<int>(P.rows()), n = columns >= 0 ? columns : static_cast<int>(U.cols());
  for (int j0 = 0; j0 < b; j0 += 8) {
    const int w = b - j0 < 8 ? b - j0 : 8;
    // Rows j0..b of P's columns j0..j0+w: A = U(j0:b, :), B(d, c) = U(j0 + c, d).
    multiply_add(b - j0, w, n, U.data() + j0, U.rows(), U.data() + j0, U.rows(), 1, -scale, scale,
                 P.data() + j0 + static_cast<Eigen::Index>(j0) * b, b);
  }
  mirror_lower(P);
}

/// The widest U the fused kernel below takes: its U rows and accumulators stay in registers.
constexpr int kFusedDowndateColumns = 8;

/// P <- scale (P - U U^T) and then Y = P X in one pass over P, for U with NU columns (b x NU)
/// and X with NR columns (b x NR, leading dimension ldx). Every entry of the new P and of Y is
/// computed by the same operations, in the same order, as scaled_downdate and thin_product
/// compute it (a downdate entry is alpha (sum_c U(r, c) U(d, c) + ratio P(r, d)) with alpha =
/// -scale, ratio = -1): the result is bit for bit theirs, and P stays exactly symmetric (both
/// triangles are computed, each entry like its mirror image). Rows go in packets of 8: for
/// each column d of P, the packet's NU U entries (held in registers) downdate P(rows, d), which
/// is stored and multiplied into the NR accumulators of Y(rows, :). The last packet of a b not a
/// multiple of 8 overlaps the one before: its lanes below first_lane hold rows already
/// downdated, which it neither stores nor takes into Y. b >= 8 (downdate_then_multiply runs the
/// two passes below that).
template <int NU, int NR>
inline void fused_downdate_product(int b, double* P, const double* U, double scale, const double* X,
                                   Eigen::Index ldx, double* Y, Eigen::Index ldy) {
  using Packet = Eigen::Array<double, 8, 1>;
  constexpr int kUnroll = 3;
  const double alpha = -scale, ratio = scale / alpha;
  auto packet_rows = [&](int i, int first_lane) {
    Packet u[NU], acc[NR];
    for (int c = 0; c < NU; ++c) u[c] = Eigen::Map<const Packet>(U + i + c * b);
    for (int c = 0; c < NR; ++c) acc[c].setZero();
    // DU columns of P at a time: their downdate chains (NU dependent multiply-adds each) are
    // independent, written side by side so that they overlap.
    auto columns = [&](int d, auto du) {
      constexpr int DU = decltype(du)::value;
      Packet value[DU];
      for (int e = 0; e < DU; ++e) value[e].setZero();
      for (int c = 0; c < NU; ++c)
        for (int e = 0; e < DU; ++e) value[e] += u[c] * U[d + e + c * b];
      for (int e = 0; e < DU; ++e) {
        Eigen::Map<Packet> out(P + i + static_cast<Eigen::Index>(d + e) * b);
        value[e] = alpha * (value[e] + ratio * out);
        if (first_lane == 0)
          out = value[e];
        else
          store_upper_lanes(out.data(), value[e], first_lane);
      }
      for (int e = 0; e < DU; ++e)
        for (int c = 0; c < NR; ++c) acc[c] += value[e] * X[d + e + c * ldx];
    };
    int d = 0;
    for (; d + kUnroll <= b; d += kUnroll) columns(d, std::integral_constant<int, kUnroll>{});
    for (; d < b; ++d) columns(d, std::integral_constant<int, 1>{});
    for (int c = 0; c < NR; ++c) {
      Eigen::Map<Packet> y(Y + i + c * ldy);
      const Packet value = 1.0 * acc[c];
      if (first_lane == 0)
        y = value;
      else
        store_upper_lanes(y.data(), value, first_lane);
    }
  };
  int i = 0;
  for (; i + 8 <= b; i += 8) packet_rows(i, 0);
  if (i < b) packet_rows(b - 8, 8 - (b - i));
}

/// fused_downdate_product for U with nu = 1..kFusedDowndateColumns columns (the first nu of U)
/// and X with nu + 2 columns (Y = P [W^T, v, Y_b^T s] of the composite step): P (b x b), U, X and Y
/// column-major with b rows.
inline void downdate_then_multiply(Eigen::MatrixXd& P, const Eigen::MatrixXd& U, int nu, double scale,
                                   const Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  const int b = static_cast<int>(P.rows());
  if (b < 8) {  // the two passes, one row at a time
    scaled_downdate(P, U, scale, nu);
    thin_product(P, X, nu + 2, Y);
    return;
  }
  auto run = [&](auto u) {
    constexpr int NU = decltype(u)::value;
    fused_downdate_product<NU, NU + 2>(b, P.data(), U.data(), scale, X.data(), X.rows(), Y.data(),
                                       Y.rows());
  };
  switch (nu) {
    case 1: run(std::integral_constant<int, 1>{}); break;
    case 2: run(std::integral_constant<int, 2>{}); break;
    case 3: run(std::integral_constant<int, 3>{}); break;
    case 4: run(std::integral_constant<int, 4>{}); break;
    case 5: run(std::integral_constant<int, 5>{}); break;
    case 6: run(std::integral_constant<int, 6>{}); break;
    case 7: run(std::integral_constant<int, 7>{}); break;
    default: run(std::integral_constant<int, 8>{}); break;
  }
}

/// out[i] = sum_r A(r, i) x[r] for i < n (A: m x n, column-major, leading dimension lda): four
/// columns at a time over packets of 8 rows. The m % 8 rows left over are read as the last full
/// packet [m - 8, m) with the lanes of rows already taken masked to zero in x; below 8 rows, one
/// row at a time.
inline void columns_dot(int m, int n, const double* A, Eigen::Index lda, const double* x, double* out) {
  using Packet = Eigen::Array<double, 8, 1>;
  if (m < 8) {
    for (int i = 0; i < n; ++i) {
      double sum = 0.0;
      for (int r = 0; r < m; ++r) sum += A[r + i * lda] * x[r];
      out[i] = sum;
    }
    return;
  }
  const int full = m / 8 * 8;
  Packet tail = Eigen::Map<const Packet>(x + m - 8);
  for (int lane = 0; lane < 8 - (m - full); ++lane) tail[lane] = 0.0;
  auto columns = [&](int i, auto width) {
    constexpr int G = decltype(width)::value;
    Packet acc[G];
    for (int g = 0; g < G; ++g) acc[g].setZero();
    for (int r = 0; r < full; r += 8) {
      const Packet xr = Eigen::Map<const Packet>(x + r);
      for (int g = 0; g < G; ++g) acc[g] += Eigen::Map<const Packet>(A + r + (i + g) * lda) * xr;
    }
    if (full < m)
      for (int g = 0; g < G; ++g) acc[g] += Eigen::Map<const Packet>(A + m - 8 + (i + g) * lda) * tail;
    for (int g = 0; g < G; ++g) out[i + g] = acc[g].sum();
  };
  int i = 0;
  for (; i + 4 <= n; i += 4) columns(i, std::integral_constant<int, 4>{});
  for (; i < n; ++i) columns(i, std::integral_constant<int, 1>{});
}

/// out = y + A(:, 0:n) w (A: m x n, column-major, leading dimension lda; y, out: m entries, out
/// apart from A, y and w), in packets of 8 rows. The last packet of an m not a multiple of 8
/// overlaps the one before and writes its rows again with the same values; below 8 rows, one row
/// at a time.
inline void add_columns_times(int m, int n, const double* A, Eigen::Index lda, const double* w,
                              const double* y, double* out) {
  using Packet = Eigen::Array<double, 8, 1>;
  auto rows = [&](int i) {
    Packet acc = Eigen::Map<const Packet>(y + i);
    for (int c = 0; c < n; ++c) acc += Eigen::Map<const Packet>(A + i + c * lda) * w[c];
    Eigen::Map<Packet>(out + i) = acc;
  };
  if (m < 8) {
    for (int i = 0; i < m; ++i) {
      double acc = y[i];
      for (int c = 0; c < n; ++c) acc += A[i + c * lda] * w[c];
      out[i] = acc;
    }
    return;
  }
  int i = 0;
  for (; i + 8 <= m; i += 8) rows(i);
  if (i < m) rows(m - 8);
}

/// S = A(:, 0:n)^T B(:, 0:n) for a product known to be symmetric (A, B: m rows, column-major):
/// the lower triangle by columns_dot, S(i, k) = A(:, i) . B(:, k) for i >= k, copied onto the
/// upper one. S must be n x n.
inline void symmetric_cross_product(int m, int n, const double* A, Eigen::Index lda, const double* B,
                                    Eigen::Index ldb, Eigen::MatrixXd& S) {
  for (int k = 0; k < n; ++k)
    columns_dot(m, n - k, A + k * lda, lda, B + k * ldb, S.data() + k + static_cast<Eigen::Index>(k) * n);
  mirror_lower(S);
}

/// U = B L^{-T}, that is U L^T = B, for the lower-triangular n x n L with a non-zero diagonal
/// (B, U: m x n, column-major, leading dimensions ldb and ldu, U apart from B): column j of U is
/// (B(:, j) - sum_{k<j} U(:, k) L(j, k)) / L(j, j), for 8 rows at a time. The last packet of an m
/// not a multiple of 8 overlaps the one before and writes its rows again with the same values.
/// inverse_diagonal: scratch for n entries.
inline void solve_transposed_lower_from_right(int m, int n, const Eigen::MatrixXd& L, const double* B,
                                              Eigen::Index ldb, double* U, Eigen::Index ldu,
                                              double* inverse_diagonal) {
  using Packet = Eigen::Array<double, 8, 1>;
  for (int j = 0; j < n; ++j) inverse_diagonal[j] = 1.0 / L(j, j);
  if (m < 8) {
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) {
        double u = B[i + j * ldb];
        for (int k = 0; k < j; ++k) u -= U[i + k * ldu] * L(j, k);
        U[i + j * ldu] = u * inverse_diagonal[j];
      }
    return;
  }
  auto rows = [&](int i) {
    for (int j = 0; j < n; ++j) {
      Packet u = Eigen::Map<const Packet>(B + i + j * ldb);
      for (int k = 0; k < j; ++k) u -= Eigen::Map<const Packet>(U + i + k * ldu) * L(j, k);
      Eigen::Map<Packet>(U + i + j * ldu) = u * inverse_diagonal[j];
    }
  };
  int i = 0;
  for (; i + 8 <= m; i += 8) rows(i);
  if (i < m) rows(m - 8);
}

}  // namespace ardl::detail
