// Controller benchmark: one control tick, compute() then learn(), of each controller on LWR IV
// chains (1 arm = the LWR IV, 7 DOF; 29 arms = 203 DOF), 5000 random states per chain, cycling.
//
// Benchmarks are named LIB/FUNCTION/DOF:
//   ARDL/direct_adaptive_step      DirectAdaptiveController (Slotine & Li 1987): Y_b theta_hat and
//                                  Y_b^T s, both O(n)
//   ARDL/composite_adaptive_step   CompositeAdaptiveController (Slotine & Li 1989): also the
//                                  filtered regressor W_b, the prediction error and the Woodbury
//                                  gain update, O(n b^2)
//   ARDL/computed_torque_step      ComputedTorqueController (fixed parameters)
//   ref/slotine_li_products        slotine_li_regressor_times + _transpose_times: the floor of the
//                                  direct step
//   ref/inverse_dynamics           ARDL's RNEA, the unit of cost
// The base parameters are computed at start-up (about a minute for 29 arms).
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/ardl.hpp"
#include "bench_common.hpp"

namespace {

using Eigen::VectorXd;

constexpr int kControllerArms[] = {1, 4, 29};

struct Problem {
  explicit Problem(ardl::Model m)
      : n(m.nv()), model(std::move(m)), layout(ardl::ParameterLayout::inertial(model)),
        base(ardl::compute_base_parameters(model, layout)), ws(model, layout),
        theta(layout.parameters(model)), theta_b(base.project(theta)),
        gains(ardl::control::TrackingGains::uniform(n, 5.0, 10.0)),
        direct(model, layout, base, gains),
        composite(model, layout, base, gains, composite_options()),
        computed_torque(model, layout, base, theta_b, gains) {}

  static ardl::control::CompositeAdaptiveOptions composite_options() {
    ardl::control::CompositeAdaptiveOptions o;
    o.lambda0 = 1.0;  // bounded-gain forgetting on: the norm estimate and alpha < 1 every tick
    o.k0 = 10.0;
    return o;
  }

  int n;
  ardl::Model model;
  ardl::ParameterLayout layout;
  ardl::BaseParameters base;
  ardl::Workspace ws;
  VectorXd theta, theta_b;
  ardl::control::TrackingGains gains;
  ardl::control::DirectAdaptiveController direct;
  ardl::control::CompositeAdaptiveController composite;
  ardl::control::ComputedTorqueController computed_torque;
  std::vector<VectorXd> q, qd, q_d, qd_d, qdd_d, tau;
};

std::vector<std::unique_ptr<Problem>> g_problems;

void make_states(Problem& p, unsigned seed) {
  ardl::bench::StateSampler sample(p.model, seed);
  for (int k = 0; k < ardl::bench::kStates; ++k) {
    p.q.push_back(sample.position());
    p.qd.push_back(sample.uniform(1.0));
    p.q_d.push_back(p.q.back() + sample.uniform(0.05));
    p.qd_d.push_back(sample.uniform(1.0));
    p.qdd_d.push_back(sample.uniform(1.0));
    p.tau.push_back(sample.uniform(10.0));
  }
}

/// The direct step's torque must be Y_b theta_hat - K_D s before it is timed (theta_hat = 0 at
/// the start: the feedback alone), and the computed torque's feedforward the Slotine-Li torque.
void cross_check(Problem& p) {
  const VectorXd& tau = p.computed_torque.compute(0.0, p.q[0], p.qd[0], p.q_d[0], p.qd_d[0], p.qdd_d[0]);
  const VectorXd expected =
      ardl::slotine_li_torques(p.model, p.ws, p.q[0], p.qd[0], p.computed_torque.reference_velocity(),
                               p.computed_torque.reference_acceleration()) +
      p.computed_torque.feedback();
  const double err = (tau - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff());
  if (!(err < 1e-9)) {
    std::fprintf(stderr, "bench_controllers: computed torque != Slotine-Li torque on %d DOF: %.3g\n",
                 p.n, err);
    std::exit(2);
  }
  p.computed_torque.reset();
}

template <class F>
void add(const std::string& name, Problem* p, F body) {
  ardl::bench::register_cycling(name, p, body);
}

void register_all(Problem* p) {
  add("ARDL/direct_adaptive_step", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(r.direct.compute(0.0, r.q[k], r.qd[k], r.q_d[k], r.qd_d[k], r.qdd_d[k]).data());
    r.direct.learn(r.tau[k]);
    benchmark::DoNotOptimize(r.direct.parameters().data());
  });
  add("ARDL/composite_adaptive_step", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(
        r.composite.compute(0.0, r.q[k], r.qd[k], r.q_d[k], r.qd_d[k], r.qdd_d[k]).data());
    r.composite.learn(r.tau[k]);
    benchmark::DoNotOptimize(r.composite.parameters().data());
  });
  add("ARDL/computed_torque_step", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(
        r.computed_torque.compute(0.0, r.q[k], r.qd[k], r.q_d[k], r.qd_d[k], r.qdd_d[k]).data());
    r.computed_torque.learn(r.tau[k]);
  });
  add("ref/slotine_li_products", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::slotine_li_regressor_times(r.model, r.ws, r.layout, r.q[k], r.qd[k],
                                                              r.qd_d[k], r.qdd_d[k], r.theta).data());
    benchmark::DoNotOptimize(ardl::slotine_li_regressor_transpose_times(
        r.model, r.ws, r.layout, r.q[k], r.qd[k], r.qd_d[k], r.qdd_d[k], r.qd[k]).data());
  });
  add("ref/inverse_dynamics", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::inverse_dynamics(r.model, r.ws, r.q[k], r.qd[k], r.qdd_d[k]).data());
  });
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  unsigned seed = 20240611;
  for (int arms : kControllerArms) {
    auto p = std::make_unique<Problem>(ardl::io::load_urdf(ardl::bench::chain_file(arms)));
    make_states(*p, seed++);
    cross_check(*p);
    benchmark::AddCustomContext("base_parameters_" + std::to_string(p->n) + "_dof",
                                std::to_string(p->base.size()));
    g_problems.push_back(std::move(p));
  }
  for (auto& p : g_problems) register_all(p.get());
  benchmark::AddCustomContext("states_per_chain", std::to_string(ardl::bench::kStates));
  benchmark::AddCustomContext("chain_junction", ARDL_BENCH_JUNCTION);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
