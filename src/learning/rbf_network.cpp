#include "ardl/learning/rbf_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ardl/core/errors.hpp"
#include "ardl/learning/sobol_sequence.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace ardl::learning {
namespace {

std::string size_text(Eigen::Index n) { return std::to_string(static_cast<long long>(n)); }

void require_positive_finite(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InvalidArgumentError(std::string("RbfNetwork: ") + name +
                               " must be positive and finite, got " + std::to_string(value));
  }
}

inline std::size_t padded_length(int j) { return static_cast<std::size_t>((j + 8) & ~7); }

// The P pass. P: the packed upper triangle, column j at off[j] with padded_length(j) entries (rows
// j+1.. zero), 64-byte aligned; t, u: k rounded up to 8 entries, 64-byte aligned, t zero beyond k.
// pass_plain adds P t to u; pass_fold first replaces each column c_j of P by
// scale (c_j - U d_j), d_j[s] = alpha_s U[j, s] (U column s at U + s ld), then adds the new P t to
// u: each column is read once (and in pass_fold written once). u_j gets sum_{i <= j} c_i t_i and
// u_i gets c_i t_j (i < j) from column j.
#if defined(__AVX512F__)
// Four columns at a time: the rows below the first of them are common to all four, so t and u are
// loaded (and u stored) once for four columns; the rest of each column (at most two vectors) is
// done with the diagonal masked out of the u update.
constexpr int kPrefetch = 512;  // doubles ahead on the P stream (measured: +5-10 % over the hardware prefetcher alone)
// u += P t over columns [j0, j1) ; groups of 4.
inline void pass_plain(const double* P, const std::size_t* off, const double* t, double* u, int k) {
  int j0 = 0;
  for (; j0 + 4 <= k; j0 += 4) {
    const double* c0 = P + off[j0]; const double* c1 = P + off[j0 + 1]; const double* c2 = P + off[j0 + 2]; const double* c3 = P + off[j0 + 3];
    const __m512d t0 = _mm512_set1_pd(t[j0]), t1 = _mm512_set1_pd(t[j0 + 1]), t2 = _mm512_set1_pd(t[j0 + 2]), t3 = _mm512_set1_pd(t[j0 + 3]);
    __m512d a0 = _mm512_setzero_pd(), a1 = a0, a2 = a0, a3 = a0;
    const int R = j0 & ~7;
    for (int i = 0; i < R; i += 8) {
      _mm_prefetch(reinterpret_cast<const char*>(c3 + i + kPrefetch), _MM_HINT_T0);
      const __m512d tv = _mm512_load_pd(t + i);
      const __m512d x0 = _mm512_load_pd(c0 + i), x1 = _mm512_load_pd(c1 + i), x2 = _mm512_load_pd(c2 + i), x3 = _mm512_load_pd(c3 + i);
      a0 = _mm512_fmadd_pd(x0, tv, a0); a1 = _mm512_fmadd_pd(x1, tv, a1); a2 = _mm512_fmadd_pd(x2, tv, a2); a3 = _mm512_fmadd_pd(x3, tv, a3);
      __m512d uv = _mm512_load_pd(u + i);
      uv = _mm512_fmadd_pd(x0, t0, uv); uv = _mm512_fmadd_pd(x1, t1, uv); uv = _mm512_fmadd_pd(x2, t2, uv); uv = _mm512_fmadd_pd(x3, t3, uv);
      _mm512_store_pd(u + i, uv);
    }
    const double* cs[4] = {c0, c1, c2, c3}; __m512d as[4] = {a0, a1, a2, a3}; const __m512d ts[4] = {t0, t1, t2, t3};
    for (int q = 0; q < 4; ++q) {
      const int j = j0 + q; const int L = static_cast<int>(padded_length(j));
      __m512d a = as[q];
      for (int i = R; i < L; i += 8) {
        const __m512d x = _mm512_load_pd(cs[q] + i);
        a = _mm512_fmadd_pd(x, _mm512_load_pd(t + i), a);
        const int r = j - i;  // diagonal lane, if in [0,8)
        const __mmask8 keep = (r >= 8) ? __mmask8(0xFF) : __mmask8(~(1u << r) & ((1u << r) - 1u) );
        _mm512_mask_store_pd(u + i, keep, _mm512_fmadd_pd(x, ts[q], _mm512_load_pd(u + i)));
      }
      u[j] += _mm512_reduce_add_pd(a);
    }
  }
  for (; j0 < k; ++j0) {
    const double* c = P + off[j0]; const __m512d tj = _mm512_set1_pd(t[j0]); __m512d a = _mm512_setzero_pd();
    const int L = static_cast<int>(padded_length(j0));
    for (int i = 0; i < L; i += 8) {
      const __m512d x = _mm512_load_pd(c + i);
      a = _mm512_fmadd_pd(x, _mm512_load_pd(t + i), a);
      const int r = j0 - i;
      const __mmask8 keep = (r >= 8) ? __mmask8(0xFF) : __mmask8((1u << r) - 1u);
      _mm512_mask_store_pd(u + i, keep, _mm512_fmadd_pd(x, tj, _mm512_load_pd(u + i)));
    }
    u[j0] += _mm512_reduce_add_pd(a);
  }
}

