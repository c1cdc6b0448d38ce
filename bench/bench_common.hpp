// What bench_dynamics and bench_regressors share: the protocol constants, the chain files and
// the registration of one benchmark that cycles through a problem's states.
// Build definitions: ARDL_BENCH_CHAIN_DIR, ARDL_BENCH_ARMS (comma-separated arm counts).
#pragma once

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/model/model.hpp"

namespace ardl::bench {

constexpr int kStates = 5000;          ///< random states per chain, cycled in the timed loop
constexpr int kArms[] = {ARDL_BENCH_ARMS};

inline std::string chain_file(int arms) {
  return std::string(ARDL_BENCH_CHAIN_DIR) + "/kuka_lwr4_chain" + std::to_string(arms) + ".urdf";
}

/// The random states every benchmark draws: positions uniform within the joint limits ([-pi, pi]
/// where a joint has none), other vectors uniform in [-scale, scale]; one engine per seed.
class StateSampler {
 public:
  StateSampler(const ardl::Model& model, unsigned seed)
      : lo_(model.lower_position_limits()), hi_(model.upper_position_limits()), rng_(seed) {
    for (Eigen::Index i = 0; i < lo_.size(); ++i)
      if (!std::isfinite(lo_[i]) || !std::isfinite(hi_[i])) lo_[i] = -M_PI, hi_[i] = M_PI;
  }
  Eigen::VectorXd position() {
    Eigen::VectorXd x(lo_.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = lo_[i] + (hi_[i] - lo_[i]) * u01_(rng_);
    return x;
  }
  Eigen::VectorXd uniform(double scale = 1.0) {
    Eigen::VectorXd x(lo_.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = scale * u11_(rng_);
    return x;
  }

 private:
  Eigen::VectorXd lo_, hi_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u01_{0.0, 1.0}, u11_{-1.0, 1.0};
};

/// Registers NAME/DOF; body(problem, k) runs state k, k cycling through kStates. P needs `n`.
template <class P, class F>
void register_cycling(const std::string& name, P* p, F body) {
  benchmark::RegisterBenchmark((name + "/" + std::to_string(p->n)).c_str(),
                               [p, body](benchmark::State& st) {
                                 int k = 0;
                                 for (auto _ : st) {
                                   body(*p, k);
                                   if (++k == kStates) k = 0;
                                 }
                                 st.counters["dof"] = p->n;
                               })
      ->Unit(benchmark::kNanosecond);
}

}  // namespace ardl::bench
