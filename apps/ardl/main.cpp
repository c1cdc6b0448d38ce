// ardl: the command-line program. `ardl demo` runs the adaptive-control experiment, `ardl info`
// prints a model. One clear line and exit code 2 for bad options, 1 for a failed run.
#include <ardl/ardl.hpp>

#include <iostream>

#include <CLI/CLI.hpp>

#include "demo_command.hpp"
#include "info_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ARDL " ARDL_VERSION_STRING ": adaptive robot dynamics learning", "ardl"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ARDL_VERSION_STRING);
  ardl::app::DemoOptions demo;
  demo.model = ARDL_DEFAULT_URDF;
  demo.mjcf = ARDL_DEFAULT_MJCF;
  ardl::app::InfoOptions info;
  info.model = ARDL_DEFAULT_URDF;
  CLI::App* demo_command = ardl::app::add_demo_command(app, demo);
  CLI::App* info_command = ardl::app::add_info_command(app, info);
  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "demo" && std::string(argv[1]) != "info") {
    std::cerr << "ardl: unknown command '" << argv[1] << "' (commands: demo, info; see ardl --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string where = "ardl";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::cerr << where << ": " << e.what() << " (see " << where << " --help)\n";
    return 2;
  }
  try {
    if (demo_command->parsed()) return ardl::app::run_demo(demo);
    if (info_command->parsed()) return ardl::app::run_info(info);
  } catch (const ardl::Error& e) {
    std::cerr << "ardl: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ardl: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
