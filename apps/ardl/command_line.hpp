// The `ardl` command line: every subcommand's options, parsed and checked before anything runs
// (no file is read and nothing is simulated here), so that the parser can be tested and fuzzed
// on its own.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "check_command.hpp"
#include "demo_command.hpp"
#include "identify_command.hpp"
#include "info_command.hpp"

namespace ardl::app {

/// What the command line asks for.
struct CommandLine {
  enum class Command { None, Demo, Info, Check, Identify };
  /// Demo, Info, Check or Identify: run it with the options below. None: print `out` to stdout and `err` to
  /// stderr and exit with `exit_code` (0 for --help and --version, 2 for bad options, with one
  /// line naming the problem in `err`).
  Command command = Command::None;
  int exit_code = 0;
  std::string out, err;
  DemoOptions demo;
  InfoOptions info;
  CheckOptions check;
  IdentifyOptions identify;
};

/// The `demo`, `info`, `check` and `identify` subcommands with their options, writing into `options`.
CLI::App* add_demo_command(CLI::App& app, DemoOptions& options);
CLI::App* add_info_command(CLI::App& app, InfoOptions& options);
CLI::App* add_check_command(CLI::App& app, CheckOptions& options);
CLI::App* add_identify_command(CLI::App& app, IdentifyOptions& options);

/// Parses argv (argv[0] is the program name) with the defaults the program uses.
CommandLine parse_command_line(int argc, const char* const* argv);

/// Whether `path` names an MJCF file (ends in ".xml", any case): `ardl demo --model` loads it through
/// MuJoCo's compiler instead of the URDF parser.
bool is_mjcf_path(const std::string& path);

/// What is wrong with demo options that relate to each other (0 < --feedback-end <
/// --learning-end < --end), naming them; empty when nothing is.
std::string demo_options_problem(const DemoOptions& options);

}  // namespace ardl::app
