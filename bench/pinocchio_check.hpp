// The start-up check of the Pinocchio peer, shared by bench_dynamics and bench_regressors: both
// libraries must describe the same robot and compute the same things before they are timed.
// Header-only; needs the build definition ARDL_BENCH_PINOCCHIO (set by linking
// ardl_pinocchio_peer).
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/ardl.hpp"  // the umbrella header: dynamics, Workspace, regressors, Model
#include "pinocchio_peer.hpp"

namespace ardl::bench {

constexpr double kPinocchioTolerance = 1e-9;  ///< relative, max |a - b| / max |b|

/// Checks, and exits with status 2 naming the first difference otherwise:
///  * the same joints in the same order, nq = nv, and the same inertial parameters (Pinocchio's
///    model.inertias[i].toDynamicParameters() against Model::parameters(), both
///    [m, mc, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] about the body frame origin);
///  * at each state k in `states` (the peer holds the same states, loaded with load_states):
///    rnea = inverse_dynamics, the upper triangle of crba (LOCAL and WORLD) = mass_matrix's,
///    computeCoriolisMatrix = coriolis_matrix, computeGeneralizedGravity = gravity_torques,
///    aba (LOCAL and WORLD) = forward_dynamics with tau[k], and computeJointTorqueRegressor =
///    inverse_dynamics_regressor with ParameterLayout::inertial (same column order), and
///    computeRNEADerivatives = inverse_dynamics_derivatives (d tau / d q and d tau / d qd),
/// all to kPinocchioTolerance relative. Prints the worst difference per function on stderr.
inline void check_against_pinocchio(const char* program, const Model& model, PinocchioPeer& pin,
                                    const std::vector<int>& states,
                                    const std::vector<Eigen::VectorXd>& q,
                                    const std::vector<Eigen::VectorXd>& qd,
                                    const std::vector<Eigen::VectorXd>& qdd,
                                    const std::vector<Eigen::VectorXd>& tau) {
  using Eigen::Map;
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  const int n = model.nv();
  auto fail = [&](const std::string& what) {
    std::fprintf(stderr, "%s: Pinocchio and ARDL differ on the %d-DOF chain: %s\n", program, n,
                 what.c_str());
    std::exit(2);
  };
  if (pin.nq() != n || pin.nv() != n || pin.num_bodies() != model.num_bodies())
    fail("nq " + std::to_string(pin.nq()) + ", nv " + std::to_string(pin.nv()) + ", bodies " +
         std::to_string(pin.num_bodies()) + " against nv " + std::to_string(n) + ", bodies " +
         std::to_string(model.num_bodies()));
  if (pin.joint_names() != model.joint_names()) fail("joint names or their order");
  auto rel = [](const Eigen::Ref<const MatrixXd>& a, const Eigen::Ref<const MatrixXd>& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  };
  const std::vector<double> theta_pin = pin.parameters();
  const double e_theta =
      rel(Map<const VectorXd>(theta_pin.data(), static_cast<Eigen::Index>(theta_pin.size())),
          model.parameters());

  const ParameterLayout layout = ParameterLayout::inertial(model);
  Workspace ws(model), wsy(model, layout);
  struct Worst {
    const char* name;
    double err;
  };
  std::vector<Worst> worst = {{"rnea", 0},          {"crba LOCAL", 0}, {"crba WORLD", 0},
                              {"coriolis", 0},      {"gravity", 0},    {"aba LOCAL", 0},
                              {"aba WORLD", 0},     {"regressor", 0},  {"rnea dq", 0},
                              {"rnea dqd", 0}};
  auto upd = [](double& w, double e) { w = std::max(w, e); };
  using C = PinocchioPeer::Convention;
  for (int k : states) {
    upd(worst[0].err, rel(Map<const VectorXd>(pin.rnea(k), n),
                          inverse_dynamics(model, ws, q[k], qd[k], qdd[k])));
    const MatrixXd M = mass_matrix(model, ws, q[k]);
    for (int c = 0; c < 2; ++c) {
      const MatrixXd Mp = Map<const MatrixXd>(pin.crba(k, c ? C::World : C::Local), n, n);
      upd(worst[1 + c].err, rel(Mp.triangularView<Eigen::Upper>().toDenseMatrix(),
                                M.triangularView<Eigen::Upper>().toDenseMatrix()));
    }
    upd(worst[3].err, rel(Map<const MatrixXd>(pin.coriolis_matrix(k), n, n),
                          coriolis_matrix(model, ws, q[k], qd[k])));
    upd(worst[4].err,
        rel(Map<const VectorXd>(pin.gravity(k), n), gravity_torques(model, ws, q[k])));
    const VectorXd qdd_fd = forward_dynamics(model, ws, q[k], qd[k], tau[k]);
    upd(worst[5].err, rel(Map<const VectorXd>(pin.aba(k, C::Local), n), qdd_fd));
    upd(worst[6].err, rel(Map<const VectorXd>(pin.aba(k, C::World), n), qdd_fd));
    upd(worst[7].err,
        rel(Map<const MatrixXd>(pin.regressor(k), n, layout.size()),
            inverse_dynamics_regressor(model, wsy, layout, q[k], qd[k], qdd[k])));
    MatrixXd dq(n, n), dqd(n, n);
    inverse_dynamics_derivatives(model, ws, q[k], qd[k], qdd[k], dq, dqd);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    upd(worst[8].err, rel(Map<const RowMajor>(pin.rnea_derivatives(k), n, n), dq));
    upd(worst[9].err, rel(Map<const RowMajor>(pin.rnea_derivatives_dv(), n, n), dqd));

  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "parameters %.1e", e_theta);
  std::string line = buf;
  for (const Worst& w : worst) {
    std::snprintf(buf, sizeof buf, ", %s %.1e", w.name, w.err);
    line += buf;
  }
  std::fprintf(stderr,
               "%s: Pinocchio %s vs ARDL, %d DOF, %zu states, worst relative difference: %s\n",
               program, PinocchioPeer::version().c_str(), n, states.size(), line.c_str());
  if (!(e_theta < kPinocchioTolerance)) fail("inertial parameters: " + line);
  for (const Worst& w : worst)
    if (!(w.err < kPinocchioTolerance)) fail(std::string(w.name) + ": " + line);
}

}  // namespace ardl::bench
