// `ardl info`: a model, its diagnostics and its dynamics at a state.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace ardl::app {

struct InfoOptions {
  std::string model;
  std::string q, qd, qdd;  ///< comma-separated values; empty: a sample state
  bool strict = false;
};

/// Adds the `info` subcommand to `app`; its callback prints to stdout.
CLI::App* add_info_command(CLI::App& app, InfoOptions& options);
int run_info(const InfoOptions& options);

}  // namespace ardl::app
