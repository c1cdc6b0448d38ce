// The incremental Gaussian mixture (FIGMN in precision form), its regression, the consistency
// transform and the semi-parametric residual model (docs/algorithms.md §9, §10 items 15-16).
// malloc is interposed in this executable (allocation_counter.hpp) for the no-allocation checks.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ardl/core/errors.hpp"
#include "ardl/learning/incremental_gaussian_mixture.hpp"
#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"
#include "support/allocation_counter.hpp"

namespace ardl::test {
namespace {

using learning::CapacityPolicy;
using learning::IncrementalGaussianMixture;
using learning::IncrementalGaussianMixtureOptions;
using learning::SemiParametricGaussianMixture;
using learning::SemiParametricGaussianMixtureOptions;
using Eigen::MatrixXd;
using Eigen::VectorXd;

IncrementalGaussianMixtureOptions make_options(int nx, int ny, double delta, double novelty,
                                               int max_components = 50) {
  IncrementalGaussianMixtureOptions o;
  o.inputs = nx;
  o.outputs = ny;
  o.range = VectorXd::Ones(nx + ny);
  o.delta = delta;
  o.novelty = novelty;
  o.max_components = max_components;
  return o;
}

VectorXd gaussian(std::mt19937& rng, int n, double sigma = 1.0) {
  std::normal_distribution<double> N(0.0, sigma);
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = N(rng);
  return v;
}

MatrixXd random_spd(std::mt19937& rng, int n, double floor = 0.1) {
  MatrixXd A(n, n);
  for (int c = 0; c < n; ++c) A.col(c) = gaussian(rng, n);
  return A * A.transpose() / n + floor * MatrixXd::Identity(n, n);
}

double log_det(const MatrixXd& C) {
  const Eigen::LLT<MatrixXd> llt(C);
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

double relative(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// The same algorithm in covariance form with a direct inverse and log-determinant every step:
// the reference the precision-form fast path is compared with.
struct ReferenceMixture {
  int d, max;
  double threshold, min_age, min_support, forgetting;
  VectorXd c_ini;
  CapacityPolicy policy;
  std::vector<VectorXd> mu;
  std::vector<MatrixXd> C;
  std::vector<double> sp, v;

  explicit ReferenceMixture(const IncrementalGaussianMixture& m)
      : d(m.dimension()), max(m.options().max_components), threshold(m.novelty_threshold()),
        min_age(m.min_age()), min_support(m.min_support()),
        forgetting(std::isfinite(m.options().max_support) ? 1.0 - 1.0 / m.options().max_support : 1.0),
        c_ini((m.options().delta * m.options().range.array()).square().matrix()),
        policy(m.options().capacity_policy) {}

  void create(const VectorXd& z) {
    size_t j = mu.size();
    if (static_cast<int>(mu.size()) < max) {
      mu.emplace_back();
      C.emplace_back();
      sp.push_back(0);
      v.push_back(0);
    } else {
      j = std::min_element(sp.begin(), sp.end()) - sp.begin();
    }
    mu[j] = z;
    C[j] = c_ini.asDiagonal();
    sp[j] = v[j] = 1.0;
  }
  void prune() {
    for (int j = static_cast<int>(mu.size()) - 1; j >= 0; --j)
      if (v[j] > min_age && sp[j] < min_support) {
        const size_t last = mu.size() - 1;
        mu[j] = mu[last];
        C[j] = C[last];
        sp[j] = sp[last];
        v[j] = v[last];
        mu.pop_back();
        C.pop_back();
        sp.pop_back();
        v.pop_back();
      }
  }
  void transform(int nx, const VectorXd& b, const MatrixXd& G) {  // y -> y - b - G x
    const int ny = d - nx;
    MatrixXd T = MatrixXd::Identity(d, d);
    T.bottomLeftCorner(ny, nx) = -G;
    for (size_t j = 0; j < mu.size(); ++j) {
      mu[j].tail(ny) -= b + G * mu[j].head(nx);
      C[j] = T * C[j] * T.transpose();
    }
  }
  void learn(const VectorXd& z) {
    if (mu.empty()) return create(z);
    const size_t K = mu.size();
    std::vector<double> d2(K), lw(K);
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < K; ++j) {
      const VectorXd e = z - mu[j];
      d2[j] = e.dot(C[j].inverse() * e);
      nearest = std::min(nearest, d2[j]);
    }
    if (nearest >= threshold && (static_cast<int>(K) < max || policy == CapacityPolicy::ReplaceWeakest)) {
      create(z);
      return prune();
    }
    double total = 0.0;
    for (size_t j = 0; j < K; ++j) lw[j] = std::log(sp[j]) - 0.5 * d2[j] - 0.5 * log_det(C[j]);
    const double top = *std::max_element(lw.begin(), lw.end());
    for (size_t j = 0; j < K; ++j) total += (lw[j] = std::exp(lw[j] - top));
    for (size_t j = 0; j < K; ++j) {
      const double p = lw[j] / total;
      v[j] += 1;
      sp[j] = forgetting * sp[j] + p;
      const double w = std::min(p / sp[j], 0.5);
      const VectorXd e = z - mu[j];
      mu[j] += w * e;
      C[j] = (1 - w) * C[j] + w * (1 - w) * e * e.transpose();
    }
    prune();
  }
};

// ---- chi-square ---------------------------------------------------------------------------------

TEST(ChiSquare, MatchesKnownQuantiles) {
  struct Case {
    int dof;
    double p, x;
  };
  // Reference values: scipy.stats.chi2.ppf.
  const Case cases[] = {{1, 0.95, 3.841458820694124},   {2, 0.95, 5.991464547107979},
                        {10, 0.99, 23.209251158954356}, {28, 0.9, 37.915922544697075},
                        {28, 0.99, 48.27823577031548},  {100, 0.5, 99.33412923598846},
                        {3, 0.01, 0.11483180189911707}, {1, 1e-6, 1.5707963267957187e-12},
                        {200, 0.999, 267.5405278227572}};
  double worst = 0.0;
  for (const Case& c : cases) {
    const double x = learning::chi_square_quantile(c.dof, c.p);
    worst = std::max(worst, std::abs(x - c.x) / c.x);
    EXPECT_NEAR(x, c.x, 1e-12 * c.x) << c.dof << " " << c.p;
  }
  // Upper tails beyond the resolution of 1 - alpha (scipy.stats.chi2.isf).
  EXPECT_NEAR(learning::chi_square_critical_value(28, 1e-12), 116.28771671716008, 1e-11);
  EXPECT_NEAR(learning::chi_square_critical_value(28, 1e-20), 161.52375038400908, 1e-9);
  EXPECT_NEAR(learning::chi_square_critical_value(28, 0.1), 37.915922544697075, 1e-11);
  RecordProperty("worst_relative_error", std::to_string(worst));
  EXPECT_THROW(learning::chi_square_quantile(0, 0.5), InvalidArgumentError);
  EXPECT_THROW(learning::chi_square_quantile(3, 1.0), InvalidArgumentError);
  EXPECT_THROW(learning::chi_square_critical_value(3, 0.0), InvalidArgumentError);
}

// ---- learning -----------------------------------------------------------------------------------

TEST(IncrementalGaussianMixture, OneComponentEqualsBatchMeanAndCovariance) {
  std::mt19937 rng(1);
  const int nx = 3, ny = 2, D = 5, n = 500;
  IncrementalGaussianMixture m(make_options(nx, ny, 0.5, 1e-12));
  const MatrixXd A = random_spd(rng, D, 0.0).llt().matrixL();
  std::vector<VectorXd> samples;
  for (int i = 0; i < n; ++i) {
    samples.push_back(VectorXd::Constant(D, 0.3) + 0.2 * A * gaussian(rng, D));
    m.learn(samples.back());
    ASSERT_EQ(m.components(), 1);
  }
  VectorXd mean = VectorXd::Zero(D);
  for (const auto& z : samples) mean += z / n;
  MatrixXd S = MatrixXd::Zero(D, D);
  for (const auto& z : samples) S += (z - mean) * (z - mean).transpose();
  const MatrixXd C_ini = VectorXd::Constant(D, 0.25).asDiagonal();
  const MatrixXd C = (C_ini + S) / n;  // the prior C_ini counts as the first sample's scatter
  const double mean_error = (m.mean(0) - mean).norm();
  const double precision_error = relative(m.precision(0), C.inverse());
  const double log_det_error = std::abs(m.log_determinant(0) - log_det(C));
  EXPECT_LT(mean_error, 1e-13);
  EXPECT_LT(precision_error, 1e-11);
  EXPECT_LT(log_det_error, 1e-11);
  EXPECT_DOUBLE_EQ(m.support(0), n);
  EXPECT_DOUBLE_EQ(m.age(0), n);
  std::printf("batch: mean %.2e, precision %.2e, log|C| %.2e\n", mean_error, precision_error,
              log_det_error);
}

/// Learns `samples` with the fast mixture and the covariance-form reference, comparing every step.
void compare_with_reference(IncrementalGaussianMixture& m, const std::vector<VectorXd>& samples,
                            double tolerance, const char* label) {
  ReferenceMixture ref(m);
  double worst_precision = 0.0, worst_log_det = 0.0, worst_mean = 0.0;
  int most = 0;
  for (const VectorXd& z : samples) {
    m.learn(z);
    ref.learn(z);
    ASSERT_EQ(m.components(), static_cast<int>(ref.mu.size()));
    most = std::max(most, m.components());
    for (int j = 0; j < m.components(); ++j) {
      worst_mean = std::max(worst_mean, relative(m.mean(j), ref.mu[j]));
      worst_precision = std::max(worst_precision, relative(m.precision(j), ref.C[j].inverse()));
      worst_log_det = std::max(worst_log_det, std::abs(m.log_determinant(j) - log_det(ref.C[j])) /
                                                  std::max(1.0, std::abs(log_det(ref.C[j]))));
      ASSERT_NEAR(m.support(j), ref.sp[j], 1e-12 * ref.sp[j]);
    }
  }
  EXPECT_LT(worst_mean, tolerance);
  EXPECT_LT(worst_precision, tolerance);
  EXPECT_LT(worst_log_det, tolerance);
  EXPECT_GT(most, 1);
  std::printf("%s: up to %d components, mean %.2e, precision %.2e, log|C| %.2e\n", label, most,
              worst_mean, worst_precision, worst_log_det);
}

std::vector<VectorXd> clustered_samples(std::mt19937& rng, int D, int clusters, int n, double spread,
                                        double sigma) {
  std::vector<VectorXd> centres;
  for (int k = 0; k < clusters; ++k) centres.push_back(gaussian(rng, D, spread));
  std::vector<MatrixXd> shapes;
  for (int k = 0; k < clusters; ++k) shapes.push_back(random_spd(rng, D, 0.2).llt().matrixL());
  std::vector<VectorXd> samples;
  std::uniform_int_distribution<int> pick(0, clusters - 1);
  for (int i = 0; i < n; ++i) {
    const int k = pick(rng);
    samples.push_back(centres[k] + sigma * shapes[k] * gaussian(rng, D));
  }
  return samples;
}

TEST(IncrementalGaussianMixture, RankOneUpdatesEqualDirectInverseAndLogDet) {
  std::mt19937 rng(2);
  {
    IncrementalGaussianMixture m(make_options(4, 2, 0.3, 0.05));
    compare_with_reference(m, clustered_samples(rng, 6, 4, 600, 1.0, 0.15), 1e-10, "D = 6");
  }
  {
    auto o = make_options(21, 7, 0.2, 0.05);
    o.min_support = 0.0;  // keep every component: the test is the updates
    IncrementalGaussianMixture m(o);
    compare_with_reference(m, clustered_samples(rng, 28, 3, 300, 0.5, 0.05), 1e-10, "D = 28");
  }
  {
    auto o = make_options(2, 1, 0.3, 0.05);
    o.max_support = 50.0;  // forgetting
    IncrementalGaussianMixture m(o);
    compare_with_reference(m, clustered_samples(rng, 3, 3, 600, 1.0, 0.1), 1e-10, "forgetting");
  }
}

TEST(IncrementalGaussianMixture, LearningAfterTransformsMatchesCovarianceReference) {
  // The precision is kept as Lambda~ and an accumulated slope: learning, prediction and the
  // distances on it equal the covariance-form mixture transformed eagerly.
  std::mt19937 rng(12);
  const int nx = 4, ny = 2, D = 6;
  auto o = make_options(nx, ny, 0.3, 0.05);
  o.min_support = 0.0;
  IncrementalGaussianMixture m(o);
  ReferenceMixture ref(m);
  const auto samples = clustered_samples(rng, D, 3, 600, 1.0, 0.15);
  double worst_precision = 0.0, worst_mean = 0.0, worst_prediction = 0.0;
  VectorXd y(ny);
  for (size_t i = 0; i < samples.size(); ++i) {
    if (i % 20 == 5) {  // an affine map of every past sample: y -> y - b - G x
      const MatrixXd G = 0.2 * MatrixXd::Random(ny, nx);
      const VectorXd b = 0.1 * VectorXd::Random(ny);
      m.transform([&](const learning::VectorRef& mean_x, Eigen::Ref<VectorXd> h, Eigen::Ref<MatrixXd> g) {
        h = b + G * mean_x;
        g = G;
      });
      ref.transform(nx, b, G);
    }
    // Targets drift with the maps so the data stay near the components.
    m.learn(samples[i]);
    ref.learn(samples[i]);
    ASSERT_EQ(m.components(), static_cast<int>(ref.mu.size()));
    for (int j = 0; j < m.components(); ++j) {
      worst_mean = std::max(worst_mean, relative(m.mean(j), ref.mu[j]));
      worst_precision = std::max(worst_precision, relative(m.precision(j), ref.C[j].inverse()));
    }
  }
  // Mixture regression of the reference (covariance form) at a few inputs.
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd x = samples[trial].head(nx);
    std::vector<double> lw;
    std::vector<VectorXd> yk;
    for (size_t k = 0; k < ref.mu.size(); ++k) {
      const MatrixXd Cxx = ref.C[k].topLeftCorner(nx, nx);
      const VectorXd dx = x - ref.mu[k].head(nx);
      lw.push_back(ref.v[k] >= m.min_age() ? std::log(ref.sp[k]) - 0.5 * dx.dot(Cxx.inverse() * dx) -
                                                 0.5 * log_det(Cxx)
                                           : -INFINITY);
      yk.push_back(ref.mu[k].tail(ny) + ref.C[k].bottomLeftCorner(ny, nx) * Cxx.inverse() * dx);
    }
    const double top = *std::max_element(lw.begin(), lw.end());
    double total = 0.0;
    for (double& w : lw) total += (w = std::exp(w - top));
    VectorXd expected = VectorXd::Zero(ny);
    for (size_t k = 0; k < lw.size(); ++k) expected += lw[k] / total * yk[k];
    m.predict(x, y);
    worst_prediction = std::max(worst_prediction, relative(y, expected));
  }
  EXPECT_LT(worst_mean, 1e-10);
  EXPECT_LT(worst_precision, 1e-10);
  EXPECT_LT(worst_prediction, 1e-10);
  std::printf("transforms + learning: %d components, mean %.2e, precision %.2e, prediction %.2e\n",
              m.components(), worst_mean, worst_precision, worst_prediction);
}

TEST(IncrementalGaussianMixture, HighDimensionalDataDoNotUnderflow) {
  std::mt19937 rng(3);
  // delta r = 1e-6 per dimension: |C_ini| = 1e-336 underflows a double, log|C_ini| = -773.6.
  auto o = make_options(21, 7, 1e-6, 1e-3);
  IncrementalGaussianMixture m(o);
  const VectorXd centre = VectorXd::Constant(28, 0.5);
  for (int i = 0; i < 100; ++i) m.learn(centre + 1e-7 * gaussian(rng, 28));
  ASSERT_EQ(m.components(), 1);
  EXPECT_LT(m.log_determinant(0), -745.0);  // below log(smallest subnormal)
  EXPECT_TRUE(std::isfinite(m.log_determinant(0)));
  m.learn(centre + VectorXd::Constant(28, 1e-3));  // far away in units of the covariance
  EXPECT_TRUE(m.created_last());
  EXPECT_EQ(m.components(), 2);
  for (int i = 0; i < 50; ++i) m.learn(centre + 1e-7 * gaussian(rng, 28));
  EXPECT_EQ(m.components(), 2);
  for (int j = 0; j < m.components(); ++j) {
    EXPECT_TRUE(std::isfinite(m.log_determinant(j)));
    EXPECT_TRUE(m.precision(j).allFinite());
  }
  VectorXd y(7);
  m.predict(centre.head(21), y);
  EXPECT_TRUE(y.allFinite());
  EXPECT_LT((y - centre.tail(7)).norm(), 1e-6);
}

TEST(IncrementalGaussianMixture, NoveltyCreatesComponents) {
  auto o = make_options(1, 1, 0.1, 0.01);
  IncrementalGaussianMixture m(o);
  EXPECT_NEAR(m.novelty_threshold(), 9.210340371976184, 1e-10);  // chi2_{2, 0.99}
  m.learn(VectorXd::Zero(2));
  EXPECT_TRUE(m.created_last());
  // d^2 = (0.2 / 0.1)^2 + (0.2 / 0.1)^2 = 8 < 9.21: an update.
  m.learn(VectorXd::Constant(2, 0.2));
  EXPECT_FALSE(m.created_last());
  EXPECT_EQ(m.components(), 1);
  m.learn(VectorXd::Constant(2, 5.0));  // far: a new component
  EXPECT_TRUE(m.created_last());
  EXPECT_EQ(m.components(), 2);
  EXPECT_DOUBLE_EQ(m.mean(1)[0], 5.0);
  EXPECT_DOUBLE_EQ(m.support(1), 1.0);
  EXPECT_NEAR(m.prior(0) + m.prior(1), 1.0, 1e-15);
  EXPECT_NEAR(m.log_determinant(1), 2.0 * std::log(0.01), 1e-14);
}

TEST(IncrementalGaussianMixture, PruningRemovesComponentsWithLittleSupport) {
  auto o = make_options(1, 1, 0.1, 0.01);
  IncrementalGaussianMixture m(o);
  EXPECT_DOUBLE_EQ(m.min_age(), 4.0);      // 2 D
  EXPECT_DOUBLE_EQ(m.min_support(), 3.0);  // D + 1
  m.learn(VectorXd::Zero(2));
  m.learn(VectorXd::Constant(2, 5.0));  // a one-off outlier
  ASSERT_EQ(m.components(), 2);
  // Samples at 0: the outlier's component ages without support and goes when v > 4.
  int removed_at = -1;
  for (int i = 0; i < 10 && removed_at < 0; ++i) {
    m.learn(VectorXd::Constant(2, 0.01 * (i % 3)));
    if (m.components() == 1) removed_at = i;
  }
  EXPECT_EQ(removed_at, 3);  // age 1 + 4 updates = 5 > v_min = 4, sp = 1 < 3
  EXPECT_NEAR(m.mean(0)[0], 0.0, 0.05);
  auto keep = o;
  keep.min_support = 0.0;
  IncrementalGaussianMixture k(keep);
  k.learn(VectorXd::Zero(2));
  k.learn(VectorXd::Constant(2, 5.0));
  for (int i = 0; i < 10; ++i) k.learn(VectorXd::Zero(2));
  EXPECT_EQ(k.components(), 2);
}

TEST(IncrementalGaussianMixture, CapacityPolicies) {
  auto o = make_options(1, 1, 0.1, 0.01, 2);
  o.min_support = 0.0;
  IncrementalGaussianMixture replace(o);
  replace.learn(VectorXd::Zero(2));
  replace.learn(VectorXd::Zero(2));  // sp of component 0 = 2
  replace.learn(VectorXd::Constant(2, 5.0));
  ASSERT_EQ(replace.components(), 2);
  replace.learn(VectorXd::Constant(2, -5.0));  // novel, full: replaces component 1 (sp 1)
  EXPECT_TRUE(replace.created_last());
  EXPECT_EQ(replace.components(), 2);
  EXPECT_DOUBLE_EQ(replace.mean(1)[0], -5.0);
  EXPECT_DOUBLE_EQ(replace.mean(0)[0], 0.0);

  o.capacity_policy = CapacityPolicy::UpdateExisting;
  IncrementalGaussianMixture update(o);
  update.learn(VectorXd::Zero(2));
  update.learn(VectorXd::Constant(2, 5.0));
  update.learn(VectorXd::Constant(2, 1.0));  // novel, full: updates both instead
  EXPECT_FALSE(update.created_last());
  EXPECT_EQ(update.components(), 2);
  EXPECT_GT(update.mean(0)[0], 0.0);
  EXPECT_DOUBLE_EQ(update.age(0), 2.0);
  EXPECT_TRUE(update.precision(0).allFinite());
}

// ---- regression ---------------------------------------------------------------------------------

TEST(GaussianMixtureRegression, SingleComponentEqualsTextbookConditional) {
  std::mt19937 rng(4);
  const int nx = 5, ny = 3, D = 8;
  IncrementalGaussianMixture m(make_options(nx, ny, 0.1, 0.1));
  const MatrixXd C = random_spd(rng, D);
  const VectorXd mu = gaussian(rng, D);
  m.insert(mu, C, 3.0, 100.0);
  double worst = 0.0, worst_variance = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const VectorXd x = gaussian(rng, nx);
    const MatrixXd Cxx = C.topLeftCorner(nx, nx), Cyx = C.bottomLeftCorner(ny, nx);
    const VectorXd expected = mu.tail(ny) + Cyx * Cxx.inverse() * (x - mu.head(nx));
    const MatrixXd expected_variance = C.bottomRightCorner(ny, ny) - Cyx * Cxx.inverse() * Cyx.transpose();
    VectorXd y(ny);
    MatrixXd V(ny, ny);
    m.predict(x, y, V);
    worst = std::max(worst, relative(y, expected));
    worst_variance = std::max(worst_variance, relative(V, expected_variance));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_variance, 1e-12);
  std::printf("conditional: mean %.2e, variance %.2e\n", worst, worst_variance);
}

TEST(GaussianMixtureRegression, MatchesCovarianceFormReference) {
  std::mt19937 rng(5);
  const int nx = 4, ny = 2, D = 6, K = 5;
  IncrementalGaussianMixture m(make_options(nx, ny, 0.1, 0.1));
  std::vector<VectorXd> mu;
  std::vector<MatrixXd> C;
  std::vector<double> sp;
  for (int k = 0; k < K; ++k) {
    mu.push_back(gaussian(rng, D));
    C.push_back(random_spd(rng, D, 0.3));
    sp.push_back(1.0 + k);
    m.insert(mu[k], C[k], sp[k], 100.0);
  }
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd x = gaussian(rng, nx);
    std::vector<double> lw(K);
    std::vector<VectorXd> yk(K);
    for (int k = 0; k < K; ++k) {
      const MatrixXd Cxx = C[k].topLeftCorner(nx, nx);
      const VectorXd dx = x - mu[k].head(nx);
      lw[k] = std::log(sp[k]) - 0.5 * dx.dot(Cxx.inverse() * dx) - 0.5 * log_det(Cxx);
      yk[k] = mu[k].tail(ny) + C[k].bottomLeftCorner(ny, nx) * Cxx.inverse() * dx;
    }
    const double top = *std::max_element(lw.begin(), lw.end());
    double total = 0.0;
    for (double& w : lw) total += (w = std::exp(w - top));
    VectorXd expected = VectorXd::Zero(ny);
    for (int k = 0; k < K; ++k) expected += lw[k] / total * yk[k];
    VectorXd y(ny);
    m.predict(x, y);
    worst = std::max(worst, relative(y, expected));
  }
  EXPECT_LT(worst, 1e-12);
  std::printf("mixture regression vs covariance form: %.2e\n", worst);
}

