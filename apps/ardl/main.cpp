// ardl: the command-line program. `ardl demo` runs the adaptive-control experiment, `ardl info`
// prints a model, `ardl check` checks a robot file, `ardl identify` identifies its parameters from data. One clear line and exit code 2 for bad options, 1 for a failed run.
#include <ardl/ardl.hpp>

#include <iostream>

#include "command_line.hpp"
#include "check_command.hpp"
#include "demo_command.hpp"
#include "identify_command.hpp"
#include "info_command.hpp"

int main(int argc, char** argv) {
  const ardl::app::CommandLine command = ardl::app::parse_command_line(argc, argv);
  std::cout << command.out;
  std::cerr << command.err;
  try {
    switch (command.command) {
      case ardl::app::CommandLine::Command::Demo: return ardl::app::run_demo(command.demo);
      case ardl::app::CommandLine::Command::Info: return ardl::app::run_info(command.info);
      case ardl::app::CommandLine::Command::Check: return ardl::app::run_check(command.check);
      case ardl::app::CommandLine::Command::Identify: return ardl::app::run_identify(command.identify);
      case ardl::app::CommandLine::Command::None: return command.exit_code;
    }
  } catch (const std::exception& e) {  // ardl::Error and the rest: one line, exit 1
    std::cerr << "ardl: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
