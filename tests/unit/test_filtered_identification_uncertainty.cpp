// Standard deviations of least squares on filtered regressors: the low-pass filter correlates
// the noise of consecutive rows (AR(1) with the filter's pole), so sigma^2 (W^T W)^-1 understates
// the spread of the estimates several times. With problem.row_correlation (set by
// stack_filtered_regressors) the reported deviations match the spread over noise realisations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ardl/ardl.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

/// Median over the base parameters of (spread of the estimates over the realisations) /
/// (mean reported standard deviation).
double median_spread_ratio(const std::vector<Eigen::VectorXd>& estimates,
                           const std::vector<Eigen::VectorXd>& deviations) {
  const Eigen::Index b = estimates[0].size();
  const double R = static_cast<double>(estimates.size());
  std::vector<double> ratios;
  for (Eigen::Index i = 0; i < b; ++i) {
    double mean = 0.0, sd = 0.0;
    for (const auto& e : estimates) mean += e[i] / R;
    for (const auto& e : estimates) sd += (e[i] - mean) * (e[i] - mean) / (R - 1.0);
    double reported = 0.0;
    for (const auto& d : deviations) reported += d[i] / R;
    ratios.push_back(std::sqrt(sd) / reported);
  }
  std::nth_element(ratios.begin(), ratios.begin() + b / 2, ratios.end());
  return ratios[b / 2];
}

TEST(FilteredIdentification, StandardDeviationsMatchTheSpreadOverNoiseRealisations) {
  const Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(model);
  const BaseParameters base = compute_base_parameters(model, layout);
  const int n = model.nv(), N = 3000;
  const double dt = 1e-3;
  // A smooth multi-sine motion and its exact torques.
  JointTrajectoryData data{Eigen::MatrixXd(n, N), Eigen::MatrixXd(n, N), Eigen::MatrixXd(), Eigen::MatrixXd(n, N)};
  Eigen::MatrixXd tau_true(n, N);
  Workspace ws(model);
  for (int k = 0; k < N; ++k) {
    const double t = k * dt;
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int j = 0; j < n; ++j) {
      const double w1 = 2 * M_PI * (0.3 + 0.11 * j), w2 = 2 * M_PI * (0.9 + 0.07 * j), a = 0.4, c = 0.25;
      q[j] = a * std::sin(w1 * t + j) + c * std::sin(w2 * t + 2 * j);
      qd[j] = a * w1 * std::cos(w1 * t + j) + c * w2 * std::cos(w2 * t + 2 * j);
      qdd[j] = -a * w1 * w1 * std::sin(w1 * t + j) - c * w2 * w2 * std::sin(w2 * t + 2 * j);
    }
    data.q.col(k) = q;
    data.qd.col(k) = qd;
    tau_true.col(k) = inverse_dynamics(model, ws, q, qd, qdd);
  }
  std::vector<Eigen::VectorXd> estimates, deviations, naive, weighted_estimates, weighted_deviations;
  for (unsigned seed = 0; seed < 12; ++seed) {
    std::mt19937 rng(1000 + seed);
    std::normal_distribution<double> noise(0.0, 0.5);
    data.tau = tau_true.unaryExpr([&](double x) { return x + noise(rng); });
    RegressionProblem pr = stack_filtered_regressors(model, layout, data, 5.0, dt, 300, &base);
    EXPECT_NEAR(pr.row_correlation, std::exp(-2 * M_PI * 5.0 * dt), 1e-15);
    const LeastSquaresResult r = least_squares(pr);
    estimates.push_back(r.estimate);
    deviations.push_back(r.standard_deviation);
    const LeastSquaresResult w = weighted_least_squares(pr);
    weighted_estimates.push_back(w.estimate);
    weighted_deviations.push_back(w.standard_deviation);
    pr.row_correlation = 0.0;  // what the deviations were before: rows taken as independent
    naive.push_back(least_squares(pr).standard_deviation);
  }
  const double honest = median_spread_ratio(estimates, deviations);
  const double weighted = median_spread_ratio(weighted_estimates, weighted_deviations);
  const double independent = median_spread_ratio(estimates, naive);
  std::cout << "[ figures  ] spread / reported sigma, median over " << base.size()
            << " base parameters, 12 realisations: " << honest << " (weighted " << weighted
            << "), rows taken as independent " << independent << "\n";
  EXPECT_GT(honest, 0.6);
  EXPECT_LT(honest, 1.5);
  EXPECT_GT(weighted, 0.6);
  EXPECT_LT(weighted, 1.5);
  EXPECT_GT(independent, 3.0) << "the understatement the correlation term corrects";
}

TEST(FilteredIdentification, RowCorrelationIsChecked) {
  RegressionProblem pr;
  pr.W = Eigen::MatrixXd::Identity(4, 2);
  pr.T = Eigen::VectorXd::Ones(4);
  pr.nv = 2;
  pr.row_correlation = 1.0;
  EXPECT_THROW(least_squares(pr), InvalidArgumentError);
  pr.row_correlation = 0.5;
  pr.nv = 3;
  EXPECT_THROW(least_squares(pr), InvalidArgumentError);
}

}  // namespace
}  // namespace ardl::test
