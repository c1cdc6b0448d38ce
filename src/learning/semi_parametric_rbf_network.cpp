#include "ardl/learning/semi_parametric_rbf_network.hpp"

#include <algorithm>
#include <string>

#include "ardl/core/errors.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace ardl::learning {
namespace {

std::string size_text(Eigen::Index n) { return std::to_string(static_cast<long long>(n)); }

void check_vector(const char* function, const char* name, const VectorRef& v, Eigen::Index size) {
  if (v.size() != size) {
    throw DimensionError(std::string("SemiParametricRbfNetwork::") + function + ": " + name +
                         " must have size " + size_text(size) + ", got " + size_text(v.size()));
  }
  if (!v.allFinite()) {
    throw NonFiniteError(std::string("SemiParametricRbfNetwork::") + function + ": " + name + " is not finite");
  }
}

// Columns of D visited together: one block of D[a]^T (p x 128 doubles) stays in L1/L2 while it is
// updated and contracted twice.
constexpr int kBlock = 128;

#if defined(__AVX512F__)
// The pass over D[a] (p x k, column b = D[a, b, :], contiguous, NV = ceil(p / 8) vectors) in one
// read: when `fold`, column b += E_a G[b, :]^T (E_a p x m with leading dimension p, G(b, s) at
// b + s ldg) and the column is written back; then w_b += dtheta . column (when `transform`) and
// macc += column theta_b. The column lives in registers between the three.
template <int NV>
void d_pass(double* D, int p, int k, const double* theta, const double* dtheta, double* w, double* macc,
            bool fold, const double* E, int m, const double* G, int ldg, bool transform) {
  const __mmask8 last = static_cast<__mmask8>((p % 8 == 0) ? 0xFF : (1u << (p % 8)) - 1u);
  auto mask = [&](int v) { return v == NV - 1 ? last : static_cast<__mmask8>(0xFF); };
  __m512d dt[NV], acc[NV];
  for (int v = 0; v < NV; ++v) {
    dt[v] = _mm512_maskz_loadu_pd(mask(v), dtheta + 8 * v);
    acc[v] = _mm512_setzero_pd();
  }
  for (int b = 0; b < k; ++b) {
    double* c = D + static_cast<std::size_t>(b) * static_cast<std::size_t>(p);
    _mm_prefetch(reinterpret_cast<const char*>(c + 1024), _MM_HINT_T0);
    _mm_prefetch(reinterpret_cast<const char*>(c + 1024 + 8 * (NV - 1)), _MM_HINT_T0);
    __m512d x[NV];
    for (int v = 0; v < NV; ++v) x[v] = _mm512_maskz_loadu_pd(mask(v), c + 8 * v);
    if (fold) {
      for (int s = 0; s < m; ++s) {
        const __m512d gs = _mm512_set1_pd(G[b + static_cast<std::size_t>(s) * ldg]);
        const double* es = E + static_cast<std::size_t>(s) * p;
        for (int v = 0; v < NV; ++v) x[v] = _mm512_fmadd_pd(_mm512_maskz_loadu_pd(mask(v), es + 8 * v), gs, x[v]);
      }
      for (int v = 0; v < NV; ++v) _mm512_mask_storeu_pd(c + 8 * v, mask(v), x[v]);
    }
    if (transform) {
      __m512d d = _mm512_mul_pd(x[0], dt[0]);
      for (int v = 1; v < NV; ++v) d = _mm512_fmadd_pd(x[v], dt[v], d);
      w[b] += _mm512_reduce_add_pd(d);
    }
    const __m512d tb = _mm512_set1_pd(theta[b]);
    for (int v = 0; v < NV; ++v) acc[v] = _mm512_fmadd_pd(x[v], tb, acc[v]);
  }
  for (int v = 0; v < NV; ++v) _mm512_mask_storeu_pd(macc + 8 * v, mask(v), acc[v]);
}

using DPass = void (*)(double*, int, int, const double*, const double*, double*, double*, bool, const double*, int,
                       const double*, int, bool);
DPass d_pass_for(int p) {
  switch ((p + 7) / 8) {
    case 1: return d_pass<1>;
    case 2: return d_pass<2>;
    case 3: return d_pass<3>;
    case 4: return d_pass<4>;
    case 5: return d_pass<5>;
    case 6: return d_pass<6>;
    case 7: return d_pass<7>;
    case 8: return d_pass<8>;
    default: return nullptr;
  }
}
#endif

}  // namespace