// Fold then product: c <- scale (c - U d_j), d_j[s] = alpha_s U[j,s]; U column s at U + s*ld. Then u += P t.
inline void pass_fold(double* P, const std::size_t* off, const double* t, double* u, int k, const double* U, std::size_t ld,
                      const double* alpha, int m, double scale, double* d) {  // d: 4 m scratch
  const __m512d sc = _mm512_set1_pd(scale);
  for (int j0 = 0; j0 < k; j0 += 4) {
    const int nq = (k - j0 < 4) ? k - j0 : 4;
    for (int q = 0; q < 4; ++q) for (int s = 0; s < m; ++s) d[q * m + s] = q < nq ? alpha[s] * U[s * ld + j0 + q] : 0.0;
    double* cs[4]; for (int q = 0; q < 4; ++q) cs[q] = P + off[j0 + (q < nq ? q : 0)];
    const int R = (nq == 4) ? (j0 & ~7) : 0;
    if (nq == 4) {
      double* c0 = cs[0]; double* c1 = cs[1]; double* c2 = cs[2]; double* c3 = cs[3];
      const __m512d t0 = _mm512_set1_pd(t[j0]), t1 = _mm512_set1_pd(t[j0 + 1]), t2 = _mm512_set1_pd(t[j0 + 2]), t3 = _mm512_set1_pd(t[j0 + 3]);
      __m512d a0 = _mm512_setzero_pd(), a1 = a0, a2 = a0, a3 = a0;
      for (int i = 0; i < R; i += 8) {
        _mm_prefetch(reinterpret_cast<const char*>(c3 + i + kPrefetch), _MM_HINT_T0);
        __m512d x0 = _mm512_load_pd(c0 + i), x1 = _mm512_load_pd(c1 + i), x2 = _mm512_load_pd(c2 + i), x3 = _mm512_load_pd(c3 + i);
        for (int s = 0; s < m; ++s) {
          const __m512d us = _mm512_load_pd(U + s * ld + i);
          x0 = _mm512_fnmadd_pd(us, _mm512_set1_pd(d[0 * m + s]), x0); x1 = _mm512_fnmadd_pd(us, _mm512_set1_pd(d[1 * m + s]), x1);
          x2 = _mm512_fnmadd_pd(us, _mm512_set1_pd(d[2 * m + s]), x2); x3 = _mm512_fnmadd_pd(us, _mm512_set1_pd(d[3 * m + s]), x3);
        }
        x0 = _mm512_mul_pd(x0, sc); x1 = _mm512_mul_pd(x1, sc); x2 = _mm512_mul_pd(x2, sc); x3 = _mm512_mul_pd(x3, sc);
        _mm512_store_pd(c0 + i, x0); _mm512_store_pd(c1 + i, x1); _mm512_store_pd(c2 + i, x2); _mm512_store_pd(c3 + i, x3);
        const __m512d tv = _mm512_load_pd(t + i);
        a0 = _mm512_fmadd_pd(x0, tv, a0); a1 = _mm512_fmadd_pd(x1, tv, a1); a2 = _mm512_fmadd_pd(x2, tv, a2); a3 = _mm512_fmadd_pd(x3, tv, a3);
        __m512d uv = _mm512_load_pd(u + i);
        uv = _mm512_fmadd_pd(x0, t0, uv); uv = _mm512_fmadd_pd(x1, t1, uv); uv = _mm512_fmadd_pd(x2, t2, uv); uv = _mm512_fmadd_pd(x3, t3, uv);
        _mm512_store_pd(u + i, uv);
      }
      const __m512d as[4] = {a0, a1, a2, a3};
      // tails below with their own accumulators; add the common part
      for (int q = 0; q < 4; ++q) u[j0 + q] += _mm512_reduce_add_pd(as[q]);
    }
    for (int q = 0; q < nq; ++q) {
      const int j = j0 + q; const int L = static_cast<int>(padded_length(j)); double* c = cs[q];
      const __m512d tj = _mm512_set1_pd(t[j]); __m512d a = _mm512_setzero_pd();
      for (int i = R; i < L; i += 8) {
        __m512d x = _mm512_load_pd(c + i);
        for (int s = 0; s < m; ++s) x = _mm512_fnmadd_pd(_mm512_load_pd(U + s * ld + i), _mm512_set1_pd(d[q * m + s]), x);
        const int r = j - i;
        const __mmask8 valid = (r >= 7) ? __mmask8(0xFF) : __mmask8((2u << r) - 1u);
        x = _mm512_maskz_mul_pd(valid, x, sc);
        _mm512_store_pd(c + i, x);
        a = _mm512_fmadd_pd(x, _mm512_load_pd(t + i), a);
        const __mmask8 keep = (r >= 8) ? __mmask8(0xFF) : __mmask8((1u << r) - 1u);
        _mm512_mask_store_pd(u + i, keep, _mm512_fmadd_pd(x, tj, _mm512_load_pd(u + i)));
      }
      u[j] += _mm512_reduce_add_pd(a);
    }
  }
}
#else
inline void pass_plain(const double* P, const std::size_t* off, const double* t, double* u, int k) {
  for (int j = 0; j < k; ++j) {
    const double* c = P + off[j];
    const double tj = t[j];
    double s = 0.0;
    for (int i = 0; i < j; ++i) {
      s += c[i] * t[i];
      u[i] += c[i] * tj;
    }
    u[j] += s + c[j] * tj;
  }
}

