#include "ardl/identification/excitation.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "ardl/core/errors.hpp"
#include "ardl/regressors/regressors.hpp"
#include "../detail/sampling_range.hpp"

namespace ardl {

void FourierTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                                 Eigen::Ref<Eigen::VectorXd> qdd) const {
  const double w = 2.0 * M_PI * base_frequency_hz;
  q = q0;
  qd.setZero();
  qdd.setZero();
  for (int l = 1; l <= harmonics(); ++l) {
    const double wl = w * l, s = std::sin(wl * t), c = std::cos(wl * t);
    q += (a.col(l - 1) * s - b.col(l - 1) * c) / wl;
    qd += a.col(l - 1) * c + b.col(l - 1) * s;
    qdd += wl * (b.col(l - 1) * c - a.col(l - 1) * s);
  }
}

double excitation_condition_number(const Model& model, const ParameterLayout& layout,
                                   const BaseParameters& base, const FourierTrajectory& tr, int samples) {
  const int n = model.nv();
  Workspace ws(model, layout);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(samples) * n, base.size());
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int k = 0; k < samples; ++k) {
    tr.evaluate(tr.period() * k / samples, q, qd, qdd);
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
    tr.evaluate(tr.period() * k / grid, q, qd, qdd);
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
  if (o.harmonics < 1 || !(o.base_frequency_hz > 0) || !(o.margin >= 0 && o.margin < 1))
    throw InvalidArgumentError("optimize_excitation(): need harmonics >= 1, base_frequency_hz > 0 "
                               "and 0 <= margin < 1");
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
