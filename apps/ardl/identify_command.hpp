// `ardl identify`: base parameters, their standard deviations and physically consistent full
// parameters of a robot from a CSV of measured joint trajectories and torques.
#pragma once

#include <string>

namespace ardl::app {

struct IdentifyOptions {
  std::string data;   ///< CSV: q_J, qd_J, tau_J [, qdd_J] per joint J [, t] (see trajectory_csv.hpp)
  std::string model;  ///< URDF: the kinematics, and the prior of what the data leave open
  std::string output = "ardl_identify_output";
  bool friction = false;  ///< viscous and Coulomb friction columns (Fv, Fc) per joint
  bool armature = false;  ///< rotor inertia column (Ia) per joint
  bool offset = false;    ///< torque offset column (Fo) per joint
  double coulomb_width = 0.01;  ///< rad/s: tanh(qd / width) for the Coulomb column
  double cutoff_hz = 5.0;  ///< filtered path (no qdd columns): the low-pass cut-off
  bool weighted = false;   ///< weighted least squares (rows of joint j scaled by 1 / sigma_j)
  bool physical = true;    ///< physically consistent full parameters and the identified URDF
  bool plots = true;
  bool quiet = false;
};

/// Writes identification.json, fit.csv, identified.urdf (with `physical`) and fit.png (with
/// `plots`) into options.output and prints a summary; returns 0, or 1 when the plot failed.
/// @throws ardl::Error (InvalidArgumentError for a bad file or data that do not determine the
///         base parameters) with a message naming what was wrong.
int run_identify(const IdentifyOptions& options);

}  // namespace ardl::app
