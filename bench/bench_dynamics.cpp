// Dynamics benchmark: ARDL against KDL (Debian's Orocos KDL 1.5) and, when the Pinocchio peer is
// built (pinocchio_peer.cmake), Pinocchio 3.7 on chains of KUKA LWR IV arms.
//
// Protocol: for each chain, 5000 random states are generated once (q uniform within the joint
// limits, or [-pi, pi] where a joint has none; qd, qdd and the forward-dynamics tau uniform in
// [-1, 1]; fixed seed) and the timed loop cycles through them, one state per call. The time per
// iteration is the time per call.
//
// Benchmarks are named LIB/FUNCTION/DOF:
//   ARDL          the public API with its default argument checks (sizes, finiteness)
//   ARDL-nocheck  the same with ws.set_check_finite(false) (sizes are still checked)
//   ARDL-reference  the previous implementation of the derivatives
//                 (detail::rnea_derivatives_reference, 6 x 6 composites, no checks), of the
//                 mass matrix (detail::mass_matrix_reference, body-frame composites, no checks)
//                 and of inverse dynamics (detail::inverse_dynamics_reference, Eigen spatial
//                 types, no checks)
//   KDL           ChainIdSolver_RNE::CartToJnt (inverse_dynamics), ChainDynParam::JntToMass
//                 (mass_matrix), ::JntToCoriolis (coriolis_times_velocity), ::JntToGravity
//                 (gravity_torques); the KDL states are preloaded as KDL::JntArray, so no copies
//                 are timed.
//   Pinocchio     rnea (inverse_dynamics), crba with the default Convention::LOCAL
//                 (mass_matrix), computeCoriolisMatrix (coriolis_matrix),
//                 computeGeneralizedGravity (gravity_torques), aba with Convention::LOCAL
//                 (forward_dynamics), computeRNEADerivatives (inverse_dynamics_derivatives:
//                 d tau / dq and d tau / dqd; Pinocchio also fills M), on the model Pinocchio's URDF parser reads from the same
//                 file; states preloaded as Eigen::VectorXd inside the module (only with
//                 ARDL_BENCH_PINOCCHIO).
//   Pinocchio-world  crba and aba with Convention::WORLD.
// Build definitions: ARDL_BENCH_CHAIN_DIR (where kuka_lwr4_chainN.urdf lie), ARDL_BENCH_ARMS
// (comma-separated arm counts) and ARDL_BENCH_JUNCTION (a string naming the generator options).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/algorithms/dynamics_derivatives.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "ardl/regressors/regressor_derivatives.hpp"
#include "../src/algorithms/dynamics_derivatives_reference.hpp"
#include "../src/algorithms/inverse_dynamics_reference.hpp"
#include "../src/algorithms/mass_matrix_base_frame.hpp"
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

using ardl::bench::chain_file;
using ardl::bench::kArms;
using ardl::bench::kStates;

struct Problem {
  explicit Problem(int arms_, ardl::Model m)
      : arms(arms_), n(m.nv()), model(std::move(m)), ws(model), ws_nocheck(model),
        layout(ardl::ParameterLayout::inertial(model)), kdl(ardl::bench::make_kdl_peer(model))
#ifdef ARDL_BENCH_PINOCCHIO
        , pin(chain_file(arms_), model.gravity().data())
#endif
  {
    ws_nocheck.set_check_finite(false);
  }
  int arms;
  int n;
  ardl::Model model;
  ardl::Workspace ws, ws_nocheck;
  ardl::ParameterLayout layout;  // inertial: regressor_times_derivatives of the model's theta
  ardl::bench::KdlPeer kdl;
#ifdef ARDL_BENCH_PINOCCHIO
  ardl::bench::PinocchioPeer pin;  // reads the same URDF file with Pinocchio's parser
#endif
  std::vector<VectorXd> q, qd, qdd, tau;
  MatrixXd dtau_dq = MatrixXd(n, n), dtau_dqd = MatrixXd(n, n);  // inverse_dynamics_derivatives
  MatrixXd dtau_dqdd = MatrixXd(n, n);                             // regressor_times_derivatives
  VectorXd tau_out = VectorXd(n);                                  // ARDL-reference inverse_dynamics
};

