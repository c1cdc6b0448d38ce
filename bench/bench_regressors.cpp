// Regressor benchmark (the paper's figure 1): 5000 random states per LWR IV chain of 1 to 29 arms
// (7 to 203 DOF), one state per call, cycling.
//
// Benchmarks are named LIB/FUNCTION/DOF:
//   ARDL/inverse_dynamics_regressor     Y(q, qd, qdd) into ws.Y() (structural zeros kept from
//                                       construction: only the subtree blocks are written)
//   ARDL/inverse_dynamics_regressor_into Y(q, qd, qdd) into a caller's matrix, every entry written
//   ARDL/slotine_li_regressor           Y(q, qd, qd_r, qdd_r)
//   ARDL/regressor_times                Y theta without forming Y (O(n))
//   ARDL/regressor_transpose_times      Y^T s without forming Y (O(n))
//   ARDL/slotine_li_transpose_times     Y_SL^T s without forming Y (O(n))
//   ARDL/filtered_regressor_update      one step of the filtered regressor W_k
//   ARDL/base_reduction                 Y_b = Y E_b (column selection into a buffer)
//   ref/inverse_dynamics                ARDL's RNEA, the unit of cost
//   ref/naive_regressor                 Y from 10 nb RNEA calls with unit parameter vectors
//   ref/zero_matrix                     setZero() of an nv x 10 nb matrix: the memory bound
//   KDL/inverse_dynamics                ChainIdSolver_RNE (the peer of bench_dynamics)
//   Pinocchio/inverse_dynamics_regressor  computeJointTorqueRegressor (nv x 10 nb, the same
//                                       columns as ARDL's inertial layout), on the model
//                                       Pinocchio's URDF parser reads from the same file
//   Pinocchio/inverse_dynamics          rnea, the same states (the Pinocchio rows exist only
//                                       when the Pinocchio peer is built: ARDL_BENCH_PINOCCHIO)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/ardl.hpp"
#include "bench_common.hpp"
#include "kdl_peer.hpp"
#include "kdl_specs.hpp"
#ifdef ARDL_BENCH_PINOCCHIO
#include "pinocchio_check.hpp"
#include "pinocchio_peer.hpp"
#endif

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using ardl::bench::kArms;
using ardl::bench::kStates;

struct Problem {
  Problem(int arms, ardl::Model m)
      : n(m.nv()), model(std::move(m)), layout(ardl::ParameterLayout::inertial(model)),
        ws(model, layout), base(ardl::compute_base_parameters(model, layout)),
        filter(model, layout, 5.0, 1e-3), kdl(ardl::bench::make_kdl_peer(model)),
#ifdef ARDL_BENCH_PINOCCHIO
        pin(ardl::bench::chain_file(arms), model.gravity().data()),
#endif
        Yb(n, base.size()), Z(n, layout.size()), theta(layout.parameters(model)) {
    (void)arms;
  }
  int n;
  ardl::Model model;
  ardl::ParameterLayout layout;
  ardl::Workspace ws;
  ardl::BaseParameters base;
  ardl::FilteredRegressor filter;
  ardl::bench::KdlPeer kdl;
#ifdef ARDL_BENCH_PINOCCHIO
  ardl::bench::PinocchioPeer pin;  // reads the same URDF file with Pinocchio's parser
#endif
  MatrixXd Yb, Z;
  VectorXd theta;
  std::vector<VectorXd> q, qd, qdd, qd_r, qdd_r, s;
};

std::vector<std::unique_ptr<Problem>> g_problems;

void make_states(Problem& p, unsigned seed) {
  const int n = p.n;
  ardl::bench::StateSampler sample(p.model, seed);
  std::vector<double> fq, fqd, fqdd, fs;
  for (int k = 0; k < kStates; ++k) {
    p.q.push_back(sample.position());
    p.qd.push_back(sample.uniform());
    p.qdd.push_back(sample.uniform());
    p.qd_r.push_back(sample.uniform());
    p.qdd_r.push_back(sample.uniform());
    p.s.push_back(sample.uniform());
    fq.insert(fq.end(), p.q.back().data(), p.q.back().data() + n);
    fqd.insert(fqd.end(), p.qd.back().data(), p.qd.back().data() + n);
    fqdd.insert(fqdd.end(), p.qdd.back().data(), p.qdd.back().data() + n);
    fs.insert(fs.end(), p.s.back().data(), p.s.back().data() + n);
  }
  p.kdl.load_states(kStates, fq.data(), fqd.data(), fqdd.data());
#ifdef ARDL_BENCH_PINOCCHIO
  // s doubles as the torque of the start-up check of forward dynamics.
  p.pin.load_states(kStates, fq.data(), fqd.data(), fqdd.data(), fs.data());
#endif
}

