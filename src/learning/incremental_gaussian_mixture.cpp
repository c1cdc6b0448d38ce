#include "ardl/learning/incremental_gaussian_mixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Cholesky>
#include <sstream>

#include "learning_checks.hpp"

namespace ardl::learning {

namespace {

constexpr const char* kWho = "IncrementalGaussianMixture";
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The regularised incomplete gamma functions P(a, x) and Q(a, x) = 1 - P(a, x), each to full
/// relative accuracy on the side it is computed on (series below x = a + 1, continued fraction
/// above).
void incomplete_gamma(double a, double x, double& P, double& Q) {
  if (x <= 0.0) {
    P = 0.0;
    Q = 1.0;
    return;
  }
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    // P = x^a e^-x / Gamma(a) * sum_n x^n / (a (a + 1) ... (a + n))
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) <= std::abs(sum) * 1e-17) break;
    }
    P = std::exp(log_prefix) * sum;
    Q = 1.0 - P;
  } else {
    // Q = x^a e^-x / Gamma(a) * 1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - 2 (2 - a) / ...)),
    // evaluated by the modified Lentz method.
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 10000; ++i) {
      const double an = -i * (i - a);
      b += 2.0;
      d = an * d + b;
      if (std::abs(d) < tiny) d = tiny;
      c = b + an / c;
      if (std::abs(c) < tiny) c = tiny;
      d = 1.0 / d;
      const double step = d * c;
      h *= step;
      if (std::abs(step - 1.0) <= 1e-16) break;
    }
    Q = std::exp(log_prefix) * h;
    P = 1.0 - Q;
  }
}

/// The x with P(X <= x) = p and P(X > x) = q (p + q = 1, each given accurately) for a
/// chi-square X with k degrees of freedom.
double chi_square_solve(int k, double p, double q) {
  const double a = 0.5 * k;
  const bool lower = p <= 0.5;
  const double tail = lower ? p : q;
  // Normal quantile of the tail (Abramowitz & Stegun 26.2.23, |error| < 4.5e-4), then
  // Wilson-Hilferty: x = k (1 - 2 / (9k) + z sqrt(2 / (9k)))^3.
  const double t = std::sqrt(-2.0 * std::log(tail));
  double z = t - (2.515517 + 0.802853 * t + 0.010328 * t * t) /
                     (1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t * t * t);
  if (lower) z = -z;
  const double c = 2.0 / (9.0 * k);
  double x = k * std::pow(std::max(1.0 - c + z * std::sqrt(c), 0.0), 3);
  // Lower tail of small k: P(a, x / 2) ~ (x / 2)^a / Gamma(a + 1).
  const double x_small = 2.0 * std::exp((std::log(p) + std::lgamma(a + 1.0)) / a);
  if (lower && (x <= 0.0 || x_small < x)) x = x_small;
  if (!(x > 0.0)) x = k;
  const double log_norm = a * std::log(2.0) + std::lgamma(a);
  double lo = 0.0, hi = kInf;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double P = 0.0, Q = 0.0;
    incomplete_gamma(a, 0.5 * x, P, Q);
    const double f = lower ? P - p : q - Q;  // increasing in x on both sides
    if (f == 0.0) return x;
    if (f > 0.0)
      hi = x;
    else
      lo = x;
    const double density = std::exp((a - 1.0) * std::log(x) - 0.5 * x - log_norm);
    double next = density > 0.0 ? x - f / density : std::nan("");
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * x;
    if (std::abs(next - x) <= 1e-15 * x) return next;
    x = next;
  }
  return x;
}

/// In-place Cholesky factor (lower triangle) of the n x n column-major matrix a; false unless
/// a is positive definite. The strict upper triangle is left as it was.
bool cholesky_in_place(double* __restrict a, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[j + j * n];
    for (int k = 0; k < j; ++k) d -= a[j + k * n] * a[j + k * n];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    a[j + j * n] = d;
    const double inverse = 1.0 / d;
    for (int i = j + 1; i < n; ++i) {
      double v = a[i + j * n];
      for (int k = 0; k < j; ++k) v -= a[i + k * n] * a[j + k * n];
      a[i + j * n] = v * inverse;
    }
  }
  return true;
}