std::vector<std::unique_ptr<Problem>> g_problems;

void make_states(Problem& p, unsigned seed) {
  const int n = p.n;
  VectorXd lo = p.model.lower_position_limits(), hi = p.model.upper_position_limits();
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i])) {
      lo[i] = -M_PI;
      hi[i] = M_PI;
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), u11(-1.0, 1.0);
  std::vector<double> fq(static_cast<std::size_t>(kStates) * n), fqd(fq.size()), fqdd(fq.size()),
      ftau(fq.size());
  for (int k = 0; k < kStates; ++k) {
    VectorXd q(n), qd(n), qdd(n), tau(n);
    for (int i = 0; i < n; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * u01(rng);
    for (int i = 0; i < n; ++i) qd[i] = u11(rng);
    for (int i = 0; i < n; ++i) qdd[i] = u11(rng);
    for (int i = 0; i < n; ++i) tau[i] = u11(rng);
    for (int i = 0; i < n; ++i) {
      const std::size_t o = static_cast<std::size_t>(k) * n + i;
      fq[o] = q[i];
      fqd[o] = qd[i];
      fqdd[o] = qdd[i];
      ftau[o] = tau[i];
    }
    p.q.push_back(std::move(q));
    p.qd.push_back(std::move(qd));
    p.qdd.push_back(std::move(qdd));
    p.tau.push_back(std::move(tau));
  }
  p.kdl.load_states(kStates, fq.data(), fqd.data(), fqdd.data());
#ifdef ARDL_BENCH_PINOCCHIO
  p.pin.load_states(kStates, fq.data(), fqd.data(), fqdd.data(), ftau.data());
#endif
}