inline void pass_fold(double* P, const std::size_t* off, const double* t, double* u, int k, const double* U,
                      std::size_t ld, const double* alpha, int m, double scale, double* d) {
  for (int j = 0; j < k; ++j) {
    double* c = P + off[j];
    for (int s = 0; s < m; ++s) d[s] = alpha[s] * U[s * ld + j];
    for (int i = 0; i <= j; ++i) {
      double x = c[i];
      for (int s = 0; s < m; ++s) x -= U[s * ld + i] * d[s];
      c[i] = scale * x;
    }
  }
  pass_plain(P, off, t, u, k);
}
#endif

}  // namespace

RbfNetwork::RbfNetwork(const RbfNetworkOptions& options) : options_(options) {
  const auto& lo = options.input_lower;
  const auto& hi = options.input_upper;
  if (lo.size() == 0 || lo.size() != hi.size()) {
    throw DimensionError("RbfNetwork: input_lower and input_upper must have the same non-zero size, got " +
                         size_text(lo.size()) + " and " + size_text(hi.size()));
  }
  if (!lo.allFinite() || !hi.allFinite()) {
    throw NonFiniteError("RbfNetwork: input_lower and input_upper must be finite");
  }
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (!(lo[i] < hi[i])) {
      throw InvalidArgumentError("RbfNetwork: input_lower must be below input_upper, entry " +
                                 size_text(i) + " has " + std::to_string(lo[i]) +
                                 " >= " + std::to_string(hi[i]));
    }
  }
  if (lo.size() > SobolSequence::max_dimensions) {
    throw InvalidArgumentError("RbfNetwork: at most " + std::to_string(SobolSequence::max_dimensions) +
                               " inputs, got " + size_text(lo.size()));
  }
  if (options.outputs < 1) {
    throw InvalidArgumentError("RbfNetwork: outputs must be >= 1, got " + std::to_string(options.outputs));
  }
  if (options.basis_count < 1) {
    throw InvalidArgumentError("RbfNetwork: basis_count must be >= 1, got " +
                               std::to_string(options.basis_count));
  }
  if (options.update_batch < 1) {
    throw InvalidArgumentError("RbfNetwork: update_batch must be >= 1, got " +
                               std::to_string(options.update_batch));
  }
  require_positive_finite("width_scale", options.width_scale);
  require_positive_finite("p0", options.p0);
  if (!(options.forgetting > 0.0 && options.forgetting <= 1.0)) {
    throw InvalidArgumentError("RbfNetwork: forgetting must be in (0, 1], got " +
                               std::to_string(options.forgetting));
  }
  if (!(options.activation_threshold >= 0.0) || !std::isfinite(options.activation_threshold)) {
    throw InvalidArgumentError("RbfNetwork: activation_threshold must be non-negative and finite, got " +
                               std::to_string(options.activation_threshold));
  }

  const int d = static_cast<int>(lo.size());
  const int k = options.basis_count;
  lower_ = lo;
  inverse_range_ = (hi - lo).cwiseInverse();
  centres_.resize(d, k);
  SobolSequence sobol(d);
  Eigen::VectorXd point(d);
  sobol.next(point);  // the origin: left out
  for (int j = 0; j < k; ++j) {
    sobol.next(point);
    centres_.col(j) = point;
  }
  centre_norms_ = centres_.colwise().squaredNorm().transpose();

  // Width: beta = width_scale / median of the squared nearest-centre distances.
  if (k == 1) {
    beta_ = options.width_scale;
  } else {
    std::vector<double> nearest(static_cast<std::size_t>(k));
    Eigen::VectorXd distances(k);
    for (int j = 0; j < k; ++j) {
      distances.noalias() = centres_.transpose() * centres_.col(j);
      distances = (centre_norms_.array() + centre_norms_[j] - 2.0 * distances.array()).max(0.0);
      distances[j] = std::numeric_limits<double>::infinity();
      nearest[static_cast<std::size_t>(j)] = distances.minCoeff();
    }
    const std::size_t mid = nearest.size() / 2;
    std::nth_element(nearest.begin(), nearest.begin() + static_cast<long>(mid), nearest.end());
    double median = nearest[mid];
    if (nearest.size() % 2 == 0) {
      median = 0.5 * (median + *std::max_element(nearest.begin(), nearest.begin() + static_cast<long>(mid)));
    }
    beta_ = options.width_scale / median;
  }

  const int n = options.outputs;
  const int m = options.update_batch;
  W_.resize(n, k);
  k_padded_ = (k + 7) & ~7;
  P_offset_.resize(static_cast<std::size_t>(k) + 1);
  P_offset_[0] = 0;
  for (int j = 0; j < k; ++j) P_offset_[static_cast<std::size_t>(j) + 1] = P_offset_[static_cast<std::size_t>(j)] + padded_length(j);
  P_.assign(P_offset_.back(), 0.0);
  pending_u_.assign(static_cast<std::size_t>(k_padded_) * static_cast<std::size_t>(m), 0.0);
  theta_padded_.assign(static_cast<std::size_t>(k_padded_), 0.0);
  u_padded_.assign(static_cast<std::size_t>(k_padded_), 0.0);
  fold_scratch_.assign(4 * static_cast<std::size_t>(m), 0.0);
  pending_alpha_.resize(m);
  pending_dot_.resize(m);
  z_.resize(d);
  theta_.resize(k);
  u_.resize(k);
  g_.resize(k);
  e_.resize(n);
  theta_active_.resize(k);
  u_active_.resize(k);
  active_.assign(static_cast<std::size_t>(k), 0);
  reset();
}