/// b <- L^{-1} b for the lower factor l (n x n, column-major).
void solve_lower(const double* __restrict l, int n, double* __restrict b) {
  for (int j = 0; j < n; ++j) {
    const double v = b[j] / l[j + j * n];
    b[j] = v;
    for (int i = j + 1; i < n; ++i) b[i] -= l[i + j * n] * v;
  }
}

/// b <- L^{-T} b for the lower factor l (n x n, column-major).
void solve_lower_transpose(const double* __restrict l, int n, double* __restrict b) {
  for (int j = n - 1; j >= 0; --j) {
    double v = b[j];
    for (int i = j + 1; i < n; ++i) v -= l[i + j * n] * b[i];
    b[j] = v / l[j + j * n];
  }
}

/// y[0, B) = A[0, B) x for the column-major A (leading dimension lda, `cols` columns): B rows
/// accumulated in registers over the columns.
template <int B>
inline void multiply_block(const double* __restrict A, std::ptrdiff_t lda, int cols,
                           const double* __restrict x, double* __restrict y) {
  double acc[B] = {};
  for (int c = 0; c < cols; ++c) {
    const double a = x[c];
    const double* __restrict column = A + c * lda;
    for (int i = 0; i < B; ++i) acc[i] += column[i] * a;
  }
  for (int i = 0; i < B; ++i) y[i] = acc[i];
}

/// y = A x for the column-major rows x cols matrix A with leading dimension lda; rows is a
/// multiple of 8 (the storage is padded to it).
void multiply(const double* __restrict A, std::ptrdiff_t lda, int rows, int cols,
              const double* __restrict x, double* __restrict y) {
  int r = 0;
  for (; rows - r > 32; r += 32) multiply_block<32>(A + r, lda, cols, x, y + r);
  switch (rows - r) {
    case 32: multiply_block<32>(A + r, lda, cols, x, y + r); break;
    case 24: multiply_block<24>(A + r, lda, cols, x, y + r); break;
    case 16: multiply_block<16>(A + r, lda, cols, x, y + r); break;
    case 8: multiply_block<8>(A + r, lda, cols, x, y + r); break;
    default: break;
  }
}

/// n rounded up to a multiple of 8.
int padded(int n) { return (n + 7) / 8 * 8; }

void check_dof_and_probability(const char* who, int dof, const char* name, double value) {
  if (dof < 1) detail::throw_invalid(who, "dof is " + std::to_string(dof) + ", expected at least 1");
  if (!(value > 0.0 && value < 1.0)) {
    std::ostringstream s;
    s << name << " is " << value << ", expected in (0, 1)";
    detail::throw_invalid(who, s.str());
  }
}

void check_positive_finite(const char* argument, double value) {
  if (!(value > 0.0 && std::isfinite(value))) {
    std::ostringstream s;
    s << argument << " is " << value << ", expected positive and finite";
    detail::throw_invalid(kWho, s.str());
  }
}

