#include "ardl/regressors/base_parameters.hpp"

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <sstream>

#include "../algorithms/common.hpp"
#include "../core/format_number.hpp"
#include "../model/sampling_range.hpp"
#include "ardl/model/configuration.hpp"
#include "ardl/regressors/regressors.hpp"

namespace ardl {

namespace {

/// Random state for the reduction: q in the joint's sampling range (detail::sampling_range), qd
/// within its velocity bound, qdd in [-2, 2].
void random_state(const Model& model, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                  Eigen::VectorXd& qdd) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (model.has_multi_dof_joints()) {
    // Rotations uniform over SO(3), floating positions within 1 m (random_configuration()),
    // velocities within each joint's bound.
    std::mt19937_64 draw(rng());
    q = random_configuration(model, draw);
    for (int i = 0; i < model.num_bodies(); ++i) {
      const detail::SamplingRange r = detail::sampling_range(model.body(i));
      for (int k = model.idx_vs()[i]; k < model.idx_vs()[i] + model.nvs()[i]; ++k)
        qd[k] = r.velocity * u(rng), qdd[k] = 2.0 * u(rng);
    }
    return;
  }
  for (int i = 0; i < model.nv(); ++i) {
    const detail::SamplingRange r = detail::sampling_range(model.body(i));
    q[i] = 0.5 * (r.lower + r.upper) + 0.5 * (r.upper - r.lower) * u(rng);
    qd[i] = r.velocity * u(rng);
    qdd[i] = 2.0 * u(rng);
  }
}

/// Largest relative mismatch of Y theta and reduce(Y) project(theta) over fresh random states and
/// random parameter vectors: the reduction's own identity, checked before it is returned.
double identity_error(const Model& model, const ParameterLayout& layout, const BaseParameters& base,
                      unsigned seed) {
  const int n = model.nv(), p = layout.size();
  Workspace ws(model, layout);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd q(n), qd(n), qdd(n), theta(p);
  Eigen::MatrixXd Y(n, p);
  double worst = 0.0;
  for (int k = 0; k < 8; ++k) {
    random_state(model, rng, q, qd, qdd);
    for (int c = 0; c < p; ++c) theta[c] = normal(rng);
    inverse_dynamics_regressor_into(model, ws, layout, q, qd, qdd, Y);
    const Eigen::VectorXd full = Y * theta;
    const Eigen::VectorXd reduced = base.reduce(Y) * base.project(theta);
    // Relative to the size of the terms that are summed (cancellation makes |Y theta| small).
    const double size = (Y.cwiseAbs() * theta.cwiseAbs()).maxCoeff();
    if (size > 0) worst = std::max(worst, (full - reduced).cwiseAbs().maxCoeff() / size);
  }
  return worst;
}

}  // namespace

