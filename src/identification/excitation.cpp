#include "ardl/identification/excitation.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "ardl/core/errors.hpp"
#include "ardl/regressors/regressors.hpp"
#include "../model/sampling_range.hpp"
#include "../model/check_inputs.hpp"
#include "../regressors/check_fits.hpp"

namespace ardl {

namespace {

/// q0 (n), a and b (n x harmonics, the same harmonics), finite, and a positive finite frequency.
/// The fields are named "trajectory.q0", ... or, for the trajectory's own evaluate(), "q0", ...
void check_trajectory(const char* fn, const FourierTrajectory& tr, bool own) {
  const Eigen::Index n = tr.q0.size();
  if (tr.a.rows() != n || tr.b.rows() != n || tr.b.cols() != tr.a.cols())
    throw DimensionError(std::string(fn) + "(): " + (own ? "a" : "trajectory.a") + " is " +
                         std::to_string(tr.a.rows()) + " x " + std::to_string(tr.a.cols()) +
                         " and " + (own ? "b " : "trajectory.b ") + std::to_string(tr.b.rows()) +
                         " x " + std::to_string(tr.b.cols()) + ", expected both q0.size() x " +
                         "harmonics = " + std::to_string(n) + " x " + std::to_string(tr.a.cols()));
  detail::check_positive_finite(fn, own ? "base_frequency_hz" : "trajectory.base_frequency_hz",
                                tr.base_frequency_hz);
  detail::check_finite(fn, own ? "q0" : "trajectory.q0", tr.q0);
  detail::check_finite(fn, own ? "a" : "trajectory.a", tr.a);
  detail::check_finite(fn, own ? "b" : "trajectory.b", tr.b);
}

/// FourierTrajectory::evaluate() without the checks (sizes fit, everything finite).
void evaluate_unchecked(const FourierTrajectory& tr, double t, Eigen::Ref<Eigen::VectorXd> q,
                        Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd) {
  const double w = 2.0 * M_PI * tr.base_frequency_hz;
  q = tr.q0;
  qd.setZero();
  qdd.setZero();
  for (int l = 1; l <= tr.harmonics(); ++l) {
    const double wl = w * l, s = std::sin(wl * t), c = std::cos(wl * t);
    q += (tr.a.col(l - 1) * s - tr.b.col(l - 1) * c) / wl;
    qd += tr.a.col(l - 1) * c + tr.b.col(l - 1) * s;
    qdd += wl * (tr.b.col(l - 1) * c - tr.a.col(l - 1) * s);
  }
}

}  // namespace

void FourierTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                                 Eigen::Ref<Eigen::VectorXd> qdd) const {
  const char* fn = "FourierTrajectory::evaluate";
  check_trajectory(fn, *this, true);
  for (const auto& [x, name] : {std::pair{&q, "q"}, {&qd, "qd"}, {&qdd, "qdd"}})
    if (x->size() != q0.size())
      throw DimensionError(std::string(fn) + "(): " + name + " has size " +
                           std::to_string(x->size()) + ", expected q0.size() = " +
                           std::to_string(q0.size()));
  if (!std::isfinite(t)) throw NonFiniteError(std::string(fn) + "(): t is " + std::to_string(t));
  evaluate_unchecked(*this, t, q, qd, qdd);
}

double excitation_condition_number(const Model& model, const ParameterLayout& layout,
                                   const BaseParameters& base, const FourierTrajectory& tr, int samples) {
  const char* fn = "excitation_condition_number";
  const int n = model.nv();
  ardl::detail::check_layout_and_base_fit(fn, model, layout, base);
  detail::check_size(fn, "trajectory.q0", tr.q0.size(), n, "model.nv()", model);
  check_trajectory(fn, tr, false);
  if (samples < 1) detail::throw_invalid_value(fn, "samples", samples, ">= 1");
  if (base.size() == 0)
    throw InvalidArgumentError(std::string(fn) + "(): the model has no base parameters (model \"" +
                               model.name() + "\"): nothing to excite");
  Workspace ws(model, layout);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(samples) * n, base.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < samples; ++k) {
    evaluate_unchecked(tr, tr.period() * k / samples, q, qd, qdd);
    base.reduce_into(inverse_dynamics_regressor(model, ws, layout, q, qd, qdd), W.middleRows(k * n, n));
  }
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  return sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : std::numeric_limits<double>::infinity();
}