/// A checked options struct (the member initialisers read the options before the body runs).
const IncrementalGaussianMixtureOptions& checked(const IncrementalGaussianMixtureOptions& o) {
  if (o.inputs < 1)
    detail::throw_invalid(kWho, "options.inputs is " + std::to_string(o.inputs) + ", expected at least 1");
  if (o.outputs < 1)
    detail::throw_invalid(kWho, "options.outputs is " + std::to_string(o.outputs) + ", expected at least 1");
  if (o.range.size() != o.inputs + o.outputs)
    throw DimensionError(std::string(kWho) + "(): options.range has size " +
                         std::to_string(o.range.size()) + ", expected inputs + outputs = " +
                         std::to_string(o.inputs + o.outputs));
  for (Eigen::Index i = 0; i < o.range.size(); ++i)
    check_positive_finite(("options.range[" + std::to_string(i) + "]").c_str(), o.range[i]);
  check_positive_finite("options.delta", o.delta);
  if (!(o.novelty > 0.0 && o.novelty < 1.0)) {
    std::ostringstream s;
    s << "options.novelty is " << o.novelty << ", expected in (0, 1)";
    detail::throw_invalid(kWho, s.str());
  }
  if (o.max_components < 1)
    detail::throw_invalid(kWho, "options.max_components is " + std::to_string(o.max_components) +
                                    ", expected at least 1");
  if (!std::isfinite(o.min_age)) detail::throw_invalid(kWho, "options.min_age is not finite");
  if (!std::isfinite(o.min_support)) detail::throw_invalid(kWho, "options.min_support is not finite");
  if (!(o.max_support >= 1.0)) {
    std::ostringstream s;
    s << "options.max_support is " << o.max_support << ", expected at least 1";
    detail::throw_invalid(kWho, s.str());
  }
  return o;
}

}  // namespace

double chi_square_quantile(int dof, double p) {
  check_dof_and_probability("chi_square_quantile", dof, "p", p);
  return chi_square_solve(dof, p, 1.0 - p);
}

double chi_square_critical_value(int dof, double alpha) {
  check_dof_and_probability("chi_square_critical_value", dof, "alpha", alpha);
  return chi_square_solve(dof, 1.0 - alpha, alpha);
}

IncrementalGaussianMixture::IncrementalGaussianMixture(const IncrementalGaussianMixtureOptions& options)
    : options_(checked(options)),
      nx_(options.inputs),
      ny_(options.outputs),
      d_(options.inputs + options.outputs),
      max_(options.max_components) {
  threshold_ = chi_square_critical_value(d_, options.novelty);
  min_age_ = options.min_age >= 0.0 ? options.min_age : 2.0 * d_;
  min_support_ = options.min_support >= 0.0 ? options.min_support : d_ + 1.0;
  forgetting_ = std::isfinite(options.max_support) ? 1.0 - 1.0 / options.max_support : 1.0;
  const Eigen::ArrayXd sigma = options.delta * options.range.array();
  precision_ini_ = sigma.square().inverse().matrix();
  log_det_ini_ = 2.0 * sigma.log().sum();

  means_ = Eigen::MatrixXd::Zero(d_, max_);
  ld_ = padded(d_);
  precisions_ = Eigen::MatrixXd::Zero(ld_, static_cast<Eigen::Index>(d_) * max_);
  log_det_ = support_ = age_ = Eigen::VectorXd::Zero(max_);
  u_ = Eigen::MatrixXd::Zero(ld_, max_);
  distance_ = log_weight_ = Eigen::VectorXd::Zero(max_);
  e_ = t_ = Eigen::VectorXd::Zero(ld_);
  y_j_ = Eigen::MatrixXd::Zero(ny_, max_);
  lds_ = padded(ny_);
  shears_ = Eigen::MatrixXd::Zero(lds_, static_cast<Eigen::Index>(nx_) * max_);
  shear_product_ = Eigen::VectorXd::Zero(lds_);
  factors_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(ny_) * ny_, max_);
  factor_state_.assign(static_cast<std::size_t>(max_), kFactorStale);
  sheared_.assign(static_cast<std::size_t>(max_), 0);
  g_ = Eigen::MatrixXd::Zero(ny_, nx_);
  inverse_yy_ = Eigen::MatrixXd::Zero(ny_, ny_);
  h_ = solve_ = Eigen::VectorXd::Zero(ny_);
}

void IncrementalGaussianMixture::reset() {
  count_ = 0;
  created_last_ = false;
  updated_last_ = 0;
}

void IncrementalGaussianMixture::check_index(const char* who, int j) const {
  if (j < 0 || j >= count_)
    throw DimensionError(std::string(who) + "(): component " + std::to_string(j) +
                         " does not exist (components() = " + std::to_string(count_) + ")");
}

