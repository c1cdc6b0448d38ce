// `ardl info`: a model, its diagnostics and its dynamics at a state.
#pragma once

#include <string>

namespace ardl::app {

struct InfoOptions {
  std::string model;
  std::string q, qd, qdd;  ///< comma-separated values; empty: a sample state
  bool strict = false;
  bool mimic_independent = false;  ///< load mimic joints as independent coordinates
  bool floating_base = false;      ///< load the root link on a floating joint
};

int run_info(const InfoOptions& options);

}  // namespace ardl::app