TEST(GaussianMixtureRegression, SkipsImmatureComponents) {
  auto o = make_options(1, 1, 0.1, 0.1);
  o.min_support = 0.0;
  IncrementalGaussianMixture m(o);
  m.insert(VectorXd::Zero(2), 0.01 * MatrixXd::Identity(2, 2), 10.0, 10.0);  // mature (v >= 4)
  m.insert(VectorXd::Constant(2, 1.0), 0.01 * MatrixXd::Identity(2, 2), 10.0, 1.0);  // immature
  VectorXd y(1);
  m.predict(VectorXd::Constant(1, 1.0), y);  // at the immature component's mean
  EXPECT_NEAR(y[0], 0.0, 1e-12);
  IncrementalGaussianMixture only(o);
  only.insert(VectorXd::Constant(2, 1.0), 0.01 * MatrixXd::Identity(2, 2), 10.0, 1.0);
  only.predict(VectorXd::Constant(1, 1.0), y);  // no mature component: it is used
  EXPECT_NEAR(y[0], 1.0, 1e-12);
}

TEST(GaussianMixtureRegression, RecoversPiecewiseSmoothFunction) {
  // y = sin(2 pi x) on [0, 1/2), 1 - 2x... a kink at 1/2: y = -(x - 1/2) beyond.
  auto f = [](double x) { return x < 0.5 ? std::sin(2.0 * M_PI * x) : -(x - 0.5); };
  auto o = make_options(1, 1, 0.05, 0.1);
  o.range << 1.0, 2.0;
  IncrementalGaussianMixture m(o);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  VectorXd z(2);
  for (int i = 0; i < 4000; ++i) {
    z[0] = U(rng);
    z[1] = f(z[0]) + noise(rng);
    m.learn(z);
  }
  double sum = 0.0, worst = 0.0;
  const int grid = 200;
  VectorXd x(1), y(1);
  for (int i = 0; i < grid; ++i) {
    x[0] = (i + 0.5) / grid;
    m.predict(x, y);
    const double e = y[0] - f(x[0]);
    sum += e * e;
    worst = std::max(worst, std::abs(e));
  }
  const double rms = std::sqrt(sum / grid);
  std::printf("piecewise-smooth: %d components, rms %.4f, max %.4f (amplitude 1)\n", m.components(),
              rms, worst);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(worst, 0.2);
}