VectorRef IncrementalGaussianMixture::mean(int j) const {
  check_index("IncrementalGaussianMixture::mean", j);
  return means_.col(j);
}

Eigen::MatrixXd IncrementalGaussianMixture::precision(int j) const {
  check_index("IncrementalGaussianMixture::precision", j);
  // Lambda = T^-T Lambda~ T^-1 with T^-1 = [1 0; S 1].
  Eigen::MatrixXd Ti = Eigen::MatrixXd::Identity(d_, d_);
  Ti.bottomLeftCorner(ny_, nx_) =
      shears_.block(0, static_cast<Eigen::Index>(j) * nx_, ny_, nx_);
  const Eigen::MatrixXd L = precisions_.block(0, static_cast<Eigen::Index>(j) * d_, d_, d_);
  return Ti.transpose() * L * Ti;
}

double IncrementalGaussianMixture::log_determinant(int j) const {
  check_index("IncrementalGaussianMixture::log_determinant", j);
  return log_det_[j];
}

double IncrementalGaussianMixture::prior(int j) const {
  check_index("IncrementalGaussianMixture::prior", j);
  return support_[j] / support_.head(count_).sum();
}

double IncrementalGaussianMixture::support(int j) const {
  check_index("IncrementalGaussianMixture::support", j);
  return support_[j];
}

double IncrementalGaussianMixture::age(int j) const {
  check_index("IncrementalGaussianMixture::age", j);
  return age_[j];
}

std::size_t IncrementalGaussianMixture::memory_bytes() const {
  const std::size_t doubles = means_.size() + precisions_.size() + log_det_.size() + support_.size() +
                              age_.size() + u_.size() + distance_.size() + log_weight_.size() +
                              e_.size() + t_.size() + y_j_.size() + shears_.size() + g_.size() +
                              inverse_yy_.size() + factors_.size() + shear_product_.size() + h_.size() + solve_.size() +
                              precision_ini_.size();
  const std::size_t flags = sheared_.capacity() + factor_state_.capacity();
  return sizeof(*this) + doubles * sizeof(double) + flags;
}

void IncrementalGaussianMixture::set_component(int j, const VectorRef& mean, double support,
                                               double age) {
  means_.col(j) = mean;
  support_[j] = support;
  age_[j] = age;
}

void IncrementalGaussianMixture::create(const VectorRef& z) {
  int j = count_;
  if (count_ < max_)
    ++count_;
  else
    support_.head(count_).minCoeff(&j);
  set_component(j, z, 1.0, 1.0);
  auto L = precisions_.block(0, static_cast<Eigen::Index>(j) * d_, d_, d_);
  L.setZero();
  L.diagonal() = precision_ini_;
  log_det_[j] = log_det_ini_;
  clear_shear(j);
  factor_state_[j] = kFactorStale;
  created_last_ = true;
}

void IncrementalGaussianMixture::remove(int j) {
  const int last = count_ - 1;
  if (j != last) {
    means_.col(j) = means_.col(last);
    precisions_.block(0, static_cast<Eigen::Index>(j) * d_, d_, d_) =
        precisions_.block(0, static_cast<Eigen::Index>(last) * d_, d_, d_);
    log_det_[j] = log_det_[last];
    shears_.middleCols(static_cast<Eigen::Index>(j) * nx_, nx_) =
        shears_.middleCols(static_cast<Eigen::Index>(last) * nx_, nx_);
    sheared_[j] = sheared_[last];
    factors_.col(j) = factors_.col(last);
    factor_state_[j] = factor_state_[last];
    support_[j] = support_[last];
    age_[j] = age_[last];
  }
  count_ = last;
}

void IncrementalGaussianMixture::prune() {
  for (int j = count_ - 1; j >= 0; --j)
    if (age_[j] > min_age_ && support_[j] < min_support_) remove(j);
}

