// Semi-parametric controller benchmark: one control tick, compute() then learn(), of
// SemiParametricController on the LWR IV (7 DOF, 43 base parameters): composite adaptation plus
// the residual model's prediction, consistency transform and learning step, everything a 1 kHz
// loop pays.
//
// Benchmarks are named ARDL/semi_parametric_step/MODEL/SIZE:
//   rbf_network/K            K basis functions, dense exact RLS (the default)
//   rbf_network_sparse/K     activation threshold 1e-3 (in 21 inputs nearly every basis function
//                            stays active: the variant saves little here)
//   gaussian_mixture/K       at most K components; the consistency transform calls the robot's
//                            regressor correction (analytical RNEA derivatives) once per component
//   ARDL/composite_adaptive_step  the parametric part alone, for reference
// The states follow a smooth sine reference (the mixture fills up to its cap along it first).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/ardl.hpp"
#include "bench_common.hpp"

namespace {

using Eigen::VectorXd;

constexpr int kStates = 20000;  // 20 s at 1 kHz

struct Robot {
  ardl::Model model = ardl::io::load_urdf(ardl::bench::chain_file(1));
  ardl::ParameterLayout layout = ardl::ParameterLayout::inertial(model);
  ardl::BaseParameters base = ardl::compute_base_parameters(model, layout);
  ardl::control::TrackingGains gains = ardl::control::TrackingGains::uniform(model.nv(), 10.0, 1.0);
  std::vector<VectorXd> q, qd, q_d, qd_d, qdd_d, tau;
  VectorXd lower, upper;