// ---- consistency transform ----------------------------------------------------------------------

TEST(ConsistencyTransform, AffineMapGivesTheTransformedSampleMoments) {
  std::mt19937 rng(7);
  const int nx = 4, ny = 3, D = 7, n = 200;
  std::vector<VectorXd> samples;
  const MatrixXd A = random_spd(rng, D).llt().matrixL();
  for (int i = 0; i < n; ++i) samples.push_back(gaussian(rng, D, 0.0) + A * gaussian(rng, D));
  const MatrixXd G = MatrixXd::Random(ny, nx);
  const VectorXd b = VectorXd::Random(ny);
  auto moments = [&](const std::vector<VectorXd>& s, VectorXd& mean, MatrixXd& C) {
    mean = VectorXd::Zero(D);
    for (const auto& z : s) mean += z / n;
    C = MatrixXd::Zero(D, D);
    for (const auto& z : s) C += (z - mean) * (z - mean).transpose() / n;
  };
  VectorXd mean, mean_t;
  MatrixXd C, C_t;
  moments(samples, mean, C);
  std::vector<VectorXd> mapped = samples;  // y' = y - h(x), h(x) = b + G x
  for (auto& z : mapped) z.tail(ny) -= b + G * z.head(nx);
  moments(mapped, mean_t, C_t);

  IncrementalGaussianMixture m(make_options(nx, ny, 0.1, 0.1));
  m.insert(mean, C, 5.0, 7.0);
  m.insert(mean + VectorXd::Ones(D), C, 2.0, 3.0);  // transformed too, by the map at its mean
  const double log_det_before = m.log_determinant(0);
  m.transform([&](const learning::VectorRef& mean_x, Eigen::Ref<VectorXd> h, Eigen::Ref<MatrixXd> g) {
    h = b + G * mean_x;
    g = G;
  });
  const double mean_error = relative(m.mean(0), mean_t);
  const double precision_error = relative(m.precision(0), C_t.inverse());
  EXPECT_LT(mean_error, 1e-13);
  EXPECT_LT(precision_error, 1e-12);
  EXPECT_DOUBLE_EQ(m.log_determinant(0), log_det_before);  // |C'| = |C|
  EXPECT_NEAR(log_det(C_t), log_det(C), 1e-12);
  EXPECT_DOUBLE_EQ(m.support(0), 5.0);
  EXPECT_DOUBLE_EQ(m.age(0), 7.0);
  // The second component: the map y -> y - b - G x applied to its Gaussian.
  MatrixXd T = MatrixXd::Identity(D, D);
  T.bottomLeftCorner(ny, nx) = -G;
  const VectorXd mean1 = mean + VectorXd::Ones(D);
  VectorXd mean1_t = mean1;
  mean1_t.tail(ny) -= b + G * mean1.head(nx);
  EXPECT_LT(relative(m.mean(1), mean1_t), 1e-13);
  EXPECT_LT(relative(m.precision(1), (T * C * T.transpose()).inverse()), 1e-12);
  std::printf("transform: mean %.2e, precision %.2e\n", mean_error, precision_error);
}

