// Gaussian-mixture benchmark: one control step of the semi-parametric Gaussian mixture at the
// LWR IV shapes (x = [q; qd; qdd], 21 inputs, 7 outputs, D = 28, 43 base parameters) with 10, 50
// and 200 components, cycling through 1000 pre-drawn samples.
//
// Benchmarks are named ARDL/FUNCTION/COMPONENTS:
//   ARDL/gmm_step       predict(x) + learn(x, tau, Y, theta, dtheta) with dtheta != 0 every
//                       step: the transform of every component, then the mixture's learning step
//   ARDL/gmm_predict    predict(x) alone (Gaussian mixture regression)
//   ARDL/gmm_learn      learn() with dtheta = 0 (no transform)
//   ARDL/gmm_transform  IncrementalGaussianMixture::transform of every component alone
//   ARDL/gmm_step_all_updated  gmm_step on a mixture of identical components: equal posteriors,
//                       so every component is updated on every step (the worst case)
// The correction callback is a cheap synthetic one (it copies a fixed h and G, and the map is tiny
// so the mixture stays in its steady state): its cost, the robot's RNEA Jacobian at each
// component's input mean, is not measured here. The components overlap (means 0.1 apart,
// sigma 0.1 in units of the range); in 28 dimensions the posteriors are still peaked, and a
// component whose update is below rounding is skipped: counter "updated" is the mean number of
// components a learning step changed (0 for ARDL/gmm_predict, which does not learn), "bytes"
// memory_bytes() of the model.
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kInputs = 21, kOutputs = 7, kParameters = 43, kSamples = 1000;

struct Problem {
  int components;
  MatrixXd G0, Y;
  VectorXd h0, theta, dtheta, zero;
  std::vector<VectorXd> x, tau;
  std::unique_ptr<ardl::learning::SemiParametricGaussianMixture> model;
  std::unique_ptr<ardl::learning::IncrementalGaussianMixture> mixture;  // for the transform alone

  bool identical;  // every component the same: equal posteriors, all updated (the worst case)

  Problem(int k, unsigned seed, bool identical_components)
      : components(k), identical(identical_components) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> N(0.0, 1.0);
    auto gaussian = [&](int n, double s) {
      VectorXd v(n);
      for (int i = 0; i < n; ++i) v[i] = s * N(rng);
      return v;
    };
    const int D = kInputs + kOutputs;
    G0 = MatrixXd::Constant(kOutputs, kInputs, 1e-12);
    h0 = VectorXd::Constant(kOutputs, 1e-12);
    Y = MatrixXd::Zero(kOutputs, kParameters);
    for (int c = 0; c < kParameters; ++c) Y.col(c) = gaussian(kOutputs, 0.1);
    theta = gaussian(kParameters, 1.0);
    dtheta = VectorXd::Constant(kParameters, 1e-9);
    zero = VectorXd::Zero(kParameters);
    ardl::learning::IncrementalGaussianMixtureOptions o;
    o.inputs = kInputs;
    o.outputs = kOutputs;
    o.range = VectorXd::Ones(D);
    o.delta = 0.1;
    o.novelty = 1e-6;      // samples drawn from the components are rarely novel
    o.max_components = k;
    o.min_support = 0.0;   // no pruning: the component count stays k
    const MatrixXd* G = &G0;
    const VectorXd* h = &h0;
    model = std::make_unique<ardl::learning::SemiParametricGaussianMixture>(
        o, kParameters,
        [G, h](const ardl::learning::VectorRef&, const ardl::learning::VectorRef&,
               Eigen::Ref<VectorXd> h_out, Eigen::Ref<MatrixXd> G_out) {
          h_out = *h;
          G_out = *G;
        });
    mixture = std::make_unique<ardl::learning::IncrementalGaussianMixture>(o);
    // k overlapping components (means 0.1 apart in units of the range, sigma 0.1), then samples
    // drawn from them.
    std::vector<VectorXd> means;
    for (int j = 0; j < k; ++j) means.push_back(identical && j > 0 ? means[0] : gaussian(D, 0.1));
    const MatrixXd C = 0.01 * MatrixXd::Identity(D, D);
    std::uniform_int_distribution<int> pick(0, k - 1);
    for (int i = 0; i < kSamples; ++i) {
      const VectorXd z = means[pick(rng)] + gaussian(D, 0.1);
      x.push_back(z.head(kInputs));
      tau.push_back(z.tail(kOutputs) + Y * theta);
    }
    for (int j = 0; j < k; ++j) {
      model->mixture().insert(means[j], C, 50.0, 100.0);
      mixture->insert(means[j], C, 50.0, 100.0);
    }
  }
};

std::vector<std::unique_ptr<Problem>> g_problems;

template <class F>
void add(const std::string& name, Problem* p, F f, bool learns) {
  benchmark::RegisterBenchmark((name + "/" + std::to_string(p->components)).c_str(),
                               [p, f, learns](benchmark::State& state) {
                                 int k = 0;
                                 double updated = 0.0;
                                 for (auto _ : state) {
                                   f(*p, k);
                                   updated += p->model->mixture().updated_last();
                                   k = k + 1 == kSamples ? 0 : k + 1;
                                 }
                                 if (learns)
                                   state.counters["updated"] =
                                       updated / static_cast<double>(state.iterations());
                                 state.counters["components"] = p->model->mixture().components();
                                 state.counters["bytes"] = static_cast<double>(p->model->memory_bytes());
                               });
}

void step(Problem& r, int k) {
  Eigen::Matrix<double, kOutputs, 1> out;
  r.model->predict(r.x[k], out);
  benchmark::DoNotOptimize(out.data());
  r.model->learn(r.x[k], r.tau[k], r.Y, r.theta, r.dtheta);
}

void register_all(Problem* p) {
  if (p->identical) {
    add("ARDL/gmm_step_all_updated", p, step, true);
    return;
  }
  add("ARDL/gmm_step", p, step, true);
  add("ARDL/gmm_predict", p, [](Problem& r, int k) {
    Eigen::Matrix<double, kOutputs, 1> out;
    r.model->predict(r.x[k], out);
    benchmark::DoNotOptimize(out.data());
  }, false);
  add("ARDL/gmm_learn", p, [](Problem& r, int k) {
    r.model->learn(r.x[k], r.tau[k], r.Y, r.theta, r.zero);
    benchmark::ClobberMemory();
  }, true);
  add("ARDL/gmm_transform", p, [](Problem& r, int) {
    const VectorXd& h = r.h0;
    const MatrixXd& G = r.G0;
    for (int j = 0; j < r.mixture->components(); ++j) r.mixture->transform(j, h, G);
    benchmark::ClobberMemory();
  }, false);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  unsigned seed = 20261220;
  for (int k : {10, 50, 200}) g_problems.push_back(std::make_unique<Problem>(k, seed++, false));
  for (int k : {10, 50, 200}) g_problems.push_back(std::make_unique<Problem>(k, seed++, true));
  for (auto& p : g_problems) register_all(p.get());
  benchmark::AddCustomContext("samples", std::to_string(kSamples));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
