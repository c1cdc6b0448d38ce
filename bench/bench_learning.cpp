// Learning benchmark: one control step of the semi-parametric RBF network (predict, then learn
// with the consistency transform) on the LWR IV shapes: 21 inputs (q, qd, qdd), 7 outputs,
// 43 base parameters; 64 random samples in the box, cycling.
//
// Benchmarks are named ARDL/rbf_step/<variant>/k:
//   dense        the exact step, P and D folded every update_batch = 4 steps (the default)
//   dense_fold1  the exact step, folded at every step (P and D read and written every step)
//   sparse       activation_threshold = 1e-3 (restricted update, an approximation)
//   ref/stream_read/MB   a read-only pass over MB megabytes of doubles, for the bandwidth
// Counters: bytes = SemiParametricRbfNetwork::memory_bytes(), active = basis functions updated
// per step, GB/s = bytes / time (stream_read; for the steps: of P's triangle and D, read once).
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/learning/semi_parametric_rbf_network.hpp"

namespace {

using ardl::learning::RbfNetworkOptions;
using ardl::learning::SemiParametricRbfNetwork;

constexpr int kInputs = 21, kOutputs = 7, kParameters = 43, kSamples = 64;

RbfNetworkOptions lwr_options(int k) {
  RbfNetworkOptions o;
  o.input_lower.resize(kInputs);
  o.input_upper.resize(kInputs);
  for (int i = 0; i < 7; ++i) {
    o.input_lower[i] = -3.0, o.input_upper[i] = 3.0;            // q
    o.input_lower[7 + i] = -2.0, o.input_upper[7 + i] = 2.0;    // qd
    o.input_lower[14 + i] = -5.0, o.input_upper[14 + i] = 5.0;  // qdd
  }
  o.outputs = kOutputs;
  o.basis_count = k;
  return o;
}

void rbf_step(benchmark::State& state, int variant) {
  const int k = static_cast<int>(state.range(0));
  RbfNetworkOptions o = lwr_options(k);
  if (variant == 1) o.update_batch = 1;
  if (variant == 2) o.activation_threshold = 1e-3;
  SemiParametricRbfNetwork model(o, kParameters);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> x, tau, theta, dtheta;
  std::vector<Eigen::MatrixXd> Y;
  Eigen::VectorXd th = Eigen::VectorXd::Zero(kParameters);
  for (int s = 0; s < kSamples; ++s) {
    Eigen::VectorXd xs(kInputs);
    for (int i = 0; i < kInputs; ++i) xs[i] = o.input_lower[i] + (o.input_upper[i] - o.input_lower[i]) * u(rng);
    x.push_back(xs);
    tau.push_back(Eigen::VectorXd::Random(kOutputs));
    Y.push_back(Eigen::MatrixXd::Random(kOutputs, kParameters));
    dtheta.push_back(1e-3 * Eigen::VectorXd::Random(kParameters));
    th += dtheta.back();
    theta.push_back(th);
  }
  Eigen::VectorXd y(kOutputs);
  int s = 0;
  double active = 0.0;
  long steps = 0;
  for (auto _ : state) {
    model.predict(x[s], y);
    model.learn(x[s], tau[s], Y[s], theta[s], dtheta[s]);
    benchmark::DoNotOptimize(y.data());
    active += model.network().last_active_count();
    ++steps;
    s = (s + 1) % kSamples;
  }
  const double streamed = 8.0 * (double(k) * (k + 1) / 2 + double(kOutputs) * k * kParameters);
  state.counters["bytes"] = static_cast<double>(model.memory_bytes());
  state.counters["active"] = active / static_cast<double>(steps);
  state.counters["GB/s"] = benchmark::Counter(streamed * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void stream_read(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0)) * 1024 * 1024 / 8;
  std::vector<double> a(n, 1.0);
  for (auto _ : state) {
    const Eigen::Map<const Eigen::VectorXd> v(a.data(), static_cast<Eigen::Index>(n));
    double sum = v.sum();
    benchmark::DoNotOptimize(sum);
  }
  state.counters["GB/s"] = benchmark::Counter(8.0 * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK_CAPTURE(rbf_step, dense, 0)->Name("ARDL/rbf_step/dense")->RangeMultiplier(2)->Range(256, 2048)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(rbf_step, dense_fold1, 1)->Name("ARDL/rbf_step/dense_fold1")->RangeMultiplier(2)->Range(256, 2048)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(rbf_step, sparse, 2)->Name("ARDL/rbf_step/sparse")->RangeMultiplier(2)->Range(256, 2048)->Unit(benchmark::kMicrosecond);
BENCHMARK(stream_read)->Name("ref/stream_read")->Arg(4)->Arg(22)->Arg(256)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