/// The regressor must reproduce inverse dynamics before it is timed.
void cross_check(Problem& p) {
  for (int k : {0, kStates - 1}) {
    const VectorXd tau = ardl::inverse_dynamics(p.model, p.ws, p.q[k], p.qd[k], p.qdd[k]);
    const MatrixXd& Y = ardl::inverse_dynamics_regressor(p.model, p.ws, p.layout, p.q[k], p.qd[k], p.qdd[k]);
    const double err = (Y * p.theta - tau).cwiseAbs().maxCoeff() / std::max(1.0, tau.cwiseAbs().maxCoeff());
    if (!(err < 1e-10)) {
      std::fprintf(stderr, "bench_regressors: Y theta != RNEA on %d DOF: %.3g\n", p.n, err);
      std::exit(2);
    }
  }
#ifdef ARDL_BENCH_PINOCCHIO
  ardl::bench::check_against_pinocchio("bench_regressors", p.model, p.pin, {0, kStates - 1}, p.q,
                                       p.qd, p.qdd, p.s);
#endif
}

template <class F>
void add(const std::string& name, Problem* p, F body) {
  ardl::bench::register_cycling(name, p, body);
}

void register_all(Problem* p) {
  add("ARDL/inverse_dynamics_regressor", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(
        ardl::inverse_dynamics_regressor(r.model, r.ws, r.layout, r.q[k], r.qd[k], r.qdd[k]).data());
  });
  add("ARDL/inverse_dynamics_regressor_into", p, [](Problem& r, int k) {
    ardl::inverse_dynamics_regressor_into(r.model, r.ws, r.layout, r.q[k], r.qd[k], r.qdd[k], r.Z);
    benchmark::DoNotOptimize(r.Z.data());
  });
  add("ARDL/slotine_li_regressor", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::slotine_li_regressor(r.model, r.ws, r.layout, r.q[k], r.qd[k],
                                                        r.qd_r[k], r.qdd_r[k]).data());
  });
  add("ARDL/regressor_times", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::inverse_dynamics_regressor_times(r.model, r.ws, r.layout, r.q[k],
                                                                    r.qd[k], r.qdd[k], r.theta).data());
  });
  add("ARDL/regressor_transpose_times", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::inverse_dynamics_regressor_transpose_times(
        r.model, r.ws, r.layout, r.q[k], r.qd[k], r.qdd[k], r.s[k]).data());
  });
  add("ARDL/slotine_li_transpose_times", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::slotine_li_regressor_transpose_times(
        r.model, r.ws, r.layout, r.q[k], r.qd[k], r.qd_r[k], r.qdd_r[k], r.s[k]).data());
  });
  add("ARDL/filtered_regressor_update", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(r.filter.update(r.q[k], r.qd[k]).data());
  });
  add("ARDL/base_reduction", p, [](Problem& r, int) {
    r.base.reduce_into(r.ws.Y(), r.Yb);
    benchmark::DoNotOptimize(r.Yb.data());
  });
  add("ref/inverse_dynamics", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(ardl::inverse_dynamics(r.model, r.ws, r.q[k], r.qd[k], r.qdd[k]).data());
  });
  add("ref/naive_regressor", p, [](Problem& r, int k) {
    // Column c of Y is RNEA with the c-th unit parameter vector.
    for (int c = 0; c < r.layout.size(); ++c) {
      r.theta.setZero();
      r.theta[c] = 1.0;
      ardl::inverse_dynamics_into(r.model, r.ws, r.q[k], r.qd[k], r.qdd[k], r.theta, r.Z.col(c));
    }
    benchmark::DoNotOptimize(r.Z.data());
    r.theta = r.layout.parameters(r.model);
  });
  add("ref/zero_matrix", p, [](Problem& r, int) {
    r.Z.setZero();
    benchmark::DoNotOptimize(r.Z.data());
    benchmark::ClobberMemory();
  });
  add("KDL/inverse_dynamics", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(r.kdl.inverse_dynamics_state(k));
    benchmark::DoNotOptimize(r.kdl.result());
  });
#ifdef ARDL_BENCH_PINOCCHIO
  add("Pinocchio/inverse_dynamics_regressor", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(r.pin.regressor(k));
  });
  add("Pinocchio/inverse_dynamics", p, [](Problem& r, int k) {
    benchmark::DoNotOptimize(r.pin.rnea(k));
  });
#endif
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  unsigned seed = 20240607;
  for (int arms : kArms) {
    auto p = std::make_unique<Problem>(arms, ardl::io::load_urdf(ardl::bench::chain_file(arms)));
    make_states(*p, seed++);
    cross_check(*p);
    p->filter.update(p->q[0], p->qd[0]);
    g_problems.push_back(std::move(p));
  }
  for (auto& p : g_problems) register_all(p.get());
  benchmark::AddCustomContext("states_per_chain", std::to_string(kStates));
  benchmark::AddCustomContext("chain_junction", ARDL_BENCH_JUNCTION);
#ifdef ARDL_BENCH_PINOCCHIO
  benchmark::AddCustomContext("pinocchio", ardl::bench::PinocchioPeer::version() + " (" +
                                               ardl::bench::PinocchioPeer::compiler() + ")");
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