double rel_err(const Eigen::Ref<const MatrixXd>& a, const Eigen::Ref<const MatrixXd>& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

/// Both libraries must compute the same thing before we time them.
void cross_check(Problem& p) {
  const int n = p.n;
  for (int k : {0, kStates / 2, kStates - 1}) {
    double worst = 0.0;
    p.kdl.inverse_dynamics_state(k);
    worst = std::max(worst, rel_err(ardl::inverse_dynamics(p.model, p.ws, p.q[k], p.qd[k], p.qdd[k]),
                                    Eigen::Map<const VectorXd>(p.kdl.result(), n)));
    p.kdl.mass_matrix_state(k);
    worst = std::max(worst, rel_err(ardl::mass_matrix(p.model, p.ws, p.q[k]),
                                    Eigen::Map<const MatrixXd>(p.kdl.mass_result(), n, n)));
    p.kdl.coriolis_state(k);
    const Eigen::Map<const VectorXd> c_kdl(p.kdl.result(), n);
    worst = std::max(worst, rel_err(ardl::coriolis_times_velocity(p.model, p.ws, p.q[k], p.qd[k]), c_kdl));
    worst = std::max(worst, rel_err(ardl::coriolis_matrix(p.model, p.ws, p.q[k], p.qd[k]) * p.qd[k], c_kdl));
    p.kdl.gravity_state(k);
    worst = std::max(worst, rel_err(ardl::gravity_torques(p.model, p.ws, p.q[k]),
                                    Eigen::Map<const VectorXd>(p.kdl.result(), n)));
    if (!(worst < 1e-9)) {
      std::fprintf(stderr, "bench_dynamics: ARDL and KDL disagree on %d DOF (state %d): %.3g\n", n,
                   k, worst);
      std::exit(2);
    }
  }
#ifdef ARDL_BENCH_PINOCCHIO
  ardl::bench::check_against_pinocchio("bench_dynamics", p.model, p.pin,
                                       {0, kStates / 2, kStates - 1}, p.q, p.qd, p.qdd, p.tau);
#endif
}

template <class F>
void register_one(const std::string& lib, const std::string& fn, Problem* p, F body) {
  ardl::bench::register_cycling(lib + "/" + fn, p, body);
}

void register_ardl(const std::string& lib, Problem* p, bool check) {
  auto ws = [check](Problem& pr) -> ardl::Workspace& { return check ? pr.ws : pr.ws_nocheck; };
  register_one(lib, "inverse_dynamics", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(
        ardl::inverse_dynamics(pr.model, ws(pr), pr.q[k], pr.qd[k], pr.qdd[k]).data());
  });
  register_one(lib, "mass_matrix", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(ardl::mass_matrix(pr.model, ws(pr), pr.q[k]).data());
  });
  register_one(lib, "coriolis_matrix", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(ardl::coriolis_matrix(pr.model, ws(pr), pr.q[k], pr.qd[k]).data());
  });
  register_one(lib, "coriolis_times_velocity", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(
        ardl::coriolis_times_velocity(pr.model, ws(pr), pr.q[k], pr.qd[k]).data());
  });
  register_one(lib, "gravity_torques", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(ardl::gravity_torques(pr.model, ws(pr), pr.q[k]).data());
  });
  register_one(lib, "forward_dynamics", p, [ws](Problem& pr, int k) {
    benchmark::DoNotOptimize(
        ardl::forward_dynamics(pr.model, ws(pr), pr.q[k], pr.qd[k], pr.tau[k]).data());
  });
  register_one(lib, "inverse_dynamics_derivatives", p, [ws](Problem& pr, int k) {
    ardl::inverse_dynamics_derivatives(pr.model, ws(pr), pr.q[k], pr.qd[k], pr.qdd[k], pr.dtau_dq,
                                       pr.dtau_dqd);
    benchmark::DoNotOptimize(pr.dtau_dq.data());
    benchmark::DoNotOptimize(pr.dtau_dqd.data());
  });
  register_one(lib, "regressor_times_derivatives", p, [ws](Problem& pr, int k) {
    ardl::regressor_times_derivatives(pr.model, ws(pr), pr.layout, pr.q[k], pr.qd[k], pr.qdd[k],
                                      pr.model.parameters(), pr.dtau_dq, pr.dtau_dqd, pr.dtau_dqdd);
    benchmark::DoNotOptimize(pr.dtau_dq.data());
    benchmark::DoNotOptimize(pr.dtau_dqd.data());
    benchmark::DoNotOptimize(pr.dtau_dqdd.data());
  });
}

/// The reference implementations of the derivatives (6 x 6 composites of P), of the mass
/// matrix (body-frame composites) and of inverse dynamics (Eigen spatial types), what the library
/// ran before the fast passes, no argument checks: the before figures in the same run.
void register_reference(Problem* p) {
  register_one("ARDL-reference", "inverse_dynamics", p, [](Problem& pr, int k) {
    Eigen::Ref<VectorXd> tau(pr.tau_out);
    ardl::detail::inverse_dynamics_reference(pr.model, pr.ws.scratch(), pr.q[k], pr.qd[k],
                                             pr.qdd[k].data(), pr.model.parameters().data(), true,
                                             tau);
    benchmark::DoNotOptimize(pr.tau_out.data());
  });
  register_one("ARDL-reference", "mass_matrix", p, [](Problem& pr, int k) {
    ardl::detail::mass_matrix_reference(pr.model, pr.ws.scratch(), pr.q[k], pr.model.parameters(),
                                        pr.dtau_dqdd);
    benchmark::DoNotOptimize(pr.dtau_dqdd.data());
  });
  register_one("ARDL-reference", "inverse_dynamics_derivatives", p, [](Problem& pr, int k) {
    ardl::detail::rnea_derivatives_reference(pr.model, pr.ws.scratch(), pr.q[k], pr.qd[k],
                                             pr.qdd[k], pr.model.parameters().data(), pr.dtau_dq,
                                             pr.dtau_dqd, nullptr);
    benchmark::DoNotOptimize(pr.dtau_dq.data());
    benchmark::DoNotOptimize(pr.dtau_dqd.data());
  });
  register_one("ARDL-reference", "regressor_times_derivatives", p, [](Problem& pr, int k) {
    Eigen::Ref<MatrixXd> M(pr.dtau_dqdd);
    ardl::detail::rnea_derivatives_reference(pr.model, pr.ws.scratch(), pr.q[k], pr.qd[k],
                                             pr.qdd[k], pr.model.parameters().data(), pr.dtau_dq,
                                             pr.dtau_dqd, &M);
    benchmark::DoNotOptimize(pr.dtau_dq.data());
    benchmark::DoNotOptimize(pr.dtau_dqd.data());
    benchmark::DoNotOptimize(pr.dtau_dqdd.data());
  });
}

