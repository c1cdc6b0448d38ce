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
  // In base coordinates the filter state is nv x b (docs/algorithms.md §4.3).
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
  // The filter's output noise is (1 - a) sum_l a^(k-l) e_l for white e: AR(1) with rho = a.
  pr.row_correlation = filter.pole();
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
  if (!(pr.row_correlation >= 0.0 && pr.row_correlation < 1.0))
    throw InvalidArgumentError(std::string(fn) + "(): problem.row_correlation is " +
                               std::to_string(pr.row_correlation) + ", expected in [0, 1)");
  if (pr.row_correlation > 0.0 && (pr.nv <= 0 || pr.W.rows() % pr.nv != 0))
    throw InvalidArgumentError(std::string(fn) + "(): problem.nv must divide the number of rows "
                               "when problem.row_correlation > 0");
}

/// W^T C W for rows of sample k and joint j at k n + j, C_(kn+j, ln+j) = variance_j rho^|k - l|
/// and no correlation between joints: sum_j variance_j (W_j^T F_j + F_j^T W_j - W_j^T W_j) with
/// F_j's rows f_k = w_k + rho f_(k-1) (sum_l<=k rho^(k-l) w_l): O(rows b^2), no rows x rows matrix.
Eigen::MatrixXd correlated_information(const Eigen::MatrixXd& W, int n, double rho,
                                       const Eigen::VectorXd& variance) {
  Eigen::MatrixXd F = W;
  for (Eigen::Index r = n; r < W.rows(); ++r) F.row(r) += rho * F.row(r - n);
  Eigen::MatrixXd Wv = W;
  for (Eigen::Index r = 0; r < W.rows(); ++r) Wv.row(r) *= variance[r % n];
  const Eigen::MatrixXd S = Wv.transpose() * F;
  Eigen::MatrixXd B = S + S.transpose();
  B.noalias() -= Wv.transpose() * W;
  return B;
}

/// Residual variance per joint (rows k n + j), with b / n fitted parameters per joint.
Eigen::VectorXd joint_variances(const Eigen::VectorXd& e, int n, Eigen::Index parameters) {
  const Eigen::Index samples = e.size() / n;
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) {
    double ss = 0.0;
    for (Eigen::Index k = 0; k < samples; ++k) ss += e[k * n + j] * e[k * n + j];
    v[j] = ss / std::max(1.0, static_cast<double>(samples) - static_cast<double>(parameters) / n);
  }
  return v;
}

/// The estimate and (W^T W)^-1 (`inverse_information`); standard_deviation = sqrt(diag) of it.
LeastSquaresResult solve(const Eigen::MatrixXd& W, const Eigen::VectorXd& T, const char* fn,
                         Eigen::MatrixXd* inverse_information = nullptr) {
  // More rows than columns: the residual's variance (sum e^2 / (rows - columns)) needs one at least.
  if (W.cols() == 0 || W.rows() <= W.cols() || W.rows() != T.size())
    throw InvalidArgumentError(std::string(fn) + "(): W is " + std::to_string(W.rows()) + " x " +
                               std::to_string(W.cols()) + " with " + std::to_string(T.size()) +
                               " targets: need at least one column and more rows than columns");
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  if (qr.rank() < W.cols()) {
    // Columns that are zero in every row (a Coulomb or viscous column of data at rest, a
    // parameter the trajectory never excites) are the usual cause: name them.
    std::string zero;
    for (Eigen::Index c = 0; c < W.cols(); ++c)
      if (W.col(c).cwiseAbs().maxCoeff() == 0.0) zero += (zero.empty() ? "" : ", ") + std::to_string(c);
    throw InvalidArgumentError(std::string(fn) + "(): W has rank " + std::to_string(qr.rank()) +
                               " < " + std::to_string(W.cols()) + " columns" +
                               (zero.empty() ? std::string() : " (zero in every row: columns " + zero + ")") +
                               ": reduce it to base parameters or excite the robot more");
  }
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
  if (inverse_information) *inverse_information = cov;
  // W P = Q R with orthonormal Q: W and R have the same singular values (R is only p x p).
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  r.condition_number = sv[0] / sv[sv.size() - 1];
  return r;
}

/// sqrt(diag(A^-1 (W^T C W) A^-1)) with A^-1 = inverse_information (see correlated_information).
Eigen::VectorXd sandwich_deviation(const Eigen::MatrixXd& inverse_information, const Eigen::MatrixXd& W,
                                   int n, double rho, const Eigen::VectorXd& variance) {
  const Eigen::MatrixXd cov = inverse_information * correlated_information(W, n, rho, variance) * inverse_information;
  return cov.diagonal().cwiseMax(0.0).cwiseSqrt();
}

/// least_squares() without the checks of the problem.
LeastSquaresResult ordinary_least_squares(const RegressionProblem& pr, const char* fn) {
  Eigen::MatrixXd inverse_information;
  LeastSquaresResult r = solve(pr.W, pr.T, fn, &inverse_information);
  const Eigen::VectorXd e = pr.T - pr.W * r.estimate;
  const double dof = static_cast<double>(pr.W.rows() - pr.W.cols());
  const double sigma = std::sqrt(e.squaredNorm() / dof);
  if (pr.row_correlation > 0.0)
    r.standard_deviation = sandwich_deviation(inverse_information, pr.W, pr.nv, pr.row_correlation,
                                              joint_variances(e, pr.nv, pr.W.cols()));
  else
    r.standard_deviation *= sigma;
  r.residual_rms = std::sqrt(e.squaredNorm() / static_cast<double>(e.size()));
  const int n = pr.nv > 0 ? pr.nv : 1;
  r.joint_noise = Eigen::VectorXd::Constant(n, sigma);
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
  // Each joint's rows carry about b / n of the fitted parameters.
  Eigen::VectorXd sigma = joint_variances(e, n, pr.W.cols()).cwiseSqrt();
  for (int j = 0; j < n; ++j)
    if (!(sigma[j] > 0.0)) sigma[j] = std::numeric_limits<double>::min();
  Eigen::MatrixXd Ww = pr.W;
  Eigen::VectorXd Tw = pr.T;
  for (Eigen::Index k = 0; k < samples; ++k)
    for (int j = 0; j < n; ++j) {
      Ww.row(k * n + j) /= sigma[j];
      Tw[k * n + j] /= sigma[j];
    }
  Eigen::MatrixXd inverse_information;
  LeastSquaresResult r = solve(Ww, Tw, "weighted_least_squares", &inverse_information);
  r.joint_noise = sigma;
  const Eigen::VectorXd eu = pr.T - pr.W * r.estimate;
  if (pr.row_correlation > 0.0)  // the weighted rows' noise has about unit variance per joint
    r.standard_deviation = sandwich_deviation(inverse_information, Ww, n, pr.row_correlation,
                                              joint_variances(Tw - Ww * r.estimate, n, pr.W.cols()));
  r.residual_rms = std::sqrt(eu.squaredNorm() / static_cast<double>(eu.size()));
  r.condition_number = ols.condition_number;
  return r;
}

}  // namespace ardl