void IncrementalGaussianMixture::learn(const VectorRef& z) {
  constexpr const char* who = "IncrementalGaussianMixture::learn";
  detail::check_size(who, "z", z, d_);
  detail::check_finite(who, "z", z);
  created_last_ = false;
  updated_last_ = 0;
  if (count_ == 0) {
    create(z);
    return;
  }
  // Squared distances d_j^2 = e^T Lambda e, keeping u = Lambda e for the update.
  double nearest = kInf;
  double* __restrict e = e_.data();
  const double* __restrict zp = z.data();
  for (int j = 0; j < count_; ++j) {
    const double* __restrict mu = means_.col(j).data();
    for (int r = 0; r < d_; ++r) e[r] = zp[r] - mu[r];
    shear_forward(j, e);
    double* __restrict u = u_.col(j).data();
    multiply(precision_data(j), ld_, ld_, d_, e, u);
    double s = 0.0;
    for (int r = 0; r < d_; ++r) s += e[r] * u[r];
    distance_[j] = s;
    nearest = std::min(nearest, s);
  }
  if (nearest >= threshold_ &&
      (count_ < max_ || options_.capacity_policy == CapacityPolicy::ReplaceWeakest)) {
    create(z);
    prune();
    return;
  }
  // Posteriors p(j|z) ~ sp_j N(z; mu_j, C_j), by log-sum-exp.
  double top = -kInf;
  for (int j = 0; j < count_; ++j) {
    log_weight_[j] = std::log(support_[j]) - 0.5 * (distance_[j] + log_det_[j]);
    top = std::max(top, log_weight_[j]);
  }
  double total = 0.0;
  for (int j = 0; j < count_; ++j) total += (log_weight_[j] = std::exp(log_weight_[j] - top));
  for (int j = 0; j < count_; ++j) {
    const double posterior = log_weight_[j] / total;
    age_[j] += 1.0;
    const double sp = forgetting_ * support_[j] + posterior;
    support_[j] = sp;
    const double w = std::min(posterior / sp, 0.5);
    // An update below the rounding of Lambda (w (1 + s) < 2^-56) is skipped: it would change
    // nothing but cost D^2 products on subnormal numbers.
    if (!(w * (1.0 + distance_[j]) > 0x1p-56)) continue;
    ++updated_last_;
    factor_state_[j] = kFactorStale;
    double* __restrict mu = means_.col(j).data();
    for (int r = 0; r < d_; ++r) mu[r] += w * (zp[r] - mu[r]);
    // Lambda <- [Lambda - w u u^T / (1 + w s)] / (1 - w), one pass over the columns (the same
    // expression for (r, c) and (c, r): Lambda stays exactly symmetric).
    const double s = distance_[j];
    const double scale = 1.0 / (1.0 - w), coefficient = scale * w / (1.0 + w * s);
    double* __restrict L = precision_data(j);
    const double* __restrict u = u_.col(j).data();
    for (int c = 0; c < d_; ++c) {
      const double f = coefficient * u[c];
      double* __restrict column = L + static_cast<std::ptrdiff_t>(c) * ld_;
      for (int r = 0; r < ld_; ++r) column[r] = scale * column[r] - f * u[r];
    }
    log_det_[j] += d_ * std::log1p(-w) + std::log1p(w * s);
  }
  prune();
}

const double* IncrementalGaussianMixture::factor_yy(int j) {
  double* __restrict f = factors_.col(j).data();
  if (factor_state_[j] == kFactorStale) {
    const double* __restrict L = precision_data(j);
    for (int c = 0; c < ny_; ++c)
      for (int r = c; r < ny_; ++r) f[r + c * ny_] = L[(nx_ + r) + static_cast<std::ptrdiff_t>(nx_ + c) * ld_];
    factor_state_[j] = cholesky_in_place(f, ny_) ? kFactorValid : kFactorFailed;
  }
  return factor_state_[j] == kFactorValid ? f : nullptr;
}

