// The `ardl` command line's parser: defaults, every documented refusal (exit code 2 with one line
// naming the option), --help and --version, and the fuzzer's inputs (tests/fuzz/command_line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/command_line_arguments.hpp"
#include "ardl/version.hpp"
#include "command_line.hpp"

namespace ardl::test {
namespace {

using app::CommandLine;
using ::testing::HasSubstr;

CommandLine parse(const std::string& lines) {
  const Arguments a(lines);
  return app::parse_command_line(a.argc(), a.argv());
}

/// A refusal: no command, exit code 2, one line on stderr containing `needle`, nothing on stdout.
void expect_refused(const std::string& lines, const std::string& needle) {
  const CommandLine c = parse(lines);
  EXPECT_EQ(c.command, CommandLine::Command::None) << lines;
  EXPECT_EQ(c.exit_code, 2) << lines;
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
  EXPECT_EQ(c.err.back(), '\n');
  EXPECT_THAT(c.err, HasSubstr(needle)) << lines;
  EXPECT_TRUE(c.out.empty());
}

TEST(CommandLine, DemoWithoutOptionsRunsEveryControllerOnTheBundledModel) {
  const CommandLine c = parse("demo");
  ASSERT_EQ(c.command, CommandLine::Command::Demo);
  EXPECT_EQ(c.demo.controllers,
            (std::vector<std::string>{"feedback", "computed_torque", "direct_adaptive", "composite_adaptive",
                                      "semi_parametric_rbf_network", "semi_parametric_gaussian_mixture"}));
  EXPECT_THAT(c.demo.model, HasSubstr("kuka_lwr4.urdf"));
  EXPECT_THAT(c.demo.mjcf, HasSubstr("kuka_lwr4.xml"));
  EXPECT_EQ(c.demo.feedback_end, 16.0);
  EXPECT_EQ(c.demo.learning_end, 96.0);
  EXPECT_EQ(c.demo.end, 112.0);
  EXPECT_EQ(c.demo.rate_hz, 1000.0);
  EXPECT_TRUE(c.demo.plots);
}

TEST(CommandLine, DemoOptionsReachTheirFields) {
  const CommandLine c = parse("demo\n-c\ndirect_adaptive,composite_adaptive\n--end\n150\n--rate\n500\n"
                              "--kd-values\n1,2,3\n--tau-noise\n0.01\n--seed\n7\n--no-plots\n-q\n--learn-friction");
  ASSERT_EQ(c.command, CommandLine::Command::Demo) << c.err;
  EXPECT_EQ(c.demo.controllers, (std::vector<std::string>{"direct_adaptive", "composite_adaptive"}));
  EXPECT_EQ(c.demo.end, 150.0);
  EXPECT_EQ(c.demo.rate_hz, 500.0);
  EXPECT_EQ(c.demo.kd_values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(c.demo.tau_noise, 0.01);
  EXPECT_EQ(c.demo.seed, 7u);
  EXPECT_FALSE(c.demo.plots);
  EXPECT_TRUE(c.demo.quiet);
  EXPECT_TRUE(c.demo.learn_friction);
}

TEST(CommandLine, InfoTakesAModelAndAState) {
  const CommandLine c = parse("info\nrobot.urdf\n--q\n0,1\n--strict\n--floating-base");
  ASSERT_EQ(c.command, CommandLine::Command::Info) << c.err;
  EXPECT_EQ(c.info.model, "robot.urdf");
  EXPECT_EQ(c.info.q, "0,1");
  EXPECT_TRUE(c.info.strict);
  EXPECT_TRUE(c.info.floating_base);
}

TEST(CommandLine, CheckTakesAnExistingFile) {
  const std::string urdf = std::string(ARDL_COMMAND_LINE_INPUTS) + "/../../data/two_link.urdf";
  const CommandLine c = parse("check\n" + urdf + "\n--no-mujoco\n--samples\n5");
  ASSERT_EQ(c.command, CommandLine::Command::Check) << c.err;
  EXPECT_EQ(c.check.model, urdf);
  EXPECT_TRUE(c.check.no_mujoco);
  EXPECT_EQ(c.check.samples, 5);
  expect_refused("check", "model is required");
  expect_refused("check\n/nonexistent.urdf", "File does not exist: /nonexistent.urdf");
  expect_refused("check\n" + urdf + "\n--samples\n0", "--samples");
}

TEST(CommandLine, BadOptionsGetOneLineAndExitCodeTwo) {
  expect_refused("", "A subcommand is required");
  expect_refused("frobnicate", "unknown command 'frobnicate'");
  expect_refused("demo\n--rate\n-5", "must be positive, got -5");
  expect_refused("demo\n--rate\nnan", "not a number: nan");
  expect_refused("demo\n--rate\n1e400", "not a number: 1e400");
  expect_refused("demo\n--lambda0\n-1", "must be non-negative");
  expect_refused("demo\n-c\ndirect_adaptive,bogus", "bogus");
  expect_refused("demo\n--model\n/nonexistent/robot.urdf", "/nonexistent/robot.urdf");
  expect_refused("demo\n--feedback-end\n5\n--learning-end\n4", "need 0 < --feedback-end < --learning-end < --end, got 5, 4, 112");
  expect_refused("demo\n--no-such-option", "--no-such-option");
  expect_refused("demo\n--seed\n-3", "--seed");
}

TEST(CommandLine, HelpAndVersionPrintAndExitZero) {
  const CommandLine help = parse("--help");
  EXPECT_EQ(help.command, CommandLine::Command::None);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("demo"));
  EXPECT_THAT(help.out, HasSubstr("info"));
  EXPECT_THAT(help.out, HasSubstr("check"));
  const CommandLine demo_help = parse("demo\n--help");
  EXPECT_EQ(demo_help.exit_code, 0);
  EXPECT_THAT(demo_help.out, HasSubstr("--feedback-end"));
  const CommandLine version = parse("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_THAT(version.out, HasSubstr(ARDL_VERSION_STRING));
}

TEST(CommandLine, FuzzerInputsParseToACommandOrOneLineRefusal) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ARDL_COMMAND_LINE_INPUTS)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const CommandLine c = parse(text.str());
    if (c.command == CommandLine::Command::None && c.exit_code != 0) {
      EXPECT_EQ(c.exit_code, 2) << entry.path();
      EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << entry.path() << ": " << c.err;
    }
    ++count;
  }
  EXPECT_GE(count, 10);
}

}  // namespace
}  // namespace ardl::test