  Robot() {
    const int n = model.nv();
    lower = VectorXd::Constant(3 * n, 1e300);
    upper = -lower;
    ardl::Workspace ws(model);
    for (int k = 0; k < kStates; ++k) {
      const double t = 1e-3 * k;
      VectorXd a(n), v(n), acc(n);
      for (int j = 0; j < n; ++j) {
        const double w = 2.0 * M_PI * (0.1 + 0.05 * j), phase = 0.7 * j;
        a[j] = 0.5 * std::sin(w * t + phase);
        v[j] = 0.5 * w * std::cos(w * t + phase);
        acc[j] = -0.5 * w * w * std::sin(w * t + phase);
      }
      q_d.push_back(a), qd_d.push_back(v), qdd_d.push_back(acc);
      q.push_back(a + VectorXd::Constant(n, 1e-3)), qd.push_back(v);
      tau.push_back(ardl::inverse_dynamics(model, ws, a, v, acc) + 0.1 * v);  // viscous friction unmodelled
      VectorXd x(3 * n);
      x << a, v, acc;
      lower = lower.cwiseMin(x), upper = upper.cwiseMax(x);
    }
    const VectorXd margin = 0.5 * (upper - lower);
    lower -= margin, upper += margin;
  }
  ardl::control::CompositeAdaptiveOptions composite() const {
    ardl::control::CompositeAdaptiveOptions o;
    o.lambda0 = 0.1;
    o.k0 = 10.0;
    o.p0 = 0.1;
    return o;
  }
};

const Robot& robot() {
  static const Robot r;
  return r;
}

std::unique_ptr<ardl::control::Controller> rbf_controller(int k, double threshold) {
  const Robot& r = robot();
  ardl::learning::RbfNetworkOptions o;
  o.input_lower = r.lower, o.input_upper = r.upper;
  o.outputs = r.model.nv();
  o.basis_count = k;
  o.activation_threshold = threshold;
  ardl::control::SemiParametricOptions s;
  s.composite = r.composite();
  s.control_input = ardl::control::ResidualInput::Desired;
  return std::make_unique<ardl::control::SemiParametricController>(
      r.model, r.layout, r.base, r.gains, std::make_unique<ardl::learning::SemiParametricRbfNetwork>(o, r.base.size()), s);
}

std::unique_ptr<ardl::control::Controller> gmm_controller(int components) {
  const Robot& r = robot();
  const int n = r.model.nv();
  ardl::learning::IncrementalGaussianMixtureOptions o;
  o.inputs = 3 * n, o.outputs = n;
  o.range.resize(4 * n);
  o.range.head(3 * n) = r.upper - r.lower;
  o.range.tail(n).setConstant(1.0);
  o.max_components = components;
  o.delta = 0.005;         // narrow enough that the reference fills the cap
  o.min_support = 1e-300;  // no pruning: the cap stays full, the cost measured is the cap's
  ardl::control::SemiParametricOptions s;
  s.composite = r.composite();
  s.control_input = ardl::control::ResidualInput::Desired;
  return std::make_unique<ardl::control::SemiParametricController>(
      r.model, r.layout, r.base, r.gains,
      std::make_unique<ardl::learning::SemiParametricGaussianMixture>(
          o, r.base.size(), ardl::control::regressor_correction(r.model, r.layout, r.base)),
      s);
}

void tick(ardl::control::Controller& c, int k) {
  const Robot& r = robot();
  benchmark::DoNotOptimize(c.compute(1e-3 * k, r.q[k], r.qd[k], r.q_d[k], r.qd_d[k], r.qdd_d[k]).data());
  c.learn(r.tau[k]);
  benchmark::DoNotOptimize(c.parameters().data());
}

/// Registers a benchmark of `c` after `warm_up` ticks; the timed ticks continue along the states.
/// The mixture's component count, for the counter of the timed ticks (0 for other models).
int components_of(const ardl::control::Controller& c) {
  const auto* sp = dynamic_cast<const ardl::control::SemiParametricController*>(&c);
  const auto* g = sp ? dynamic_cast<const ardl::learning::SemiParametricGaussianMixture*>(&sp->residual_model()) : nullptr;
  return g ? g->mixture().components() : 0;
}

void add(const std::string& name, std::shared_ptr<ardl::control::Controller> c, int warm_up,
         const std::string& label = {}) {
  benchmark::RegisterBenchmark(name.c_str(), [c, warm_up, label](benchmark::State& state) {
    c->reset();
    int k = 0;
    for (; k < warm_up; ++k) tick(*c, k);
    double components = 0.0;
    for (auto _ : state) {
      tick(*c, k);
      components += components_of(*c);
      if (++k == kStates) k = warm_up;  // a jump back in time: rare, part of the average
    }
    if (components > 0.0) state.counters["mean_components"] = components / static_cast<double>(state.iterations());
    const auto* sp = dynamic_cast<const ardl::control::SemiParametricController*>(c.get());
    if (sp) state.counters["memory_MB"] = static_cast<double>(sp->residual_model().memory_bytes()) / 1e6;
    if (!label.empty()) state.SetLabel(label);
  })->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const Robot& r = robot();
  add("ARDL/composite_adaptive_step/7",
      std::make_shared<ardl::control::CompositeAdaptiveController>(r.model, r.layout, r.base, r.gains, r.composite()), 100);
  for (int k : {256, 512, 1024, 2048}) {
    add("ARDL/semi_parametric_step/rbf_network/" + std::to_string(k), rbf_controller(k, 0.0), 100);
    add("ARDL/semi_parametric_step/rbf_network_sparse/" + std::to_string(k), rbf_controller(k, 1e-3), 100);
  }
  for (int components : {10, 50, 200}) {
    std::shared_ptr<ardl::control::Controller> c = gmm_controller(components);
    // Warm up until the mixture holds its cap (or the states run out).
    int warm_up = 0;
    const auto* sp = static_cast<const ardl::control::SemiParametricController*>(c.get());
    const auto& mixture = static_cast<const ardl::learning::SemiParametricGaussianMixture&>(sp->residual_model()).mixture();
    while (warm_up < kStates / 2 && mixture.components() < components) tick(*c, warm_up++);
    add("ARDL/semi_parametric_step/gaussian_mixture/" + std::to_string(components), c, warm_up,
        std::to_string(mixture.components()) + " components after " + std::to_string(warm_up) + " ticks");
  }
  benchmark::AddCustomContext("base_parameters", std::to_string(r.base.size()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