Eigen::MatrixXd RbfNetwork::centres() const {
  Eigen::MatrixXd c = centres_;
  for (Eigen::Index j = 0; j < c.cols(); ++j) {
    c.col(j) = lower_ + c.col(j).cwiseQuotient(inverse_range_);
  }
  return c;
}

void RbfNetwork::reset() {
  W_.setZero();
  std::fill(P_.begin(), P_.end(), 0.0);
  for (int j = 0; j < options_.basis_count; ++j) P_[P_offset_[static_cast<std::size_t>(j)] + static_cast<std::size_t>(j)] = options_.p0;
  scale_ = 1.0;
  pending_ = 0;
  std::fill(pending_u_.begin(), pending_u_.end(), 0.0);
  pending_alpha_.setZero();
  theta_.setZero();
  g_.setZero();
  samples_ = 0;
  active_count_ = 0;
}

std::size_t RbfNetwork::memory_bytes() const {
  const std::size_t doubles =
      P_.size() + pending_u_.size() + theta_padded_.size() + u_padded_.size() + fold_scratch_.size() +
      static_cast<std::size_t>(pending_alpha_.size() + pending_dot_.size() +
                                           W_.size() + centres_.size() + centre_norms_.size() +
                                           lower_.size() + inverse_range_.size() + z_.size() +
                                           theta_.size() + u_.size() + g_.size() + e_.size() +
                                           theta_active_.size() + u_active_.size());
  return doubles * sizeof(double) + active_.size() * sizeof(int) + P_offset_.size() * sizeof(std::size_t) +
         sizeof(*this);
}