/// Y(x) = Y0 + sum_i x_i Y_i, so that h = Y(x) dtheta is affine in x with G = [Y_i dtheta].
struct AffineRegressor {
  int nx, ny, p;
  std::vector<MatrixXd> Y;  // Y[0] = Y0, Y[1 + i] = Y_i
  AffineRegressor(std::mt19937& rng, int nx_, int ny_, int p_) : nx(nx_), ny(ny_), p(p_) {
    std::normal_distribution<double> N(0.0, 0.3);
    for (int i = 0; i <= nx; ++i) {
      MatrixXd M(ny, p);
      for (int r = 0; r < ny; ++r)
        for (int c = 0; c < p; ++c) M(r, c) = N(rng);
      Y.push_back(M);
    }
  }
  MatrixXd at(const VectorXd& x) const {
    MatrixXd M = Y[0];
    for (int i = 0; i < nx; ++i) M += x[i] * Y[1 + i];
    return M;
  }
  learning::ParametricCorrection correction() const {
    return [this](const learning::VectorRef& x, const learning::VectorRef& dtheta,
                  Eigen::Ref<VectorXd> h, Eigen::Ref<MatrixXd> G) {
      h.noalias() = Y[0] * dtheta;
      for (int i = 0; i < nx; ++i) {
        G.col(i).noalias() = Y[1 + i] * dtheta;
        h.noalias() += x[i] * G.col(i);
      }
    };
  }
};