void IncrementalGaussianMixture::regress(const char* who, const VectorRef& x,
                                         Eigen::Ref<Eigen::VectorXd> y,
                                         Eigen::Ref<Eigen::MatrixXd>* variance) {
  detail::check_size(who, "x", x, nx_);
  detail::check_size(who, "y", y, ny_);
  if (variance) detail::check_size(who, "variance", *variance, ny_, ny_);
  detail::check_finite(who, "x", x);
  y.setZero();
  if (variance) variance->setZero();
  if (count_ == 0) return;
  const bool any_mature = (age_.head(count_).array() >= min_age_).any();
  double top = -kInf;
  double* __restrict dx = e_.data();
  double* __restrict t = t_.data();
  double* __restrict b = solve_.data();
  const double* __restrict xp = x.data();
  for (int j = 0; j < count_; ++j) {
    log_weight_[j] = -kInf;
    if (any_mature && age_[j] < min_age_) continue;
    const double* __restrict mu = means_.col(j).data();
    for (int r = 0; r < nx_; ++r) dx[r] = xp[r] - mu[r];
    for (int r = 0; r < ny_; ++r) dx[nx_ + r] = 0.0;
    // With e = T^-1 [dx; 0] = [dx; S dx] and t = Lambda~ e: Lambda [dx; 0] = T^-T t, so
    // Lambda_yx dx = t_y and dx^T Lambda_xx dx = e^T t.
    shear_forward(j, dx);
    multiply(precision_data(j), ld_, ld_, d_, dx, t);
    double q = 0.0;
    for (int r = 0; r < d_; ++r) q += dx[r] * t[r];
    const double* __restrict factor = factor_yy(j);
    if (!factor) continue;
    for (int r = 0; r < ny_; ++r) b[r] = t[nx_ + r];
    solve_lower(factor, ny_, b);  // a = L^-1 Lambda_yx dx
    double reduction = 0.0, product = 1.0;
    for (int r = 0; r < ny_; ++r) {
      reduction += b[r] * b[r];
      product *= factor[r + r * ny_];
    }
    // log|Lambda_yy| / 2 = log prod L_ii: one logarithm unless the product leaves the normal
    // range.
    double log_det_yy = 0.0;
    if (std::isnormal(product)) {
      log_det_yy = std::log(product);
    } else {
      for (int r = 0; r < ny_; ++r) log_det_yy += std::log(factor[r + r * ny_]);
    }
    solve_lower_transpose(factor, ny_, b);  // Lambda_yy^-1 Lambda_yx dx
    double* __restrict yj = y_j_.col(j).data();
    for (int r = 0; r < ny_; ++r) yj[r] = mu[nx_ + r] - b[r];
    log_weight_[j] = std::log(support_[j]) - 0.5 * (q - reduction) - 0.5 * log_det_[j] - log_det_yy;
    top = std::max(top, log_weight_[j]);
  }
  if (top == -kInf) return;
  double total = 0.0;
  for (int j = 0; j < count_; ++j)
    total += (log_weight_[j] = log_weight_[j] == -kInf ? 0.0 : std::exp(log_weight_[j] - top));
  for (int j = 0; j < count_; ++j)
    if (log_weight_[j] > 0.0) y.noalias() += (log_weight_[j] / total) * y_j_.col(j);
  if (!variance) return;
  Eigen::Ref<Eigen::MatrixXd>& V = *variance;
  for (int j = 0; j < count_; ++j) {
    if (!(log_weight_[j] > 0.0)) continue;
    const double w = log_weight_[j] / total;
    const double* __restrict factor = factor_yy(j);
    for (int c = 0; c < ny_; ++c) {  // column c of Lambda_yy^-1
      double* __restrict column = inverse_yy_.col(c).data();
      for (int r = 0; r < ny_; ++r) column[r] = r == c ? 1.0 : 0.0;
      solve_lower(factor, ny_, column);
      solve_lower_transpose(factor, ny_, column);
    }
    V += w * inverse_yy_;
    V.noalias() += w * y_j_.col(j) * y_j_.col(j).transpose();
  }
  V.noalias() -= y * y.transpose();
}