Eigen::MatrixXd RbfNetwork::gain() const {
  const int k = options_.basis_count;
  Eigen::MatrixXd P(k, k);
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i <= j; ++i) P(i, j) = P(j, i) = P_[P_offset_[static_cast<std::size_t>(j)] + static_cast<std::size_t>(i)];
  }
  for (int s = 0; s < pending_; ++s) {
    const Eigen::Map<const Eigen::VectorXd> us(pending_u_.data() + static_cast<std::size_t>(s) * k_padded_, k);
    P.noalias() -= pending_alpha_[s] * us * us.transpose();
  }
  return scale_ * P;
}

void RbfNetwork::check_input(const char* function, const VectorRef& x) const {
  if (x.size() != inputs()) {
    throw DimensionError(std::string("RbfNetwork::") + function + ": x must have size " +
                         std::to_string(inputs()) + ", got " + size_text(x.size()));
  }
  if (!x.allFinite()) throw NonFiniteError(std::string("RbfNetwork::") + function + ": x is not finite");
}

void RbfNetwork::compute_activations(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> theta) const {
  z_ = (x - lower_).cwiseProduct(inverse_range_);
  const double zz = z_.squaredNorm();
  theta.noalias() = centres_.transpose() * z_;
  theta.array() = (-beta_ * (centre_norms_.array() - 2.0 * theta.array() + zz).max(0.0)).exp();
}

void RbfNetwork::activations(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> theta) const {
  check_input("activations", x);
  if (theta.size() != basis_count()) {
    throw DimensionError("RbfNetwork::activations: theta must have size " + std::to_string(basis_count()) +
                         ", got " + size_text(theta.size()));
  }
  compute_activations(x, theta);
}

void RbfNetwork::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) {
  check_input("predict", x);
  if (y.size() != outputs()) {
    throw DimensionError("RbfNetwork::predict: y must have size " + std::to_string(outputs()) + ", got " +
                         size_text(y.size()));
  }
  compute_activations(x, u_);  // u_ is scratch between steps
  y.noalias() = W_ * u_;
}

void RbfNetwork::learn(const VectorRef& x, const VectorRef& y) {
  check_input("learn", x);
  if (y.size() != outputs()) {
    throw DimensionError("RbfNetwork::learn: y must have size " + std::to_string(outputs()) + ", got " +
                         size_text(y.size()));
  }
  if (!y.allFinite()) throw NonFiniteError("RbfNetwork::learn: y is not finite");
  compute_activations(x, theta_);
  e_.noalias() = y - W_ * theta_;
  gain_step();
  if (options_.activation_threshold > 0.0) {
    for (int a = 0; a < active_count_; ++a) {
      const int j = active_[static_cast<std::size_t>(a)];
      W_.col(j) += g_[j] * e_;
    }
  } else {
    W_.noalias() += e_ * g_.transpose();
  }
  ++samples_;
}

void RbfNetwork::gain_step() {
  if (options_.activation_threshold > 0.0) {
    sparse_gain_step();
  } else {
    dense_gain_step();
  }
}

