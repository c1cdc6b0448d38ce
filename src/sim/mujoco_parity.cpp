#include "ardl/sim/mujoco_parity.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "../model/check_inputs.hpp"
#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/sim/simulation.hpp"

namespace ardl::sim {

MujocoParity compare_with_mujoco(const Model& model, const std::string& mujoco_file, int samples,
                                 unsigned seed) {
  // The comparison is entry by entry, which needs the same velocity coordinates on both sides.
  if (model.has_multi_dof_joints())
    ardl::detail::throw_multi_dof_unsupported("compare_with_mujoco", model);
  if (samples < 1)
    throw InvalidArgumentError("compare_with_mujoco(): samples is " + std::to_string(samples) +
                               ", expected at least 1");
  SimulationOptions options;
  options.timestep = 1e-3;  // any file's timestep: only mj_forward runs
  options.control_rate_hz = 1e3;
  Simulation simulation(model, mujoco_file, options);
  mjModel* m = simulation.mujoco_model();
  mjData* d = simulation.mujoco_data();
  const std::vector<int>& dof = simulation.mujoco_dofs();
  const int n = model.nv();

  MujocoParity r;
  r.samples = samples;
  r.armature.resize(n);
  for (int i = 0; i < n; ++i) r.armature[i] = m->dof_armature[dof[i]];
  Workspace ws(model);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lower = model.lower_position_limits(), upper = model.upper_position_limits();
  std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * m->nv);
  Eigen::VectorXd q(n), qd(n);
  double M_error = 0.0, M_scale = 0.0, bias_error = 0.0, bias_scale = 0.0;
  for (int k = 0; k < samples; ++k) {
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(lower[i]) ? lower[i] : -M_PI;
      const double hi = std::isfinite(upper[i]) ? upper[i] : M_PI;
      q[i] = lo + (hi - lo) * unit(rng);
      qd[i] = 2.0 * unit(rng) - 1.0;
    }
    simulation.reset(q, qd);  // sets qpos, qvel and runs mj_forward
    mj_fullM(m, full.data(), d->qM);
    const Eigen::MatrixXd& M = mass_matrix(model, ws, q);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double mujoco = full[static_cast<std::size_t>(dof[i]) * m->nv + dof[j]];
        const double ardl = M(i, j) + (i == j ? r.armature[i] : 0.0);
        M_error = std::max(M_error, std::abs(ardl - mujoco));
        M_scale = std::max(M_scale, std::abs(mujoco));
      }
    const Eigen::VectorXd& bias = inverse_dynamics(model, ws, q, qd, Eigen::VectorXd::Zero(n));
    for (int i = 0; i < n; ++i) {
      const double mujoco = d->qfrc_bias[dof[i]];
      bias_error = std::max(bias_error, std::abs(bias[i] - mujoco));
      bias_scale = std::max(bias_scale, std::abs(mujoco));
    }
  }
  r.mass_matrix_error = M_scale > 0.0 ? M_error / M_scale : M_error;
  r.bias_error = bias_scale > 0.0 ? bias_error / bias_scale : bias_error;
  return r;
}

}  // namespace ardl::sim
