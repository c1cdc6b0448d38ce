// `ardl demo`: the paper's adaptive-control experiment on a MuJoCo simulation (default: the
// bundled KUKA LWR IV with its joint damping and friction loss), every controller, with a CSV
// log, summary.json, plots and a comparison table.
#pragma once

#include <string>
#include <vector>

namespace ardl::app {

struct DemoOptions {
  std::vector<std::string> controllers{"feedback", "computed_torque", "direct_adaptive",
                                       "composite_adaptive", "semi_parametric_rbf_network",
                                       "semi_parametric_gaussian_mixture"};
  /// URDF for ARDL, or an MJCF (a path ending in .xml, any case) read through MuJoCo's compiler.
  std::string model;
  /// MJCF (or URDF) for MuJoCo; empty: `model` when that is an MJCF (the command line also
  /// makes --mjcf default to an MJCF --model).
  std::string mjcf;
  std::string output = "ardl_demo_output";
  double feedback_end = 16, learning_end = 96, end = 112;  ///< s
  double rate_hz = 1000, log_rate_hz = 100;
  double lambda = 10;                    ///< sliding-variable gain, every joint [1/s]
  double kd = 20;                        ///< feedback bandwidth: K_D = kd diag(M(q_d(0))) [1/s]
  std::vector<double> kd_values;         ///< K_D per joint instead (when given)
  double gamma = 1.0;                    ///< direct adaptation gain
  double p0 = 1.0, r = 1.0, lambda0 = 0.1, k0 = 10.0, cutoff_hz = 5.0;  ///< composite
  int rbf_count = 512;                   ///< basis functions of the semi-parametric RBF network
  double rbf_p0 = 1.0;                   ///< its initial RLS gain P0 = rbf_p0 I
  int gmm_components = 50;               ///< component cap of the semi-parametric Gaussian mixture
  bool consistency = true;               ///< semi-parametric: apply the consistency transform
  double sample_cutoff_hz = 0.0;         ///< semi-parametric: low-pass of the learning samples (0: none)
  std::string residual_input = "desired";  ///< semi-parametric: where the residual model is evaluated
  double period = 10.0;                  ///< reference period, s
  double amplitude = 0.5;                ///< largest |q_d - centre| per series, rad or m
  double q_noise = 0, qd_noise = 0, tau_noise = 0;
  unsigned seed = 1;
  bool no_friction = false;              ///< MuJoCo joint damping and friction loss off
  bool learn_friction = false;           ///< viscous and Coulomb columns in the adapted model
  bool plots = true;
  bool quiet = false;
};

/// Runs the experiment; returns the process exit code (1 if a run diverged).
int run_demo(const DemoOptions& options);

}  // namespace ardl::app