void RbfNetwork::dense_gain_step() {
  const int k = options_.basis_count;
  const double rho = options_.forgetting;
  const std::size_t kp = static_cast<std::size_t>(k_padded_);
  double* const t = theta_padded_.data();
  double* const u = u_padded_.data();
  std::copy(theta_.data(), theta_.data() + k, t);
  std::fill(u, u + kp, 0.0);
  const Eigen::Map<Eigen::VectorXd> uk(u, k);
  if (pending_ == options_.update_batch) {
    // Fold the pending terms into the stored triangle, column by column, and form u = P Theta
    // from each updated column while it is in registers: P_stored <- scale (P_stored - U A U^T).
    pass_fold(P_.data(), P_offset_.data(), t, u, k, pending_u_.data(), kp, pending_alpha_.data(), pending_, scale_,
              fold_scratch_.data());
    scale_ = 1.0;
    pending_ = 0;
    u_ = uk;
  } else {
    pass_plain(P_.data(), P_offset_.data(), t, u, k);
    u_ = uk;
    if (pending_ > 0) {
      const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> U(pending_u_.data(), k, pending_,
                                                                        Eigen::OuterStride<>(k_padded_));
      auto c = pending_dot_.head(pending_);
      c.noalias() = U.transpose() * theta_;
      c.array() *= pending_alpha_.head(pending_).array();
      u_.noalias() -= U * c;
    }
    u_ *= scale_;
  }
  const double sigma = rho + theta_.dot(u_);
  g_ = u_ / sigma;
  active_count_ = k;
  // P <- (P - u u^T / sigma) / rho = (scale / rho) (P_stored - sum - u u^T / (sigma scale)).
  std::copy(u_.data(), u_.data() + k, pending_u_.data() + static_cast<std::size_t>(pending_) * kp);
  pending_alpha_[pending_] = 1.0 / (sigma * scale_);
  ++pending_;
  scale_ /= rho;
}

void RbfNetwork::select_active() {
  const int k = options_.basis_count;
  const double threshold = options_.activation_threshold;
  int count = 0;
  for (int j = 0; j < k; ++j) {
    if (theta_[j] > threshold) {
      active_[static_cast<std::size_t>(count)] = j;
      theta_active_[count] = theta_[j];
      ++count;
    }
  }
  active_count_ = count;
}

void RbfNetwork::sparse_gain_step() {
  select_active();
  const int count = active_count_;
  const double rho = options_.forgetting;
  double* const P = P_.data();
  const int* const A = active_.data();
  const double* const t = theta_active_.data();
  double* const u = u_active_.data();
  for (int a = 0; a < count; ++a) u[a] = 0.0;
  // Decouple the active set from the rest (P_AI = 0): what is left is block diagonal with
  // principal blocks of a positive definite P, so it stays positive definite, and the update of
  // P_AA below is then the exact RLS step of that P.
  std::size_t next = 0;
  for (int j = 0; j < options_.basis_count; ++j) {
    if (next < static_cast<std::size_t>(count) && A[next] == j) {
      ++next;
      continue;
    }
    for (int a = 0; a < count; ++a) {
      const int i = A[a];
      if (i < j)
        P[P_offset_[static_cast<std::size_t>(j)] + static_cast<std::size_t>(i)] = 0.0;
      else
        P[P_offset_[static_cast<std::size_t>(i)] + static_cast<std::size_t>(j)] = 0.0;
    }
  }
  // u_A = P_AA Theta_A from the upper triangle.
  for (int b = 0; b < count; ++b) {
    const double* column = P + P_offset_[static_cast<std::size_t>(A[b])];
    const double tb = t[b];
    double s = column[A[b]] * tb;
    for (int a = 0; a < b; ++a) {
      const double v = column[A[a]];
      s += v * t[a];
      u[a] += v * tb;
    }
    u[b] += s;
  }
  double sigma = rho;
  for (int a = 0; a < count; ++a) sigma += t[a] * u[a];
  const double inverse_sigma = 1.0 / sigma, inverse_rho = 1.0 / rho;
  for (int b = 0; b < count; ++b) {
    double* column = P + P_offset_[static_cast<std::size_t>(A[b])];
    const double ub = u[b] * inverse_sigma;
    for (int a = 0; a <= b; ++a) column[A[a]] = (column[A[a]] - u[a] * ub) * inverse_rho;
  }
  for (int a = 0; a < count; ++a) g_[A[a]] = u[a] * inverse_sigma;
}

}  // namespace ardl::learning
