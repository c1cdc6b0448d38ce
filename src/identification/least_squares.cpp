#include "ardl/identification/least_squares.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/regressors/filtered_regressor.hpp"
#include "ardl/regressors/regressors.hpp"

namespace ardl {

namespace {

/// One data matrix of JointTrajectoryData: model.nv() x samples (samples = data.q.cols()), finite.
/// The same errors for every function that takes recorded data; samples given as rows get a hint.
void check_data(const char* fn, const char* name, const Eigen::MatrixXd& x, const Model& model,
                Eigen::Index samples) {
  const int n = model.nv();
  if (x.rows() != n || x.cols() != samples) {
    std::string message = std::string(fn) + "(): data." + name + " is " + std::to_string(x.rows()) +
                          " x " + std::to_string(x.cols()) + ", expected model.nv() x samples = " +
                          std::to_string(n) + " x " + std::to_string(samples) + " (model \"" +
                          model.name() + "\"; one column per sample)";
    if (x.cols() == n && x.rows() != n) message += "; it looks transposed (samples as rows): pass x.transpose()";
    throw DimensionError(message);
  }
  for (Eigen::Index k = 0; k < x.cols(); ++k)
    for (Eigen::Index j = 0; j < x.rows(); ++j)
      if (!std::isfinite(x(j, k)))
        throw NonFiniteError(std::string(fn) + "(): data." + name + "(" + std::to_string(j) + ", " +
                             std::to_string(k) + ") is " + std::to_string(x(j, k)) +
                             " (joint " + std::to_string(j) + ", sample " + std::to_string(k) + ")");
}

}  // namespace

RegressionProblem stack_regressors(const Model& model, const ParameterLayout& layout,
                                   const JointTrajectoryData& d, const BaseParameters* base) {
  const int n = model.nv();
  const Eigen::Index N = d.q.cols();
  // Samples as rows are recognised from q itself too (its column count is nv).
  const Eigen::Index samples = d.q.rows() != n && d.q.cols() == n ? d.q.rows() : N;
  for (const auto& [x, name] : {std::pair{&d.q, "q"}, {&d.qd, "qd"}, {&d.qdd, "qdd"}, {&d.tau, "tau"}})
    check_data("stack_regressors", name, *x, model, samples);
  if (base && base->full_size() != layout.size())
    throw DimensionError("stack_regressors(): the base parameters were computed for another layout");
  RegressionProblem pr;
  pr.nv = n;
  pr.W.resize(N * n, base ? base->size() : layout.size());
  pr.T.resize(N * n);
  Workspace ws(model, layout);
  for (Eigen::Index k = 0; k < N; ++k) {
    const Eigen::MatrixXd& Y = inverse_dynamics_regressor(model, ws, layout, d.q.col(k), d.qd.col(k),
                                                          d.qdd.col(k));
    if (base)
      base->reduce_into(Y, pr.W.middleRows(k * n, n));
    else
      pr.W.middleRows(k * n, n) = Y;
    pr.T.segment(k * n, n) = d.tau.col(k);
  }
  return pr;
}

RegressionProblem stack_filtered_regressors(const Model& model, const ParameterLayout& layout,
                                            const JointTrajectoryData& d, double cutoff_hz, double dt,
                                            int skip, const BaseParameters* base) {
  const int n = model.nv();
  const Eigen::Index N = d.q.cols();
  const Eigen::Index samples = d.q.rows() != n && d.q.cols() == n ? d.q.rows() : N;
  for (const auto& [x, name] : {std::pair{&d.q, "q"}, {&d.qd, "qd"}, {&d.tau, "tau"}})
    check_data("stack_filtered_regressors", name, *x, model, samples);
  if (skip < 0 || skip >= N)
    throw InvalidArgumentError("stack_filtered_regressors(): skip must be in [0, samples)");
  detail::check_positive_finite("stack_filtered_regressors", "cutoff_hz", cutoff_hz);
  detail::check_positive_finite("stack_filtered_regressors", "dt", dt);
  if (base && base->full_size() != layout.size())
    throw DimensionError("stack_filtered_regressors(): the base parameters were computed for another layout");
  // In base coordinates the filter state is nv x b (algorithms.md §4.3).
  FilteredRegressor filter = base ? FilteredRegressor(model, layout, *base, cutoff_hz, dt)
                                  : FilteredRegressor(model, layout, cutoff_hz, dt);
  RegressionProblem pr;
  pr.nv = n;
  pr.W.resize((N - skip) * n, base ? base->size() : layout.size());
  pr.T.resize((N - skip) * n);
  for (Eigen::Index k = 0; k < N; ++k) {
    const Eigen::MatrixXd& W = filter.update(d.q.col(k), d.qd.col(k));
    const Eigen::VectorXd& tf = filter.filter_torque(d.tau.col(k));
    if (k < skip) continue;
    const Eigen::Index row = (k - skip) * n;
    pr.W.middleRows(row, n) = W;
    pr.T.segment(row, n) = tf;
  }
  return pr;
}

namespace {

/// problem.T of size problem.W.rows(), both finite.
void check_problem(const char* fn, const RegressionProblem& pr) {
  if (pr.T.size() != pr.W.rows())
    throw DimensionError(std::string(fn) + "(): problem.T has size " + std::to_string(pr.T.size()) +
                         ", expected problem.W.rows() = " + std::to_string(pr.W.rows()));
  detail::check_finite(fn, "problem.W", pr.W);
  detail::check_finite(fn, "problem.T", pr.T);
}

LeastSquaresResult solve(const Eigen::MatrixXd& W, const Eigen::VectorXd& T, const char* fn) {
  if (W.rows() < W.cols() || W.rows() != T.size())
    throw InvalidArgumentError(std::string(fn) + "(): W is " + std::to_string(W.rows()) + " x " +
                               std::to_string(W.cols()) + " with " + std::to_string(T.size()) +
                               " targets: need at least as many rows as columns");
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  if (qr.rank() < W.cols())
    throw InvalidArgumentError(std::string(fn) + "(): W has rank " + std::to_string(qr.rank()) +
                               " < " + std::to_string(W.cols()) +
                               " columns: reduce it to base parameters or excite the robot more");
  LeastSquaresResult r;
  r.estimate = qr.solve(T);
  // Covariance (W^T W)^-1 = P R^-1 R^-T P^T.
  const Eigen::Index p = W.cols();
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd cov_perm = Rinv * Rinv.transpose();
  const auto& perm = qr.colsPermutation();
  const Eigen::MatrixXd cov = perm * cov_perm * perm.transpose();
  r.standard_deviation = cov.diagonal().cwiseSqrt();
  return r;
}

/// least_squares() without the checks of the problem.
LeastSquaresResult ordinary_least_squares(const RegressionProblem& pr, const char* fn) {
  LeastSquaresResult r = solve(pr.W, pr.T, fn);
  const Eigen::VectorXd e = pr.T - pr.W * r.estimate;
  const double dof = static_cast<double>(pr.W.rows() - pr.W.cols());
  const double sigma = std::sqrt(e.squaredNorm() / dof);
  r.standard_deviation *= sigma;
  r.residual_rms = std::sqrt(e.squaredNorm() / static_cast<double>(e.size()));
  const int n = pr.nv > 0 ? pr.nv : 1;
  r.joint_noise = Eigen::VectorXd::Constant(n, sigma);
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(pr.W).singularValues();
  r.condition_number = sv[0] / sv[sv.size() - 1];
  return r;
}

}  // namespace

LeastSquaresResult least_squares(const RegressionProblem& pr) {
  check_problem("least_squares", pr);
  return ordinary_least_squares(pr, "least_squares");
}

LeastSquaresResult weighted_least_squares(const RegressionProblem& pr) {
  check_problem("weighted_least_squares", pr);
  const int n = pr.nv;
  if (n <= 0 || pr.W.rows() % n != 0)
    throw InvalidArgumentError("weighted_least_squares(): problem.nv must divide the number of rows");
  const LeastSquaresResult ols = ordinary_least_squares(pr, "weighted_least_squares");
  const Eigen::VectorXd e = pr.T - pr.W * ols.estimate;
  const Eigen::Index samples = pr.W.rows() / n;
  const double b = static_cast<double>(pr.W.cols());
  Eigen::VectorXd sigma(n);
  for (int j = 0; j < n; ++j) {
    double ss = 0.0;
    for (Eigen::Index k = 0; k < samples; ++k) ss += e[k * n + j] * e[k * n + j];
    // Each joint's rows carry about b / n of the fitted parameters.
    sigma[j] = std::sqrt(ss / std::max(1.0, static_cast<double>(samples) - b / n));
    if (!(sigma[j] > 0.0)) sigma[j] = std::numeric_limits<double>::min();
  }
  Eigen::MatrixXd Ww = pr.W;
  Eigen::VectorXd Tw = pr.T;
  for (Eigen::Index k = 0; k < samples; ++k)
    for (int j = 0; j < n; ++j) {
      Ww.row(k * n + j) /= sigma[j];
      Tw[k * n + j] /= sigma[j];
    }
  LeastSquaresResult r = solve(Ww, Tw, "weighted_least_squares");
  r.joint_noise = sigma;
  const Eigen::VectorXd eu = pr.T - pr.W * r.estimate;
  r.residual_rms = std::sqrt(eu.squaredNorm() / static_cast<double>(eu.size()));
  r.condition_number = ols.condition_number;
  return r;
}

}  // namespace ardl