namespace {

/// Scales each joint's coefficients so that the trajectory stays inside the shrunk limits.
void fit_into_limits(const Model& model, const ExcitationOptions& o, FourierTrajectory& tr) {
  const int n = model.nv(), grid = 4000;
  Eigen::VectorXd q(n), qd(n), qdd(n), q_dev = Eigen::VectorXd::Zero(n), v_max = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < grid; ++k) {
    evaluate_unchecked(tr, tr.period() * k / grid, q, qd, qdd);
    q_dev = q_dev.cwiseMax((q - tr.q0).cwiseAbs());
    v_max = v_max.cwiseMax(qd.cwiseAbs());
  }
  for (int j = 0; j < n; ++j) {
    const auto& L = model.body(j).limits;
    const double half = 0.5 * (detail::sampling_range(model.body(j)).upper -
                               detail::sampling_range(model.body(j)).lower);
    const double vlim = std::isfinite(L.velocity) ? L.velocity : o.default_velocity_limit;
    double s = 1.0;
    if (q_dev[j] > 0) s = std::min(s, (1.0 - o.margin) * half / q_dev[j]);
    if (v_max[j] > 0) s = std::min(s, (1.0 - o.margin) * vlim / v_max[j]);
    tr.a.row(j) *= s;
    tr.b.row(j) *= s;
  }
}

}  // namespace

FourierTrajectory optimize_excitation(const Model& model, const ParameterLayout& layout,
                                      const BaseParameters& base, const ExcitationOptions& o) {
  const char* fn = "optimize_excitation";
  // A Fourier series per coordinate of q: single-coordinate joints only.
  if (model.has_multi_dof_joints()) detail::throw_multi_dof_unsupported(fn, model);
  if (o.harmonics < 1) detail::throw_invalid_value(fn, "options.harmonics", o.harmonics, ">= 1");
  detail::check_positive_finite(fn, "options.base_frequency_hz", o.base_frequency_hz);
  if (!(o.margin >= 0 && o.margin < 1))
    detail::throw_invalid_value(fn, "options.margin", o.margin, "in [0, 1)");
  detail::check_positive_finite(fn, "options.default_velocity_limit", o.default_velocity_limit);
  if (o.condition_samples < 1)
    detail::throw_invalid_value(fn, "options.condition_samples", o.condition_samples, ">= 1");
  if (o.iterations < 0) detail::throw_invalid_value(fn, "options.iterations", o.iterations, ">= 0");
  ardl::detail::check_layout_and_base_fit(fn, model, layout, base);
  const int n = model.nv();
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  FourierTrajectory best;
  best.base_frequency_hz = o.base_frequency_hz;
  best.q0.resize(n);
  for (int j = 0; j < n; ++j) {
    const detail::SamplingRange r = detail::sampling_range(model.body(j));
    best.q0[j] = 0.5 * (r.lower + r.upper);
  }
  auto random_coefficients = [&](FourierTrajectory& tr, const FourierTrajectory* around, double step) {
    tr.a.resize(n, o.harmonics);
    tr.b.resize(n, o.harmonics);
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < o.harmonics; ++l) {
        tr.a(j, l) = (around ? around->a(j, l) : 0.0) + step * normal(rng);
        tr.b(j, l) = (around ? around->b(j, l) : 0.0) + step * normal(rng);
      }
    fit_into_limits(model, o, tr);
  };
  random_coefficients(best, nullptr, 1.0);
  double best_cond = excitation_condition_number(model, layout, base, best, o.condition_samples);
  double step = 0.5;
  for (int it = 0; it < o.iterations; ++it) {
    FourierTrajectory trial = best;
    const double scale = std::max(best.a.cwiseAbs().maxCoeff(), best.b.cwiseAbs().maxCoeff());
    random_coefficients(trial, &best, step * scale);
    const double cond = excitation_condition_number(model, layout, base, trial, o.condition_samples);
    if (cond < best_cond) {
      best = trial;
      best_cond = cond;
    } else {
      step = std::max(0.02, step * 0.97);
    }
  }
  return best;
}

}  // namespace ardl