struct SemiParametricRun {
  double mean_error, data_covariance_error, prediction_error, prediction_error_without;
  int components;
};

/// Trains the semi-parametric model (consistency on and off) through a sequence of theta steps
/// and a plain mixture on the targets recomputed with the final theta; compares the two.
SemiParametricRun run_semi_parametric(int clusters, unsigned seed) {
  std::mt19937 rng(seed);
  const int nx = 3, ny = 2, p = 4, D = nx + ny;
  AffineRegressor regressor(rng, nx, ny, p);
  auto o = make_options(nx, ny, 0.05, 0.01, clusters);
  o.min_support = 0.0;
  // The first sample of each cluster creates its component; then the structure is fixed (the
  // model without consistency would otherwise replace components whenever theta jumps).
  o.capacity_policy = CapacityPolicy::UpdateExisting;
  SemiParametricGaussianMixture model(o, p, regressor.correction());
  SemiParametricGaussianMixtureOptions off;
  off.consistency = false;
  SemiParametricGaussianMixture without(o, p, regressor.correction(), off);
  // Clusters 10 apart in x with spread 0.02: posteriors are exactly 0 or 1.
  std::vector<VectorXd> centres;
  for (int k = 0; k < clusters; ++k) centres.push_back(VectorXd::Constant(nx, 10.0 * k) + gaussian(rng, nx, 0.1));
  auto residual = [](const VectorXd& x) {
    VectorXd f(2);
    f << 0.5 * std::sin(x[0]) + 0.1 * x[1], 0.3 * std::cos(x[1]) + 0.05 * x[2];
    return f;
  };
  const VectorXd theta_true = gaussian(rng, p);
  VectorXd theta = VectorXd::Zero(p), dtheta = VectorXd::Zero(p);
  std::vector<VectorXd> xs, taus;
  std::vector<VectorXd> theta_at_creation;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    const int k = i < clusters ? i : i % clusters;
    const VectorXd x = centres[k] + gaussian(rng, nx, 0.02);
    const VectorXd tau = regressor.at(x) * theta_true + residual(x);
    dtheta.setZero();
    if (i % 25 == 10) {  // the parametric estimate moves
      dtheta = 0.3 * gaussian(rng, p);
      theta += dtheta;
    }
    model.learn(x, tau, regressor.at(x), theta, dtheta);
    without.learn(x, tau, regressor.at(x), theta, dtheta);
    if (model.mixture().created_last()) theta_at_creation.push_back(theta);
    xs.push_back(x);
    taus.push_back(tau);
  }
  IncrementalGaussianMixture reference(o);
  VectorXd z(D);
  for (int i = 0; i < n; ++i) {
    z << xs[i], taus[i] - regressor.at(xs[i]) * theta;
    reference.learn(z);
  }
  SemiParametricRun r{0, 0, 0, 0, model.mixture().components()};
  EXPECT_EQ(model.mixture().components(), clusters);
  EXPECT_EQ(reference.components(), clusters);
  EXPECT_EQ(static_cast<int>(theta_at_creation.size()), clusters);
  const MatrixXd C_ini = (o.delta * o.range).array().square().matrix().asDiagonal();
  for (int j = 0; j < clusters; ++j) {
    const auto& mix = model.mixture();
    r.mean_error = std::max(r.mean_error, relative(mix.mean(j), reference.mean(j)));
    // C = (T C_ini T^T + S) / sp: the transform maps the prior C_ini too (T of the whole step
    // since the component's creation), the retrained mixture keeps C_ini. The scatter S agrees.
    MatrixXd G(ny, nx);
    VectorXd h(ny);
    regressor.correction()(mix.mean(j).head(nx), theta - theta_at_creation[j], h, G);
    MatrixXd T = MatrixXd::Identity(D, D);
    T.bottomLeftCorner(ny, nx) = -G;
    const double sp = mix.support(j);
    EXPECT_DOUBLE_EQ(sp, reference.support(j));
    const MatrixXd S_model = MatrixXd(mix.precision(j)).inverse() * sp - T * C_ini * T.transpose();
    const MatrixXd S_reference = MatrixXd(reference.precision(j)).inverse() * sp - C_ini;
    r.data_covariance_error = std::max(r.data_covariance_error, relative(S_model, S_reference));
  }
  VectorXd y(ny), y_ref(ny), y_without(ny);
  for (int k = 0; k < clusters; ++k)
    for (int t = 0; t < 20; ++t) {
      const VectorXd x = centres[k] + gaussian(rng, nx, 0.02);
      model.predict(x, y);
      without.predict(x, y_without);
      reference.predict(x, y_ref);
      r.prediction_error = std::max(r.prediction_error, (y - y_ref).norm());
      r.prediction_error_without = std::max(r.prediction_error_without, (y_without - y_ref).norm());
    }
  return r;
}

