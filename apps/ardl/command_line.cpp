#include "command_line.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <CLI/CLI.hpp>

#include "ardl/version.hpp"
#include "format.hpp"
#include "installed_files.hpp"

namespace ardl::app {

namespace {

const std::vector<std::string> kControllers{"feedback", "computed_torque", "direct_adaptive",
                                            "composite_adaptive", "semi_parametric_rbf_network",
                                            "semi_parametric_gaussian_mixture"};

/// Option checks with one short message (CLI11's own range checks print the largest double).
CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(x)) return "not a number: " + text;
        if (allow_zero ? x < 0 : x <= 0)
          return std::string("must be ") + (allow_zero ? "non-negative" : "positive") + ", got " + text;
        return {};
      },
      allow_zero ? ">= 0" : "> 0");
}

}  // namespace

CLI::App* add_demo_command(CLI::App& app, DemoOptions& o) {
  const CLI::Validator positive = number_check(false), non_negative = number_check(true);
  CLI::App* demo = app.add_subcommand(
      "demo", "Run the adaptive-control experiment (feedback only, learning, learned model frozen) "
              "on a MuJoCo simulation and write CSV logs, summary.json and plots");
  demo->add_option("-c,--controllers", o.controllers, "controllers to run")
      ->delimiter(',')
      ->check(CLI::IsMember(kControllers))
      ->capture_default_str();
  demo->add_option("--model", o.model, "URDF of the robot for ARDL, or an MJCF (.xml) read through MuJoCo's "
                                       "compiler (free and ball joints too; --mjcf then defaults to it)")
      ->check(CLI::ExistingFile)->capture_default_str();
  demo->add_option("--mjcf", o.mjcf, "MJCF (or URDF) of the same robot for MuJoCo")
      ->check(CLI::ExistingFile)->capture_default_str();
  demo->add_option("-o,--output", o.output, "output folder")->capture_default_str();
  demo->add_option("--feedback-end", o.feedback_end, "end of the feedback-only window [s]")->capture_default_str();
  demo->add_option("--learning-end", o.learning_end, "end of the learning window [s]")->capture_default_str();
  demo->add_option("--end", o.end, "end of the run (learned model frozen after --learning-end) [s]")
      ->capture_default_str();
  demo->add_option("--rate", o.rate_hz, "control rate [Hz]")->check(positive)->capture_default_str();
  demo->add_option("--log-rate", o.log_rate_hz, "CSV rows per second [Hz]")->check(positive)->capture_default_str();
  demo->add_option("--lambda", o.lambda, "sliding-variable gain Lambda, every joint [1/s]")
      ->check(positive)->capture_default_str();
  demo->add_option("--kd", o.kd, "feedback bandwidth: K_D = kd diag(M(q_d(0))) of the nominal model [1/s]")
      ->check(positive)->capture_default_str();
  demo->add_option("--kd-values", o.kd_values, "K_D per joint instead [N m s/rad]")->delimiter(',')->check(positive);
  demo->add_option("--gamma", o.gamma, "direct adaptation rate: Gamma = gamma diag(1 / E[sum_i Y_ik^2 / M_ii]) [1/s]")
      ->check(positive)->capture_default_str();
  demo->add_option("--p0", o.p0, "composite: initial gain P0 = p0 diag(1 / E[sum_i Y_ik^2 / M_ii]) [1/s]")->check(positive)->capture_default_str();
  demo->add_option("--r", o.r, "composite: prediction-error weight R (times identity)")
      ->check(positive)->capture_default_str();
  demo->add_option("--lambda0", o.lambda0, "composite: forgetting rate lambda0 [1/s]")
      ->check(non_negative)->capture_default_str();
  demo->add_option("--k0", o.k0, "composite: gain bound, ||P|| <= k0 ||P0||")->check(positive)->capture_default_str();
  demo->add_option("--cutoff", o.cutoff_hz, "composite: filter cut-off [Hz]")->check(positive)->capture_default_str();
  demo->add_option("--rbf-count", o.rbf_count, "semi-parametric RBF network: basis functions")
      ->check(CLI::PositiveNumber)->capture_default_str();
  demo->add_option("--rbf-p0", o.rbf_p0, "semi-parametric RBF network: initial RLS gain P0 = rbf_p0 I")
      ->check(positive)->capture_default_str();
  demo->add_option("--gmm-components", o.gmm_components, "semi-parametric Gaussian mixture: component cap")
      ->check(CLI::PositiveNumber)->capture_default_str();
  demo->add_option("--sample-cutoff", o.sample_cutoff_hz,
                   "semi-parametric: low-pass cut-off of the learning samples against sensor noise [Hz] (0: none)")
      ->check(non_negative)->capture_default_str();
  demo->add_flag("!--no-consistency", o.consistency,
                 "semi-parametric: do not correct the residual model when the parameters move");
  demo->add_option("--residual-input", o.residual_input,
                   "semi-parametric: the residual model's input for the torque, the desired state "
                   "(q_d, qd_d, qdd_d) or the measured one (q, qd, qdd_r)")
      ->check(CLI::IsMember({"desired", "measured"}))->capture_default_str();
  demo->add_option("--period", o.period, "period of the reference trajectory [s]")
      ->check(positive)->capture_default_str();
  demo->add_option("--amplitude", o.amplitude, "largest excursion of the reference from its centre [rad or m]")
      ->check(positive)->capture_default_str();
  demo->add_option("--q-noise", o.q_noise, "std dev of the position noise [rad]")->check(non_negative);
  demo->add_option("--qd-noise", o.qd_noise, "std dev of the velocity noise [rad/s]")->check(non_negative);
  demo->add_option("--tau-noise", o.tau_noise, "std dev of the torque measurement noise [N m]")
      ->check(non_negative);
  demo->add_option("--seed", o.seed, "seed of the noise and of the reference's phases")->capture_default_str();
  demo->add_flag("--no-friction", o.no_friction, "switch MuJoCo's joint damping and friction loss off");
  demo->add_flag("--learn-friction", o.learn_friction,
                 "adapt viscous and Coulomb friction columns too (Fv, Fc per joint)");
  demo->add_flag("!--no-plots", o.plots, "do not draw the PNG plots");
  demo->add_flag("-q,--quiet", o.quiet, "no progress bar, no table");
  return demo;
}