SemiParametricRbfNetwork::SemiParametricRbfNetwork(const RbfNetworkOptions& options, int parameters,
                                                   bool consistency)
    : network_(options), parameters_(parameters), consistency_(consistency) {
  if (parameters < 1) {
    throw InvalidArgumentError("SemiParametricRbfNetwork: parameters must be >= 1, got " +
                               std::to_string(parameters));
  }
  k_ = network_.basis_count();
  n_ = network_.outputs();
  const int m = options.update_batch;
  D_.resize(parameters, static_cast<Eigen::Index>(n_) * k_);
  pending_g_.resize(k_, m);
  pending_e_.resize(parameters, static_cast<Eigen::Index>(n_) * m);
  M_.resize(parameters, n_);
  f_.resize(n_);
  row_.resize(k_);
  g_dot_theta_.resize(m);
  e_dot_dtheta_.resize(m);
  reset();
}

void SemiParametricRbfNetwork::reset() {
  network_.reset();
  D_.setZero();
  pending_g_.setZero();
  pending_e_.setZero();
  pending_ = 0;
}

std::size_t SemiParametricRbfNetwork::memory_bytes() const {
  return network_.memory_bytes() +
         sizeof(double) * static_cast<std::size_t>(D_.size() + pending_g_.size() + pending_e_.size() +
                                                   M_.size() + f_.size() + row_.size() + g_dot_theta_.size() +
                                                   e_dot_dtheta_.size()) +
         sizeof(*this) - sizeof(RbfNetwork);
}

Eigen::MatrixXd SemiParametricRbfNetwork::sensitivity(int output) const {
  if (output < 0 || output >= n_) {
    throw InvalidArgumentError("SemiParametricRbfNetwork::sensitivity: output must be in [0, " +
                               std::to_string(n_) + "), got " + std::to_string(output));
  }
  const int m = network_.options().update_batch;
  Eigen::MatrixXd d = D_.middleCols(static_cast<Eigen::Index>(output) * k_, k_).transpose();
  d.noalias() += pending_g_.leftCols(pending_) *
                 pending_e_.middleCols(static_cast<Eigen::Index>(output) * m, pending_).transpose();
  return d;
}

void SemiParametricRbfNetwork::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) {
  network_.predict(x, y);
}