TEST(SemiParametricGaussianMixture, ConsistencyEqualsRetrainingWithTheFinalTheta) {
  for (int clusters : {1, 3}) {
    const SemiParametricRun r = run_semi_parametric(clusters, 8 + clusters);
    std::printf("semi-parametric, %d cluster(s): mean %.2e, scatter %.2e, prediction %.2e "
                "(consistency off: %.2e)\n",
                clusters, r.mean_error, r.data_covariance_error, r.prediction_error,
                r.prediction_error_without);
    EXPECT_LT(r.mean_error, 1e-12);
    EXPECT_LT(r.data_covariance_error, 1e-9);
    EXPECT_LT(r.prediction_error, 1e-2 * r.prediction_error_without);
    EXPECT_GT(r.prediction_error_without, 0.1);
  }
}

TEST(SemiParametricGaussianMixture, InterfaceAndZeroStep) {
  std::mt19937 rng(9);
  AffineRegressor regressor(rng, 3, 2, 4);
  SemiParametricGaussianMixture model(make_options(3, 2, 0.1, 0.1), 4, regressor.correction());
  EXPECT_EQ(model.name(), "gaussian_mixture");
  EXPECT_EQ(model.inputs(), 3);
  EXPECT_EQ(model.outputs(), 2);
  EXPECT_EQ(model.parameters(), 4);
  EXPECT_GT(model.memory_bytes(), model.mixture().memory_bytes());
  const VectorXd x = VectorXd::Constant(3, 0.1), tau = VectorXd::Constant(2, 1.0), theta = VectorXd::Ones(4);
  model.learn(x, tau, regressor.at(x), theta, VectorXd::Zero(4));
  VectorXd y(2);
  model.predict(x, y);
  EXPECT_LT((y - (tau - regressor.at(x) * theta)).norm(), 1e-14);
  model.reset();
  EXPECT_EQ(model.mixture().components(), 0);
  model.predict(x, y);
  EXPECT_EQ(y.norm(), 0.0);
}

