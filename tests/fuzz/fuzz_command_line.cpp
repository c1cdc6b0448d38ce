// libFuzzer target: the `ardl` command line (apps/ardl/command_line.cpp), one argument per line of
// the input. Parsing runs nothing and reads no file (--model and --mjcf are only checked to
// exist); every input must give a command to run, or --help/--version text with exit code 0, or
// one line on stderr with exit code 2. Anything else (a crash, a sanitizer report, an exception
// escaping, a refusal without its one line) is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "apps/command_line_arguments.hpp"
#include "command_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ardl::test::Arguments arguments(std::string(reinterpret_cast<const char*>(data), size), 64);
  const ardl::app::CommandLine c = ardl::app::parse_command_line(arguments.argc(), arguments.argv());
  using Command = ardl::app::CommandLine::Command;
  if (c.command == Command::None) {
    if (c.exit_code == 0 && c.out.empty() && c.err.empty()) std::abort();  // silent success
    if (c.exit_code != 0 && (c.exit_code != 2 || std::count(c.err.begin(), c.err.end(), '\n') != 1))
      std::abort();
  } else if (c.exit_code != 0 || !c.err.empty()) {
    std::abort();
  }
  return 0;
}
