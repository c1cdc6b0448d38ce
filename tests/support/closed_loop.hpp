// A closed loop without MuJoCo for the controller tests: the model integrated by ARDL's own
// forward dynamics (semi-implicit Euler, no friction) tracking a smooth exciting reference.
#pragma once

#include <cmath>
#include <random>

#include "ardl/ardl.hpp"

namespace ardl::test {

/// q_d(t) = center + sum_k amp_k sin(2 pi freq_k t + phase_k) per joint (K terms), and its
/// derivatives. make_exciting_reference keeps |q_d - center| within a third of the joint range.
struct SineReference {
  Eigen::VectorXd center;
  Eigen::MatrixXd amp, freq, phase;  // nv x K
  void at(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
    const Eigen::ArrayXXd w = 2.0 * M_PI * freq.array();
    const Eigen::ArrayXXd arg = w * t + phase.array();
    q = center + (amp.array() * arg.sin()).rowwise().sum().matrix();
    qd = (amp.array() * w * arg.cos()).rowwise().sum().matrix();
    qdd = (-amp.array() * w.square() * arg.sin()).rowwise().sum().matrix();
  }
};

inline SineReference make_exciting_reference(const Model& m, unsigned seed, int terms = 3,
                                             double max_amplitude = 0.8) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = m.nv();
  SineReference r;
  r.center = Eigen::VectorXd::Zero(n);
  r.amp = r.freq = r.phase = Eigen::MatrixXd::Zero(n, terms);
  for (int j = 0; j < n; ++j) {
    const auto& L = m.body(j).limits;
    const double lo = std::isfinite(L.lower) ? L.lower : -M_PI, hi = std::isfinite(L.upper) ? L.upper : M_PI;
    r.center[j] = 0.5 * (lo + hi) + 0.2 * (hi - lo) * (u(rng) - 0.5);
    const double total = std::min(max_amplitude, (hi - lo) / 3.0);
    double sum = 0.0;
    for (int k = 0; k < terms; ++k) sum += (r.amp(j, k) = 0.3 + u(rng));
    r.amp.row(j) *= total / sum;
    for (int k = 0; k < terms; ++k) {
      r.freq(j, k) = 0.1 + 0.5 * u(rng);  // Hz
      r.phase(j, k) = 2.0 * M_PI * u(rng);
    }
  }
  return r;
}

/// The plant and the per-tick protocol of control/controller.hpp: compute at (q_k, qd_k), learn
/// with the torque applied over (t_k-1, t_k] (the applied one on the first tick), then hold tau_k
/// over one period of semi-implicit Euler.
class ClosedLoop {
 public:
  ClosedLoop(const Model& model, const SineReference& reference, double dt = 1e-3)
      : model_(model), ws_(model_), reference_(reference), dt_(dt) {
    reference_.at(0.0, q, qd, qdd_d);
    q_d = q;
    qd_d = qd;
    tau_previous = Eigen::VectorXd::Zero(model.nv());
  }

  /// Runs `steps` ticks; observe(k, t) after compute()/learn() of tick k, before the plant moves.
  template <class Observe>
  void run(control::Controller& c, int steps, Observe observe) {
    for (int i = 0; i < steps; ++i, ++k_) {
      const double t = k_ * dt_;
      reference_.at(t, q_d, qd_d, qdd_d);
      const Eigen::VectorXd& tau = c.compute(t, q, qd, q_d, qd_d, qdd_d);
      c.learn(k_ == 0 ? tau : tau_previous);
      observe(k_, t);
      const Eigen::VectorXd& qdd = forward_dynamics(model_, ws_, q, qd, tau);
      qd += dt_ * qdd;
      q += dt_ * qd;
      tau_previous = tau;
    }
  }
  void run(control::Controller& c, int steps) {
    run(c, steps, [](int, double) {});
  }

  const Model& model() const { return model_; }
  Workspace& workspace() { return ws_; }
  double dt() const { return dt_; }

  Eigen::VectorXd q, qd, q_d, qd_d, qdd_d, tau_previous;

 private:
  Model model_;
  Workspace ws_;
  SineReference reference_;
  double dt_;
  long k_ = 0;
};

}  // namespace ardl::test