void SemiParametricRbfNetwork::pass_over_d(const VectorRef& dtheta, bool transform, bool contract) {
  const int m = network_.options().update_batch;
  const Eigen::VectorXd& theta = network_.theta_;
  Eigen::MatrixXd& W = network_.W_;
  const bool fold = pending_ == m;
  if (contract) M_.setZero();
#if defined(__AVX512F__)
  if (const DPass kernel = d_pass_for(parameters_)) {
    // One read of D (and one write when folding): W row a is strided in W (column-major n x k),
    // so its increments gather in row_ first.
    for (int a = 0; a < n_; ++a) {
      row_.setZero();
      kernel(D_.data() + static_cast<std::size_t>(a) * k_ * parameters_, parameters_, k_, theta.data(), dtheta.data(),
             row_.data(), M_.col(a).data(), fold, pending_e_.data() + static_cast<std::size_t>(a) * m * parameters_, m,
             pending_g_.data(), k_, transform);
      if (transform) W.row(a) += row_.transpose();
    }
    if (!contract) M_.setZero();
  } else
#endif
  for (int a = 0; a < n_; ++a) {
    const Eigen::Index base = static_cast<Eigen::Index>(a) * k_;
    const auto E_a = pending_e_.middleCols(static_cast<Eigen::Index>(a) * m, m);
    for (int b0 = 0; b0 < k_; b0 += kBlock) {
      const int nb = std::min(kBlock, k_ - b0);
      auto block = D_.middleCols(base + b0, nb);
      if (fold) block.noalias() += E_a * pending_g_.middleRows(b0, nb).transpose();
      if (transform) W.row(a).segment(b0, nb).noalias() += dtheta.transpose() * block;
      if (contract) M_.col(a).noalias() += block * theta.segment(b0, nb);
    }
  }
  if (fold) {
    pending_ = 0;
  } else if (pending_ > 0) {
    // The held-back terms: D[a] += g_s E_s[a, :] for each pending s.
    const auto G = pending_g_.leftCols(pending_);
    if (contract) g_dot_theta_.head(pending_).noalias() = G.transpose() * theta;
    for (int a = 0; a < n_; ++a) {
      const auto E_a = pending_e_.middleCols(static_cast<Eigen::Index>(a) * m, pending_);
      if (transform) {
        e_dot_dtheta_.head(pending_).noalias() = E_a.transpose() * dtheta;
        row_.noalias() = G * e_dot_dtheta_.head(pending_);
        W.row(a) += row_.transpose();
      }
      if (contract) M_.col(a).noalias() += E_a * g_dot_theta_.head(pending_);
    }
  }
}

void SemiParametricRbfNetwork::apply_parameter_change(const VectorRef& dtheta) {
  check_vector("apply_parameter_change", "dtheta", dtheta, parameters_);
  pass_over_d(dtheta, true, false);
}

void SemiParametricRbfNetwork::check_step(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                                          const VectorRef& theta, const VectorRef& dtheta) const {
  check_vector("learn", "x", x, network_.inputs());
  check_vector("learn", "tau", tau, n_);
  check_vector("learn", "theta", theta, parameters_);
  check_vector("learn", "dtheta", dtheta, parameters_);
  if (Y.rows() != n_ || Y.cols() != parameters_) {
    throw DimensionError("SemiParametricRbfNetwork::learn: Y must be " + std::to_string(n_) + " x " +
                         std::to_string(parameters_) + ", got " + size_text(Y.rows()) + " x " +
                         size_text(Y.cols()));
  }
  if (!Y.allFinite()) throw NonFiniteError("SemiParametricRbfNetwork::learn: Y is not finite");
}

void SemiParametricRbfNetwork::learn(const VectorRef& x, const VectorRef& tau, const MatrixRef& Y,
                                     const VectorRef& theta, const VectorRef& dtheta) {
  check_step(x, tau, Y, theta, dtheta);
  RbfNetwork& net = network_;
  net.compute_activations(x, net.theta_);
  // One pass over D: the transform and the contraction M = D x_2 Theta (D is not changed by the
  // transform, so the contraction can share the pass).
  pass_over_d(dtheta, consistency_, true);
  f_.noalias() = tau - Y * theta;
  net.e_.noalias() = f_ - net.W_ * net.theta_;
  net.gain_step();
  const bool sparse = net.options_.activation_threshold > 0.0;
  const Eigen::VectorXd& g = net.g_;
  // E = -Y - M^T, kept transposed in M_ (p x n).
  M_ = -(Y.transpose() + M_);
  if (sparse) {
    for (int i = 0; i < net.active_count_; ++i) {
      const int b = net.active_[static_cast<std::size_t>(i)];
      net.W_.col(b) += g[b] * net.e_;
      for (int a = 0; a < n_; ++a) D_.col(static_cast<Eigen::Index>(a) * k_ + b) += g[b] * M_.col(a);
    }
  } else {
    net.W_.noalias() += net.e_ * g.transpose();
    const int m = net.options_.update_batch;
    pending_g_.col(pending_) = g;
    for (int a = 0; a < n_; ++a) pending_e_.col(static_cast<Eigen::Index>(a) * m + pending_) = M_.col(a);
    ++pending_;
  }
  ++net.samples_;
}

}  // namespace ardl::learning