BaseParameters compute_base_parameters(const Model& model, const ParameterLayout& layout,
                                       const BaseParameterOptions& options) {
  if (!layout.fits(model))
    throw DimensionError("compute_base_parameters(): the parameter layout was made for another "
                         "model than \"" + model.name() + "\"");
  if (options.samples < 0)
    detail::throw_invalid_value("compute_base_parameters", "options.samples", options.samples,
                                ">= 0");
  detail::check_non_negative_finite("compute_base_parameters", "options.tolerance",
                                    options.tolerance);
  detail::check_non_negative_finite("compute_base_parameters", "options.coefficient_tolerance",
                                    options.coefficient_tolerance);
  const int n = model.nv(), p = layout.size();
  BaseParameters base;
  if (p == 0) {  // a model without moving joints: nothing to reduce
    base.K_.resize(0, 0);
    base.beta_.resize(0, 0);
    base.pivots_.resize(0);
    return base;
  }
  const int samples = options.samples > 0 ? options.samples : std::max(50, (10 * p + n - 1) / n);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(samples) * n, p);
  Workspace ws(model, layout);
  std::mt19937 rng(options.seed);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < samples; ++k) {
    random_state(model, rng, q, qd, qdd);
    inverse_dynamics_regressor_into(model, ws, layout, q, qd, qdd, W.middleRows(k * n, n));
  }
  // Unit-norm columns: the pivoting then does not depend on units. Columns at rounding level
  // (parameters that cannot act, e.g. the mass of a link whose origin stays on the axes before
  // it) are set to exact zeros first, or scaling would blow their rounding noise up to unit norm.
  // They come out dependent with zero coefficients.
  Eigen::VectorXd scale(p);
  const double largest = W.colwise().norm().maxCoeff();
  for (int c = 0; c < p; ++c) {
    const double norm = W.col(c).norm();
    if (norm <= 1e-10 * largest) {
      W.col(c).setZero();
      scale[c] = 1.0;
    } else {
      scale[c] = norm;
      W.col(c) /= norm;
    }
  }
  // The column-pivoted QR runs on the triangular factor of an unpivoted QR of W: W = Q0 R0
  // and R0 P = Q1 R makes W P = (Q0 Q1) R the pivoted factorisation of W itself (Q0 keeps the
  // column norms the pivoting compares), with a blocked factorisation for the tall W and the
  // unblocked pivoted one on p rows only. On a 203-joint chain with friction columns (W: 26390
  // x 2639) that is the difference between minutes and seconds.
  const Eigen::Index rows = W.rows();
  if (rows > p) {
    Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> compress(W);
    W.topRows(p).triangularView<Eigen::StrictlyLower>().setZero();
    W.conservativeResize(p, Eigen::NoChange);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
  const Eigen::MatrixXd R = qr.matrixR().topRows(std::min<Eigen::Index>(rows, p))
                                .template triangularView<Eigen::Upper>();
  const double r11 = std::abs(R(0, 0));
  const double threshold = options.tolerance > 0.0
                               ? options.tolerance
                               : 1e3 * static_cast<double>(rows) *
                                     std::numeric_limits<double>::epsilon();
  base.threshold_ = threshold;
  base.pivots_.resize(R.rows());
  int b = 0;
  for (Eigen::Index k = 0; k < R.rows(); ++k) {
    base.pivots_[k] = r11 > 0 ? std::abs(R(k, k)) / r11 : 0.0;
    if (base.pivots_[k] > threshold && b == k) ++b;
  }
  const auto& perm = qr.colsPermutation().indices();
  for (int k = 0; k < p; ++k) (k < b ? base.independent_ : base.dependent_).push_back(perm[k]);
  // W E_d = W E_b beta with beta_s = R1^{-1} R2 for the scaled columns W D^{-1}, so
  // beta = D_b^{-1} beta_s D_d.
  const Eigen::MatrixXd R1 = R.topLeftCorner(b, b);
  const Eigen::MatrixXd R2 = R.topRightCorner(b, p - b);
  Eigen::MatrixXd beta(b, p - b);
  if (b > 0 && p > b) beta = R1.triangularView<Eigen::Upper>().solve(R2);
  for (int i = 0; i < b; ++i)
    for (int j = 0; j < p - b; ++j) {
      double& x = beta(i, j);
      x *= scale[base.dependent_[j]] / scale[base.independent_[i]];
      if (std::abs(x) < options.coefficient_tolerance) x = 0.0;
    }
  base.beta_ = beta;
  base.K_ = Eigen::MatrixXd::Zero(b, p);
  for (int i = 0; i < b; ++i) base.K_(i, base.independent_[i]) = 1.0;
  for (int j = 0; j < p - b; ++j) base.K_.col(base.dependent_[j]) = beta.col(j);
  for (int i = 0; i < b; ++i) {
    std::ostringstream name;
    name << layout.names()[base.independent_[i]];
    for (int j = 0; j < p - b; ++j)
      if (beta(i, j) != 0.0)
        name << (beta(i, j) < 0 ? " - " : " + ") << std::abs(beta(i, j)) << "*"
             << layout.names()[base.dependent_[j]];
    base.names_.push_back(name.str());
  }
  const double error = identity_error(model, layout, base, options.seed + 7919);
  if (!(error < 1e-8))
    throw InvalidArgumentError(
        "compute_base_parameters(): the reduction of model \"" + model.name() + "\" (rank " +
        std::to_string(b) + " of " + std::to_string(p) + ") breaks its identity Y theta = "
        "reduce(Y) project(theta) on fresh states by " + detail::format_number(error) +
        " (relative); raise `samples` or set `tolerance`");
  return base;
}

