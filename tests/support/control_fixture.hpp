// The LWR IV set-up the controller tests share: model, base parameters, reference and gains.
#pragma once

#include "support/closed_loop.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {

/// Lambda = 5 / s and K_D_j = min(30, 0.25 min_t M_jj(q_d(t)) / dt): the LWR's wrist
/// (M_77 = 7e-5 kg m^2, no rotor inertia in the model) needs a small damping gain for the 1 kHz
/// loop to be stable (semi-implicit Euler on M sdot = -K_D s needs K_D dt / M < 2).
inline control::TrackingGains stable_tracking_gains(const Model& m, const SineReference& reference,
                                                    double dt = 1e-3) {
  Workspace ws(m);
  Eigen::VectorXd q, qd, qdd, lowest = Eigen::VectorXd::Constant(m.nv(), 1e9);
  for (int k = 0; k < 200; ++k) {
    reference.at(0.1 * k, q, qd, qdd);
    lowest = lowest.cwiseMin(mass_matrix(m, ws, q).diagonal());
  }
  control::TrackingGains g = control::TrackingGains::uniform(m.nv(), 5.0, 30.0);
  g.kd = g.kd.cwiseMin(0.25 * lowest / dt);
  return g;
}

struct LwrControlSetup {
  Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  ParameterLayout layout = ParameterLayout::inertial(model);
  BaseParameters base = compute_base_parameters(model, layout);
  Eigen::VectorXd theta_b = base.project(layout.parameters(model));
  SineReference reference = make_exciting_reference(model, 7);
  control::TrackingGains gains = stable_tracking_gains(model, reference);

  /// Per-parameter gains from the magnitudes of the parameters, (|theta_b,i| + 1e-3)^2: the base
  /// parameters span 1e-7 to 8 (kg m^2 to kg m), and a uniform gain either leaves the large ones
  /// unlearnt or makes the wrist's inertia estimate run away (M_77 = 7e-5). A prior (CAD) gives
  /// such magnitudes in practice.
  Eigen::VectorXd parameter_scale() const {
    return (theta_b.cwiseAbs().array() + 1e-3).square().matrix();
  }
  control::DirectAdaptiveOptions direct_options() const {
    control::DirectAdaptiveOptions o;
    o.gamma_diagonal = 10.0 * parameter_scale();
    return o;
  }
  control::CompositeAdaptiveOptions composite_options() const {
    control::CompositeAdaptiveOptions o;
    o.p0_diagonal = 10.0 * parameter_scale();
    o.cutoff_hz = 5.0;
    return o;
  }
};

inline const LwrControlSetup& lwr_control_setup() {
  static const LwrControlSetup setup;
  return setup;
}

}  // namespace ardl::test