namespace {

/// --mimic reject|independent: what loading does with URDF mimic joints (ModelCheckOptions).
void add_mimic_option(CLI::App& command, bool& independent) {
  command
      .add_option_function<std::string>(
          "--mimic", [&independent](const std::string& v) { independent = v == "independent"; },
          "mimic joints: reject (default) or load as independent coordinates, with a diagnostic")
      ->check(CLI::IsMember({"reject", "independent"}));
}

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoOptions& options) {
  CLI::App* info = app.add_subcommand("info", "Print a model (bodies, joints, masses, inertial "
                                              "parameters, loading diagnostics) and M, C, g, tau at a state");
  info->add_option("model", options.model, "URDF file, or MJCF file (.xml, compiled by MuJoCo)")
      ->capture_default_str();
  info->add_option("--q", options.q, "joint positions q1,q2,... [rad or m]");
  info->add_option("--qd", options.qd, "joint velocities [rad/s or m/s]");
  info->add_option("--qdd", options.qdd, "joint accelerations [rad/s^2 or m/s^2]");
  info->add_flag("--strict", options.strict, "refuse physically impossible inertias");
  add_mimic_option(*info, options.mimic_independent);
  info->add_flag("--floating-base", options.floating_base,
                 "load the root link on a floating joint (its inertia then moves with it)");
  return info;
}

CLI::App* add_check_command(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand(
      "check", "Check a robot file: load it listing every diagnostic, forward dynamics at random "
               "states, and M and the bias forces against MuJoCo's when an MJCF of the same robot "
               "is given or lies beside the file (FILE.xml); exit code 1 if a check fails");
  check->add_option("model", options.model, "URDF file")->required()->check(CLI::ExistingFile);
  check->add_option("--mjcf", options.mjcf, "MJCF of the same robot (default: FILE.xml beside the URDF)")
      ->check(CLI::ExistingFile);
  check->add_flag("--no-mujoco", options.no_mujoco, "skip the comparison with MuJoCo");
  check->add_flag("--strict", options.strict, "count physically impossible inertias as problems");
  add_mimic_option(*check, options.mimic_independent);
  check->add_option("--samples", options.samples, "random states per check")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  check->add_option("--seed", options.seed, "seed of the random states")->capture_default_str();
  return check;
}