// ---- bad input ----------------------------------------------------------------------------------

TEST(IncrementalGaussianMixture, BadInputGivesTypedErrors) {
  const auto good = make_options(2, 1, 0.1, 0.1);
  auto with = [&](auto change) {
    auto o = good;
    change(o);
    return o;
  };
  using O = IncrementalGaussianMixtureOptions;
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.inputs = 0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.outputs = 0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.range = VectorXd::Ones(2); })), DimensionError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.range[1] = 0.0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.range[1] = NAN; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.delta = 0.0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.delta = -1.0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.delta = NAN; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.novelty = 0.0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.novelty = 1.0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.novelty = NAN; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.max_components = 0; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.max_support = 0.5; })), InvalidArgumentError);
  EXPECT_THROW(IncrementalGaussianMixture(with([](O& o) { o.min_age = NAN; })), InvalidArgumentError);
  try {
    IncrementalGaussianMixture bad(with([](O& o) { o.delta = -1.0; }));
    FAIL();
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("options.delta"), std::string::npos) << e.what();
  }

  IncrementalGaussianMixture m(good);
  VectorXd y(1);
  EXPECT_THROW(m.learn(VectorXd::Zero(2)), DimensionError);
  EXPECT_THROW(m.learn(VectorXd::Constant(3, NAN)), NonFiniteError);
  EXPECT_THROW(m.predict(VectorXd::Zero(3), y), DimensionError);
  EXPECT_THROW(m.predict(VectorXd::Constant(2, NAN), y), NonFiniteError);
  VectorXd y2(2);
  EXPECT_THROW(m.predict(VectorXd::Zero(2), y2), DimensionError);
  m.learn(VectorXd::Zero(3));
  EXPECT_THROW(m.transform(1, VectorXd::Zero(1), MatrixXd::Zero(1, 2)), DimensionError);
  EXPECT_THROW(m.transform(0, VectorXd::Zero(2), MatrixXd::Zero(1, 2)), DimensionError);
  EXPECT_THROW(m.transform(0, VectorXd::Zero(1), MatrixXd::Zero(2, 1)), DimensionError);
  EXPECT_THROW(m.transform(0, VectorXd::Constant(1, NAN), MatrixXd::Zero(1, 2)), NonFiniteError);
  EXPECT_THROW(m.mean(1), DimensionError);
  EXPECT_THROW(m.insert(VectorXd::Zero(3), -MatrixXd::Identity(3, 3)), InvalidArgumentError);

  std::mt19937 rng(10);
  AffineRegressor regressor(rng, 2, 1, 3);
  EXPECT_THROW(SemiParametricGaussianMixture(good, -1, regressor.correction()), InvalidArgumentError);
  EXPECT_THROW(SemiParametricGaussianMixture(good, 3, nullptr), InvalidArgumentError);
  SemiParametricGaussianMixture s(good, 3, regressor.correction());
  const VectorXd x = VectorXd::Zero(2), tau = VectorXd::Zero(1), theta = VectorXd::Zero(3);
  const MatrixXd Y = MatrixXd::Zero(1, 3);
  EXPECT_THROW(s.learn(VectorXd::Zero(3), tau, Y, theta, theta), DimensionError);
  EXPECT_THROW(s.learn(x, tau, MatrixXd::Zero(1, 2), theta, theta), DimensionError);
  EXPECT_THROW(s.learn(x, tau, Y, theta, VectorXd::Zero(2)), DimensionError);
  EXPECT_THROW(s.learn(x, VectorXd::Constant(1, NAN), Y, theta, theta), NonFiniteError);
  EXPECT_THROW(s.predict(VectorXd::Zero(1), y), DimensionError);
}