Eigen::VectorXd BaseParameters::project(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  if (theta.size() != full_size())
    throw DimensionError("BaseParameters::project(): theta has size " + std::to_string(theta.size()) +
                         ", expected " + std::to_string(full_size()));
  detail::check_finite("BaseParameters::project", "theta", theta);
  return K_ * theta;
}

namespace {

/// Y_b = Y E_b with the checks naming `fn`.
void checked_reduce(const char* fn, const Eigen::Ref<const Eigen::MatrixXd>& Y,
                    Eigen::Ref<Eigen::MatrixXd> Yb, const std::vector<int>& independent,
                    int full_size) {
  const int size = static_cast<int>(independent.size());
  if (Y.cols() != full_size || Yb.cols() != size || Yb.rows() != Y.rows())
    throw DimensionError(std::string(fn) + "(): Y is " + std::to_string(Y.rows()) + " x " +
                         std::to_string(Y.cols()) + " and Yb " + std::to_string(Yb.rows()) + " x " +
                         std::to_string(Yb.cols()) + ", expected r x " + std::to_string(full_size) +
                         " and r x " + std::to_string(size));
  detail::check_finite(fn, "Y", Y);
  for (int i = 0; i < size; ++i) Yb.col(i) = Y.col(independent[i]);
}

}  // namespace

void BaseParameters::reduce_into(const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                 Eigen::Ref<Eigen::MatrixXd> Yb) const {
  checked_reduce("BaseParameters::reduce_into", Y, Yb, independent_, full_size());
}

Eigen::MatrixXd BaseParameters::reduce(const Eigen::Ref<const Eigen::MatrixXd>& Y) const {
  Eigen::MatrixXd Yb(Y.rows(), size());
  checked_reduce("BaseParameters::reduce", Y, Yb, independent_, full_size());
  return Yb;
}

Eigen::VectorXd BaseParameters::full_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta_b,
                                                const Eigen::Ref<const Eigen::VectorXd>& prior) const {
  if (theta_b.size() != size())
    throw DimensionError("BaseParameters::full_parameters(): theta_b has size " +
                         std::to_string(theta_b.size()) + ", expected size() = " +
                         std::to_string(size()));
  if (prior.size() != full_size())
    throw DimensionError("BaseParameters::full_parameters(): prior has size " +
                         std::to_string(prior.size()) + ", expected full_size() = " +
                         std::to_string(full_size()));
  detail::check_finite("BaseParameters::full_parameters", "theta_b", theta_b);
  detail::check_finite("BaseParameters::full_parameters", "prior", prior);
  Eigen::VectorXd theta = prior;
  const Eigen::VectorXd delta = theta_b - K_ * prior;
  for (int i = 0; i < size(); ++i) theta[independent_[i]] += delta[i];
  return theta;
}

bool BaseParameters::identifiable_alone(int k) const {
  if (k < 0 || k >= full_size())
    throw InvalidArgumentError("BaseParameters::identifiable_alone(): parameter index " + std::to_string(k) +
                               " is outside [0, " + std::to_string(full_size()) + ")");
  // Column k of K is e_i for a kept column alone in its group (and row i of K is then e_k^T).
  for (int i = 0; i < size(); ++i)
    if (independent_[static_cast<std::size_t>(i)] == k)
      return beta_.cols() == 0 || (beta_.row(i).array() == 0.0).all();
  return false;
}

std::vector<int> BaseParameters::identifiable_alone() const {
  std::vector<int> alone;
  for (int k = 0; k < full_size(); ++k)
    if (identifiable_alone(k)) alone.push_back(k);
  return alone;
}

}  // namespace ardl
