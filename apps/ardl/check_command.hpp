// `ardl check`: is a robot file usable? Loads it (every loading diagnostic listed, not only the
// first), runs forward dynamics at random states, and with an MJCF of the same robot compares M
// and the bias forces with MuJoCo's.
#pragma once

#include <string>

namespace ardl::app {

struct CheckOptions {
  std::string model;  ///< URDF
  std::string mjcf;   ///< MJCF of the same robot; empty: FILE.xml beside the URDF, if there is one
  bool no_mujoco = false;
  bool strict = false;  ///< physically impossible inertias are problems (exit code 1)
  bool mimic_independent = false;  ///< load mimic joints as independent coordinates
  int samples = 20;
  unsigned seed = 1;
};

/// Prints the report; returns 0 when the file loads and every check passes, 1 otherwise.
int run_check(const CheckOptions& options);

}  // namespace ardl::app
