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

inline std::size_t column_offset(int j) {
  return static_cast<std::size_t>(j) * static_cast<std::size_t>(j + 1) / 2;
}

// One column c = P[0..j, j] of the packed upper triangle in the product u = P theta: returns
// sum_{i <= j} c_i theta_i (the entry u_j gets from this column) and adds c_i theta_j to u_i for
// i < j, in one pass over c (the column is read from memory once; u and theta stay in L1).
inline double symmetric_column(const double* c, const double* theta, double* u, int j) {
  const double tj = theta[j];
  double s = 0.0;
  int i = 0;
#if defined(__AVX512F__)
  __m512d acc0 = _mm512_setzero_pd(), acc1 = _mm512_setzero_pd();
  const __m512d vt = _mm512_set1_pd(tj);
  for (; i + 16 <= j; i += 16) {
    const __m512d c0 = _mm512_loadu_pd(c + i), c1 = _mm512_loadu_pd(c + i + 8);
    acc0 = _mm512_fmadd_pd(c0, _mm512_loadu_pd(theta + i), acc0);
    acc1 = _mm512_fmadd_pd(c1, _mm512_loadu_pd(theta + i + 8), acc1);
    _mm512_storeu_pd(u + i, _mm512_fmadd_pd(c0, vt, _mm512_loadu_pd(u + i)));
    _mm512_storeu_pd(u + i + 8, _mm512_fmadd_pd(c1, vt, _mm512_loadu_pd(u + i + 8)));
  }
  s = _mm512_reduce_add_pd(_mm512_add_pd(acc0, acc1));
#endif
  for (; i < j; ++i) {
    s += c[i] * theta[i];
    u[i] += c[i] * tj;
  }
  return s + c[j] * tj;
}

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
  P_.assign(column_offset(k), 0.0);
  pending_u_.resize(k, m);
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
  for (int j = 0; j < options_.basis_count; ++j) P_[column_offset(j) + static_cast<std::size_t>(j)] = options_.p0;
  scale_ = 1.0;
  pending_ = 0;
  pending_u_.setZero();
  pending_alpha_.setZero();
  theta_.setZero();
  g_.setZero();
  samples_ = 0;
  active_count_ = 0;
}

std::size_t RbfNetwork::memory_bytes() const {
  const std::size_t doubles =
      P_.size() + static_cast<std::size_t>(pending_u_.size() + pending_alpha_.size() + pending_dot_.size() +
                                           W_.size() + centres_.size() + centre_norms_.size() +
                                           lower_.size() + inverse_range_.size() + z_.size() +
                                           theta_.size() + u_.size() + g_.size() + e_.size() +
                                           theta_active_.size() + u_active_.size());
  return doubles * sizeof(double) + active_.size() * sizeof(int) + sizeof(*this);
}

Eigen::MatrixXd RbfNetwork::gain() const {
  const int k = options_.basis_count;
  Eigen::MatrixXd P(k, k);
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i <= j; ++i) P(i, j) = P(j, i) = P_[column_offset(j) + static_cast<std::size_t>(i)];
  }
  for (int s = 0; s < pending_; ++s) {
    P.noalias() -= pending_alpha_[s] * pending_u_.col(s) * pending_u_.col(s).transpose();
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
  double* const P = P_.data();
  u_.setZero();
  if (pending_ == options_.update_batch) {
    // Fold the pending terms into the stored triangle, column by column, and form u = P Theta
    // from each updated column while it is in cache: P_stored <- scale (P_stored - U A U^T).
    const int m = pending_;
    for (int j = 0; j < k; ++j) {
      Eigen::Map<Eigen::VectorXd> column(P + column_offset(j), j + 1);
      pending_dot_.noalias() = pending_alpha_.cwiseProduct(pending_u_.row(j).transpose());
      column.noalias() -= pending_u_.topLeftCorner(j + 1, m) * pending_dot_;
      column *= scale_;
      u_[j] += symmetric_column(column.data(), theta_.data(), u_.data(), j);
    }
    scale_ = 1.0;
    pending_ = 0;
  } else {
    for (int j = 0; j < k; ++j) {
      u_[j] += symmetric_column(P + column_offset(j), theta_.data(), u_.data(), j);
    }
    if (pending_ > 0) {
      auto U = pending_u_.leftCols(pending_);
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
  pending_u_.col(pending_) = u_;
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
        P[column_offset(j) + static_cast<std::size_t>(i)] = 0.0;
      else
        P[column_offset(i) + static_cast<std::size_t>(j)] = 0.0;
    }
  }
  // u_A = P_AA Theta_A from the upper triangle.
  for (int b = 0; b < count; ++b) {
    const double* column = P + column_offset(A[b]);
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
    double* column = P + column_offset(A[b]);
    const double ub = u[b] * inverse_sigma;
    for (int a = 0; a <= b; ++a) column[A[a]] = (column[A[a]] - u[a] * ub) * inverse_rho;
  }
  for (int a = 0; a < count; ++a) g_[A[a]] = u[a] * inverse_sigma;
}

}  // namespace ardl::learning
