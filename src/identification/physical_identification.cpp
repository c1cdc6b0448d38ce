#include "ardl/identification/physical_identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"

namespace ardl {

namespace {

/// E_a = J(e_a): J is linear in the 10 parameters of a body.
const std::array<Eigen::Matrix4d, 10>& pseudo_inertia_basis() {
  static const std::array<Eigen::Matrix4d, 10> E = [] {
    std::array<Eigen::Matrix4d, 10> e;
    for (int a = 0; a < 10; ++a) e[a] = pseudo_inertia(Vector10d::Unit(a));
    return e;
  }();
  return E;
}

struct Barrier {
  double value = 0.0;  // -sum log det (J_i - eps 1) - sum log (theta_k - eps) over `positive`
  bool feasible = true;
};

Barrier barrier(const Eigen::VectorXd& theta, int nb, double eps, const std::vector<int>& positive) {
  Barrier b;
  for (int i = 0; i < nb; ++i) {
    const Eigen::Matrix4d J = pseudo_inertia(theta.segment<10>(10 * i)) - eps * Eigen::Matrix4d::Identity();
    Eigen::LLT<Eigen::Matrix4d> llt(J);
    if (llt.info() != Eigen::Success) return {0.0, false};
    const Eigen::Matrix4d L = llt.matrixL();
    for (int k = 0; k < 4; ++k) {
      if (!(L(k, k) > 0.0)) return {0.0, false};
      b.value -= 2.0 * std::log(L(k, k));
    }
  }
  for (int k : positive) {
    if (!(theta[k] - eps > 0.0)) return {0.0, false};
    b.value -= std::log(theta[k] - eps);
  }
  return b;
}

[[noreturn]] void throw_invalid(const std::string& what) {
  throw InvalidArgumentError("identify_physically_consistent(): " + what);
}

}  // namespace

PhysicalIdentificationResult identify_physically_consistent(const Model& model,
                                                            const ParameterLayout& layout,
                                                            const RegressionProblem& problem,
                                                            const PhysicalIdentificationOptions& o) {
  const char* fn = "identify_physically_consistent";
  const int p = layout.size(), nb = model.num_bodies();
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  if (problem.W.cols() != p)
    throw DimensionError(std::string(fn) + "(): problem.W is " + std::to_string(problem.W.rows()) +
                         " x " + std::to_string(problem.W.cols()) +
                         ", expected rows x layout.size() = " + std::to_string(p) +
                         " (the full layout, not base parameters)");
  if (problem.T.size() != problem.W.rows())
    throw DimensionError(std::string(fn) + "(): problem.T has size " +
                         std::to_string(problem.T.size()) + ", expected problem.W.rows() = " +
                         std::to_string(problem.W.rows()));
  detail::check_finite(fn, "problem.W", problem.W);
  detail::check_finite(fn, "problem.T", problem.T);
  detail::check_non_negative_finite(fn, "options.regularization", o.regularization);
  detail::check_non_negative_finite(fn, "options.epsilon", o.epsilon);
  detail::check_positive_finite(fn, "options.relative_gap", o.relative_gap);
  if (o.max_newton_iterations < 0)
    detail::throw_invalid_value(fn, "options.max_newton_iterations", o.max_newton_iterations,
                                ">= 0");
  Eigen::VectorXd theta = o.initial;
  if (theta.size() == 0) {
    theta = Eigen::VectorXd::Zero(p);
    for (int i = 0; i < nb; ++i)
      theta.segment<10>(10 * i) = parameters_from_inertia({1.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity()});
  }
  if (theta.size() != p)
    throw DimensionError(std::string(fn) + "(): options.initial has size " + std::to_string(theta.size()) +
                         ", expected layout.size() = " + std::to_string(p));
  // Held parameters, and the joint parameters that must be non-negative: Fv, Fc, Ia. Those
  // held enter no barrier (they are constants) but must be admissible.
  if (!theta.allFinite()) throw NonFiniteError(std::string(fn) + "(): options.initial is not finite");
  if (o.prior.size() && !o.prior.allFinite()) throw NonFiniteError(std::string(fn) + "(): options.prior is not finite");
  std::vector<bool> is_fixed(p, false);
  for (int k : o.fixed) {
    if (k < 0 || k >= p)
      throw_invalid("options.fixed holds index " + std::to_string(k) + ", expected 0 to layout.size() - 1 = " +
                    std::to_string(p - 1));
    is_fixed[k] = true;
  }
  std::vector<int> positive;
  for (int j = 0; j < model.nv(); ++j)
    for (const char* kind : {"Fv", "Fc", "Ia"}) {
      const int k = layout.joint_column(j, kind);
      if (k < 0) continue;
      if (is_fixed[k]) {
        if (!(theta[k] >= 0.0))
          throw PhysicalConsistencyError(std::string(fn) + "(): " + layout.names()[k] + " is held at " +
                                         std::to_string(theta[k]) + ", expected >= 0");
        continue;
      }
      positive.push_back(k);
      const double start = std::max(1e-3, o.epsilon + 1e-3);
      if (!(theta[k] > o.epsilon)) theta[k] = start;
    }
  std::vector<int> free;
  for (int k = 0; k < p; ++k)
    if (!is_fixed[k]) free.push_back(k);
  if (!barrier(theta, nb, o.epsilon, positive).feasible)
    throw PhysicalConsistencyError(std::string(fn) + "(): options.initial is not physically consistent");

  const Eigen::VectorXd prior = o.prior.size() ? o.prior : theta;
  if (prior.size() != p)
    throw DimensionError(std::string(fn) + "(): options.prior has size " + std::to_string(prior.size()) +
                         ", expected layout.size() = " + std::to_string(p));
  const Eigen::VectorXd weights = o.prior_weights.size() ? o.prior_weights : Eigen::VectorXd::Ones(p);
  if (weights.size() != p)
    throw DimensionError(std::string(fn) + "(): options.prior_weights has size " + std::to_string(weights.size()) +
                         ", expected layout.size() = " + std::to_string(p));
  for (int k = 0; k < p; ++k)
    if (!(weights[k] >= 0.0 && std::isfinite(weights[k])))
      throw_invalid("options.prior_weights[" + std::to_string(k) + "] (" + layout.names()[k] + ") is " +
                    std::to_string(weights[k]) + ", expected non-negative and finite");
  // 1/2 |W theta - T|^2 + delta/2 |theta - prior|^2 = 1/2 theta^T G theta - c^T theta + const.
  const Eigen::MatrixXd GW = problem.W.transpose() * problem.W;
  const Eigen::VectorXd cW = problem.W.transpose() * problem.T;
  const double TT = problem.T.squaredNorm();
  const double delta = o.regularization * GW.diagonal().mean();
  Eigen::MatrixXd G = GW;
  G.diagonal() += delta * weights;
  const Eigen::VectorXd c = cW + delta * weights.cwiseProduct(prior);
  const double cc = TT + delta * weights.dot(prior.cwiseProduct(prior));
  auto residual = [&](const Eigen::VectorXd& x) { return 0.5 * x.dot(G * x) - c.dot(x) + 0.5 * cc; };
  const auto& E = pseudo_inertia_basis();
  const double m = 4.0 * nb + static_cast<double>(positive.size());  // barrier degree
  double t = m / std::max(residual(theta), 1e-300);
  PhysicalIdentificationResult r;
  Eigen::MatrixXd H(p, p);
  Eigen::VectorXd grad(p);
  for (int outer = 0; outer < 60 && r.newton_iterations < o.max_newton_iterations; ++outer) {
    double previous_decrement = std::numeric_limits<double>::infinity();
    // Centred: Newton stopped because nothing was left to gain at this t, not at a step limit.
    bool centred = false;
    for (int it = 0; it < 100 && r.newton_iterations < o.max_newton_iterations; ++it) {
      ++r.newton_iterations;
      H = t * G;
      grad = t * (G * theta - c);
      for (int i = 0; i < nb; ++i) {
        const Eigen::Matrix4d J = pseudo_inertia(theta.segment<10>(10 * i)) - o.epsilon * Eigen::Matrix4d::Identity();
        const Eigen::Matrix4d Ji = J.inverse();
        std::array<Eigen::Matrix4d, 10> JE;
        for (int a = 0; a < 10; ++a) JE[a] = Ji * E[a];
        for (int a = 0; a < 10; ++a) {
          grad[10 * i + a] -= JE[a].trace();
          for (int b = 0; b <= a; ++b) {
            const double h = (JE[a] * JE[b]).trace();
            H(10 * i + a, 10 * i + b) += h;
            if (b != a) H(10 * i + b, 10 * i + a) += h;
          }
        }
      }
      for (int k : positive) {
        const double slack = theta[k] - o.epsilon;
        grad[k] -= 1.0 / slack;
        H(k, k) += 1.0 / (slack * slack);
      }
      // Newton on the free parameters; the held ones do not move.
      Eigen::VectorXd step = Eigen::VectorXd::Zero(p);
      if (free.size() == static_cast<std::size_t>(p))
        step = -H.ldlt().solve(grad);
      else if (!free.empty())
        step(free) = -H(free, free).ldlt().solve(grad(free));
      const double decrement = -grad.dot(step);
      // decrement / 2 bounds the distance to the centre of t * residual + barrier (1e-8 / t in
      // residual units). Near the centre Newton shrinks it by orders of magnitude per step; when
      // it stops shrinking it sits on the rounding floor of t * residual at large t (the
      // ill-conditioned H along poorly observed directions), and further steps only creep.
      // A Newton system singular to working precision (t G dwarfs the barrier's curvature at
      // large t): no step this t can resolve, as centred as it gets.
      if (!step.allFinite()) {
        centred = true;
        break;
      }
      const double f0 = t * residual(theta) + barrier(theta, nb, o.epsilon, positive).value;
      // Also centred when the decrease left is below what f resolves (1e-12 of it: the line
      // search's slack accepts steps of that size, which would only creep).
      centred = !(decrement > 1e-8) || decrement < 1e-12 * std::abs(f0) ||
                (decrement < 1e-3 && decrement > 0.5 * previous_decrement);
      if (centred) break;
      previous_decrement = decrement;
      double s = 1.0, f = f0;
      bool accepted = false;
      for (int ls = 0; ls < 60 && !accepted; ++ls, s *= 0.5) {
        const Eigen::VectorXd trial = theta + s * step;
        const Barrier bt = barrier(trial, nb, o.epsilon, positive);
        // The slack absorbs rounding of f at large t.
        f = bt.feasible ? t * residual(trial) + bt.value : f0;
        accepted = bt.feasible && f <= f0 - 0.25 * s * decrement + 1e-13 * std::abs(f0);
        if (accepted) theta = trial;
      }
      // No decrease left that rounding can resolve (no step accepted, or one accepted by the
      // slack alone): this t is centred as well as it can be.
      if (!accepted || f0 - f <= 1e-12 * std::abs(f0)) {
        centred = true;
        break;
      }
    }
    if (centred && m / t < o.relative_gap * std::max(residual(theta), 1e-300)) {
      r.converged = true;
      break;
    }
    t *= 10.0;
  }
  r.theta = theta;
  r.residual_rms = std::sqrt((problem.T - problem.W * theta).squaredNorm() / static_cast<double>(problem.T.size()));
  r.min_pseudo_inertia_eigenvalue.resize(nb);
  for (int i = 0; i < nb; ++i)
    r.min_pseudo_inertia_eigenvalue[i] =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(pseudo_inertia(theta.segment<10>(10 * i)),
                                                       Eigen::EigenvaluesOnly)
            .eigenvalues()(0);
  return r;
}

}  // namespace ardl