void register_kdl(Problem* p) {
  register_one("KDL", "inverse_dynamics", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.kdl.inverse_dynamics_state(k));
    benchmark::DoNotOptimize(pr.kdl.result());
  });
  register_one("KDL", "mass_matrix", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.kdl.mass_matrix_state(k));
    benchmark::DoNotOptimize(pr.kdl.mass_result());
  });
  register_one("KDL", "coriolis_times_velocity", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.kdl.coriolis_state(k));
    benchmark::DoNotOptimize(pr.kdl.result());
  });
  register_one("KDL", "gravity_torques", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.kdl.gravity_state(k));
    benchmark::DoNotOptimize(pr.kdl.result());
  });
}

#ifdef ARDL_BENCH_PINOCCHIO
void register_pinocchio(Problem* p) {
  using C = ardl::bench::PinocchioPeer::Convention;
  register_one("Pinocchio", "inverse_dynamics", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.rnea(k));
  });
  register_one("Pinocchio", "mass_matrix", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.crba(k, C::Local));
  });
  register_one("Pinocchio", "coriolis_matrix", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.coriolis_matrix(k));
  });
  register_one("Pinocchio", "gravity_torques", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.gravity(k));
  });
  register_one("Pinocchio", "forward_dynamics", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.aba(k, C::Local));
  });
  register_one("Pinocchio", "inverse_dynamics_derivatives", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.rnea_derivatives(k));
  });
  register_one("Pinocchio-world", "mass_matrix", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.crba(k, C::World));
  });
  register_one("Pinocchio-world", "forward_dynamics", p, [](Problem& pr, int k) {
    benchmark::DoNotOptimize(pr.pin.aba(k, C::World));
  });
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  unsigned seed = 20240601;
  for (int arms : kArms) {
    auto p = std::make_unique<Problem>(arms, ardl::io::load_urdf(chain_file(arms)));
    make_states(*p, seed++);
    cross_check(*p);
    g_problems.push_back(std::move(p));
  }
  benchmark::AddCustomContext("states_per_chain", std::to_string(kStates));
  std::string arms_list;
  for (int arms : kArms) arms_list += (arms_list.empty() ? "" : ",") + std::to_string(arms);
  benchmark::AddCustomContext("chain_arms", arms_list);
  benchmark::AddCustomContext("chain_junction", ARDL_BENCH_JUNCTION);
#ifdef ARDL_BENCH_PINOCCHIO
  benchmark::AddCustomContext("pinocchio", ardl::bench::PinocchioPeer::version() + " (" +
                                               ardl::bench::PinocchioPeer::compiler() + ")");
#endif
  for (auto& p : g_problems) {
    register_ardl("ARDL", p.get(), true);
    register_ardl("ARDL-nocheck", p.get(), false);
    register_reference(p.get());
    register_kdl(p.get());
#ifdef ARDL_BENCH_PINOCCHIO
    register_pinocchio(p.get());
#endif
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
