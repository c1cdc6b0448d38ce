// What bench_dynamics and bench_regressors share: the protocol constants, the chain files and
// the registration of one benchmark that cycles through a problem's states.
// Build definitions: ARDL_BENCH_CHAIN_DIR, ARDL_BENCH_ARMS (comma-separated arm counts).
#pragma once

#include <string>

#include <benchmark/benchmark.h>

namespace ardl::bench {

constexpr int kStates = 5000;          ///< random states per chain, cycled in the timed loop
constexpr int kArms[] = {ARDL_BENCH_ARMS};

inline std::string chain_file(int arms) {
  return std::string(ARDL_BENCH_CHAIN_DIR) + "/kuka_lwr4_chain" + std::to_string(arms) + ".urdf";
}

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