CLI::App* add_identify_command(CLI::App& app, IdentifyOptions& o) {
  const CLI::Validator positive = number_check(false);
  CLI::App* identify = app.add_subcommand(
      "identify", "Identify base parameters (with standard deviations) and physically consistent "
                  "full parameters from a CSV of joint trajectories: columns q_J, qd_J, tau_J and "
                  "optionally qdd_J for each joint J (its name or index 0..n-1), and t [s] (needed "
                  "without qdd: the filtered regressor, where tau in a row is the torque applied "
                  "since the previous row); writes identification.json, fit.csv, identified.urdf "
                  "and fit.png");
  identify->add_option("data", o.data, "CSV file")->required()->check(CLI::ExistingFile);
  identify->add_option("--model", o.model, "URDF of the robot (kinematics, and the prior of what the data "
                                           "leave open)")->check(CLI::ExistingFile)->capture_default_str();
  identify->add_option("-o,--output", o.output, "output folder")->capture_default_str();
  identify->add_flag("--friction", o.friction, "identify viscous and Coulomb friction per joint (Fv, Fc)");
  identify->add_flag("--armature", o.armature, "identify the rotor inertia per joint (Ia)");
  identify->add_flag("--offset", o.offset, "identify a torque offset per joint (Fo)");
  identify->add_option("--coulomb-width", o.coulomb_width, "Coulomb column tanh(qd / width) [rad/s]")
      ->check(positive)->capture_default_str();
  identify->add_option("--cutoff", o.cutoff_hz, "without qdd columns: low-pass cut-off of the filtered regressor [Hz]")
      ->check(positive)->capture_default_str();
  identify->add_flag("--weighted", o.weighted, "weighted least squares (each joint's rows scaled by 1 / its noise)");
  identify->add_flag("!--no-physical", o.physical, "skip the physically consistent fit and identified.urdf");
  identify->add_flag("!--no-plots", o.plots, "do not draw fit.png");
  identify->add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  return identify;
}

bool is_mjcf_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ending = path.substr(path.size() - 4);
  for (char& c : ending) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ending == ".xml";
}

std::string demo_options_problem(const DemoOptions& o) {
  if (!(o.feedback_end > 0 && o.feedback_end < o.learning_end && o.learning_end < o.end))
    return "need 0 < --feedback-end < --learning-end < --end, got " + sig(o.feedback_end) + ", " +
           sig(o.learning_end) + ", " + sig(o.end);
  return {};
}

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine result;
  result.demo.model = result.info.model = result.identify.model = default_urdf();
  result.demo.mjcf = default_mjcf();
  CLI::App app{"ARDL " ARDL_VERSION_STRING ": adaptive robot dynamics learning", "ardl"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ARDL_VERSION_STRING);
  CLI::App* demo = add_demo_command(app, result.demo);
  CLI::App* info = add_info_command(app, result.info);
  CLI::App* check = add_check_command(app, result.check);
  CLI::App* identify = add_identify_command(app, result.identify);
  auto fail = [&](const std::string& message) {
    result.command = CommandLine::Command::None;
    result.exit_code = 2;
    result.err = message + "\n";
    return result;
  };
  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "demo" && std::string(argv[1]) != "info" &&
      std::string(argv[1]) != "check" && std::string(argv[1]) != "identify")
    return fail(std::string("ardl: unknown command '") + argv[1] +
                "' (commands: demo, info, check, identify; see ardl --help)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      std::ostringstream out, err;
      result.exit_code = app.exit(e, out, err);
      result.out = out.str();
      result.err = err.str();
      return result;
    }
    std::string where = "ardl";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    return fail(where + ": " + e.what() + " (see " + where + " --help)");
  }
  if (demo->parsed()) {
    if (is_mjcf_path(result.demo.model) && demo->count("--mjcf") == 0) result.demo.mjcf = result.demo.model;
    if (const std::string problem = demo_options_problem(result.demo); !problem.empty())
      return fail("ardl demo: " + problem + " (see ardl demo --help)");
    result.command = CommandLine::Command::Demo;
  } else if (info->parsed()) {
    result.command = CommandLine::Command::Info;
  } else if (check->parsed()) {
    result.command = CommandLine::Command::Check;
  } else if (identify->parsed()) {
    result.command = CommandLine::Command::Identify;
  }
  return result;
}

}  // namespace ardl::app
