#include "ardl/sim/trajectory.hpp"

#include <cmath>
#include <random>
#include <string>

#include "ardl/core/errors.hpp"

namespace ardl::sim {
namespace {

bool positive(double x) { return x > 0.0 && !std::isnan(x); }

}  // namespace

FourierTrajectory::FourierTrajectory(const Model& model, const FourierTrajectoryOptions& o) {
  const char* fn = "FourierTrajectory";
  if (model.has_multi_dof_joints())
    throw ModelError(std::string(fn) + ": a joint-space Fourier series needs single-coordinate "
                     "joints; model \"" + model.name() + "\" has spherical or floating ones");
  if (!(positive(o.period) && std::isfinite(o.period)) || o.harmonics < 1 ||
      !(positive(o.position_margin) && o.position_margin <= 1.0) ||
      !(positive(o.velocity_margin) && o.velocity_margin <= 1.0) || !positive(o.max_amplitude))
    throw InvalidArgumentError(std::string(fn) + ": period > 0, harmonics >= 1, margins in (0, 1] " +
                               "and max_amplitude > 0 required");
  const int n = model.nv(), K = o.harmonics;
  const Eigen::VectorXd lower = model.lower_position_limits(), upper = model.upper_position_limits(),
                        vmax = model.velocity_limits();
  if (o.center.size() != 0 && o.center.size() != n)
    throw DimensionError(std::string(fn) + ": center has size " + std::to_string(o.center.size()) +
                         ", expected " + std::to_string(n));
  w0_ = 2.0 * M_PI / o.period;
  center_.resize(n);
  amplitude_.resize(n, K);
  phase_.resize(n, K);
  // With a_k = s / k: sum_k |a_k| = s H_K and w0 sum_k k |a_k| = s w0 K.
  double harmonic_sum = 0.0;
  for (int k = 1; k <= K; ++k) harmonic_sum += 1.0 / k;
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 2.0 * M_PI);
  for (int i = 0; i < n; ++i) {
    const std::string& joint = model.body(i).joint_name;
    const bool bounded = std::isfinite(lower[i]) && std::isfinite(upper[i]);
    double c = o.center.size() ? o.center[i] : (bounded ? 0.5 * (lower[i] + upper[i]) : 0.0);
    if (!std::isfinite(c) || c <= lower[i] || c >= upper[i])
      throw InvalidArgumentError(std::string(fn) + ": the centre of joint " + joint +
                                 " is not strictly inside its position limits");
    center_[i] = c;
    const double room = std::min(c - lower[i], upper[i] - c);  // inf for unlimited joints
    double bound = std::min(o.max_amplitude, o.position_margin * room);
    bound = std::min(bound, o.velocity_margin * vmax[i] * harmonic_sum / (w0_ * K));
    if (!std::isfinite(bound))
      throw InvalidArgumentError(std::string(fn) + ": joint " + joint + " has no position or " +
                                 "velocity limit: set max_amplitude");
    const double s = bound / harmonic_sum;
    for (int k = 0; k < K; ++k) {
      amplitude_(i, k) = s / (k + 1);
      phase_(i, k) = uniform(rng);
    }
  }
}

FourierTrajectory::FourierTrajectory(Eigen::VectorXd center, Eigen::MatrixXd amplitude,
                                     Eigen::MatrixXd phase, double w0)
    : center_(std::move(center)), amplitude_(std::move(amplitude)), phase_(std::move(phase)), w0_(w0) {
  if (amplitude_.rows() != center_.size() || phase_.rows() != center_.size() ||
      phase_.cols() != amplitude_.cols())
    throw DimensionError("FourierTrajectory: amplitude and phase must both be nv x K, nv = " +
                         std::to_string(center_.size()));
  if (!std::isfinite(w0) || !center_.allFinite() || !amplitude_.allFinite() || !phase_.allFinite())
    throw InvalidArgumentError("FourierTrajectory: coefficients and w0 must be finite");
}

void FourierTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                                 Eigen::Ref<Eigen::VectorXd> qdd) const {
  const int n = size();
  if (q.size() != n || qd.size() != n || qdd.size() != n)
    throw DimensionError("FourierTrajectory::evaluate: outputs must have size " + std::to_string(n));
  if (!std::isfinite(t)) throw NonFiniteError("FourierTrajectory::evaluate: t is " + std::to_string(t));
  for (int i = 0; i < n; ++i) {
    double p = center_[i], v = 0.0, a = 0.0;
    for (int k = 0; k < amplitude_.cols(); ++k) {
      const double w = (k + 1) * w0_, arg = w * t + phase_(i, k);
      const double s = std::sin(arg), c = std::cos(arg), A = amplitude_(i, k);
      p += A * s;
      v += A * w * c;
      a -= A * w * w * s;
    }
    q[i] = p;
    qd[i] = v;
    qdd[i] = a;
  }
}

Eigen::VectorXd FourierTrajectory::position_bound() const { return amplitude_.cwiseAbs().rowwise().sum(); }

Eigen::VectorXd FourierTrajectory::velocity_bound() const {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(size());
  for (int k = 0; k < amplitude_.cols(); ++k) b += (k + 1) * w0_ * amplitude_.col(k).cwiseAbs();
  return b;
}

}  // namespace ardl::sim