// ---- no allocation ------------------------------------------------------------------------------

void benchmark_sink(std::vector<double>* v) {
  static volatile double keep = 0.0;
  keep = keep + (*v)[0];
  delete v;
}

TEST(IncrementalGaussianMixture, LearnPredictTransformDoNotAllocate) {
  std::mt19937 rng(11);
  const int nx = 21, ny = 7, p = 10;
  AffineRegressor regressor(rng, nx, ny, p);
  auto o = make_options(nx, ny, 0.05, 0.1, 4);  // small cap: creation, replacement and pruning
  SemiParametricGaussianMixture model(o, p, regressor.correction());
  IncrementalGaussianMixture m(o);
  std::vector<VectorXd> xs, taus, zs, dthetas;
  std::vector<MatrixXd> Ys;
  for (int i = 0; i < 200; ++i) {
    xs.push_back(VectorXd::Constant(nx, (i % 7) * 0.3) + gaussian(rng, nx, 0.01));
    taus.push_back(gaussian(rng, ny, 0.1));
    Ys.push_back(regressor.at(xs.back()));
    dthetas.push_back(i % 5 == 0 ? gaussian(rng, p, 0.01) : VectorXd::Zero(p));
    zs.push_back(gaussian(rng, nx + ny, 0.05 * (1 + i % 3)));
  }
  const VectorXd theta = VectorXd::Ones(p);
  VectorXd y(ny), h = VectorXd::Zero(ny);
  MatrixXd V(ny, ny), G = MatrixXd::Zero(ny, nx);
  const IncrementalGaussianMixture::ComponentMap map = [](const learning::VectorRef&, Eigen::Ref<VectorXd> hh,
                                                          Eigen::Ref<MatrixXd> gg) {
    hh.setConstant(0.01);
    gg.setConstant(0.001);
  };
  int created = 0;
  const long n = allocations_during([&] {
    for (size_t i = 0; i < xs.size(); ++i) {
      model.predict(xs[i], y);
      model.learn(xs[i], taus[i], Ys[i], theta, dthetas[i]);
      m.learn(zs[i]);
      created += m.created_last();
      m.predict(zs[i].head(nx), y);
      m.predict(zs[i].head(nx), y, V);
      m.transform(map);
      if (m.components() > 0) m.transform(0, h, G);
    }
    m.reset();
    model.reset();
  });
  if (n >= 0) EXPECT_EQ(n, 0);
  EXPECT_GT(created, 4);
  // The counter sees allocations in this executable (unless a sanitizer owns malloc).
  const long control = allocations_during([] { benchmark_sink(new std::vector<double>(8)); });
  if (n >= 0) EXPECT_GT(control, 0);
  std::printf("allocations in %zu predict/learn/transform rounds: %ld\n", xs.size(), n);
}

}  // namespace
}  // namespace ardl::test