void IncrementalGaussianMixture::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) {
  regress("IncrementalGaussianMixture::predict", x, y, nullptr);
}

void IncrementalGaussianMixture::predict(const VectorRef& x, Eigen::Ref<Eigen::VectorXd> y,
                                         Eigen::Ref<Eigen::MatrixXd> variance) {
  regress("IncrementalGaussianMixture::predict", x, y, &variance);
}

void IncrementalGaussianMixture::shear_forward(int j, double* __restrict e) {
  if (!sheared_[j]) return;
  double* __restrict s = shear_product_.data();
  multiply(shear_data(j), lds_, lds_, nx_, e, s);  // S e_x, S's rows padded to lds_
  for (int k = 0; k < ny_; ++k) e[nx_ + k] += s[k];
}

void IncrementalGaussianMixture::apply_transform(int j, const VectorRef& h, const MatrixRef& G) {
  double* __restrict mu = means_.col(j).data();
  for (int r = 0; r < ny_; ++r) mu[nx_ + r] -= h[r];
  // T(S) T(G) = T(S + G): the maps compose by adding their slopes.
  double* __restrict S = shear_data(j);
  for (int r = 0; r < nx_; ++r)
    for (int k = 0; k < ny_; ++k) S[k + static_cast<std::ptrdiff_t>(r) * lds_] += G(k, r);
  sheared_[j] = 1;
}

void IncrementalGaussianMixture::transform(int j, const VectorRef& h, const MatrixRef& G) {
  constexpr const char* who = "IncrementalGaussianMixture::transform";
  check_index(who, j);
  detail::check_size(who, "h", h, ny_);
  detail::check_size(who, "G", G, ny_, nx_);
  detail::check_finite(who, "h", h);
  detail::check_finite(who, "G", G);
  apply_transform(j, h, G);
}

void IncrementalGaussianMixture::transform(const ComponentMap& map) {
  constexpr const char* who = "IncrementalGaussianMixture::transform";
  for (int j = 0; j < count_; ++j) {
    map(means_.col(j).head(nx_), h_, g_);
    detail::check_finite(who, "h", h_);
    detail::check_finite(who, "G", g_);
    apply_transform(j, h_, g_);
  }
}

void IncrementalGaussianMixture::insert(const VectorRef& mean, const MatrixRef& covariance,
                                        double support, double age) {
  constexpr const char* who = "IncrementalGaussianMixture::insert";
  detail::check_size(who, "mean", mean, d_);
  detail::check_size(who, "covariance", covariance, d_, d_);
  detail::check_finite(who, "mean", mean);
  detail::check_finite(who, "covariance", covariance);
  if (!(support > 0.0 && std::isfinite(support)))
    detail::throw_invalid(who, "support is not positive and finite");
  if (!std::isfinite(age)) detail::throw_invalid(who, "age is not finite");
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() != Eigen::Success || !((covariance - covariance.transpose()).norm() <=
                                        1e-12 * covariance.norm()))
    detail::throw_invalid(who, "covariance is not symmetric positive definite");
  int j = count_;
  if (count_ < max_)
    ++count_;
  else
    support_.head(count_).minCoeff(&j);
  set_component(j, mean, support, age);
  auto L = precisions_.block(0, static_cast<Eigen::Index>(j) * d_, d_, d_);
  L.setIdentity();
  llt.solveInPlace(L);
  L = (0.5 * (L + L.transpose())).eval();
  log_det_[j] = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  clear_shear(j);
  factor_state_[j] = kFactorStale;
}

void IncrementalGaussianMixture::clear_shear(int j) {
  shears_.middleCols(static_cast<Eigen::Index>(j) * nx_, nx_).setZero();
  sheared_[j] = 0;
}

}  // namespace ardl::learning
