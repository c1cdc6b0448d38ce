#include "demo_command.hpp"

#include <ardl/ardl.hpp>
#include <ardl/sim/experiment.hpp>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "format.hpp"
#include "progress_bar.hpp"

namespace ardl::app {

namespace {

const std::vector<std::string> kControllers{"feedback", "computed_torque", "direct_adaptive",
                                            "composite_adaptive"};

/// The parameters the adapted model is compared with: the model file's, in base coordinates.
/// MuJoCo's damping and friction loss are the true friction only when they are simulated.
Eigen::VectorXd true_base_parameters(const Model& model, const ParameterLayout& layout,
                                     const BaseParameters& base, bool friction_simulated) {
  Eigen::VectorXd theta = layout.parameters(model);
  if (!friction_simulated)
    for (int j = 0; j < model.nv(); ++j)
      for (const char* kind : {"Fv", "Fc"})
        if (int c = layout.joint_column(j, kind); c >= 0) theta[c] = 0.0;
  return base.project(theta);
}

/// Samples of the reference over one period, for the gain design.
struct ReferenceSamples {
  Eigen::MatrixXd q, qd, qdd;
};

ReferenceSamples sample_reference(const sim::Trajectory& reference, double period, int n) {
  const int count = 200;
  ReferenceSamples r{Eigen::MatrixXd(n, count), Eigen::MatrixXd(n, count), Eigen::MatrixXd(n, count)};
  for (int k = 0; k < count; ++k) reference.evaluate(period * k / count, r.q.col(k), r.qd.col(k), r.qdd.col(k));
  return r;
}

/// K_D: the given per-joint values, or kd diag(M(q_d(0))) scaled so that the sampled feedback
/// loop stays stable along the reference (control::inertia_scaled_feedback_gains).
control::TrackingGains tracking_gains(const Model& model, const ReferenceSamples& samples, double dt,
                                      const DemoOptions& o) {
  const int n = model.nv();
  control::TrackingGains gains = control::TrackingGains::uniform(n, o.lambda, 1.0);
  if (!o.kd_values.empty()) {
    if (static_cast<int>(o.kd_values.size()) != n)
      throw InvalidArgumentError("--kd-values needs " + std::to_string(n) + " values, got " +
                                 std::to_string(o.kd_values.size()));
    for (int i = 0; i < n; ++i) gains.kd[i] = o.kd_values[i];
  } else {
    gains.kd = control::inertia_scaled_feedback_gains(model, samples.q, o.kd, dt);
  }
  return gains;
}

std::unique_ptr<control::Controller> make_controller(const std::string& name, const Model& model,
                                                     const ParameterLayout& layout,
                                                     const BaseParameters& base,
                                                     const Eigen::VectorXd& theta_true,
                                                     const control::TrackingGains& gains,
                                                     const ReferenceSamples& samples,
                                                     const DemoOptions& o) {
  auto adaptation_gains = [&](double rate) {
    return control::mass_normalized_adaptation_gains(model, layout, base, samples.q, samples.qd, samples.qdd, rate);
  };
  const double dt = 1.0 / o.rate_hz;
  if (name == "feedback") return std::make_unique<control::FeedbackController>(model, gains);
  if (name == "computed_torque")
    return std::make_unique<control::ComputedTorqueController>(model, layout, base, theta_true, gains);
  if (name == "direct_adaptive") {
    control::DirectAdaptiveOptions d;
    d.dt = dt;
    d.gamma_diagonal = adaptation_gains(o.gamma);
    return std::make_unique<control::DirectAdaptiveController>(model, layout, base, gains, d);
  }
  control::CompositeAdaptiveOptions c;
  c.dt = dt;
  c.p0_diagonal = adaptation_gains(o.p0);
  c.r = o.r;
  c.lambda0 = o.lambda0;
  c.k0 = o.k0 * c.p0_diagonal.maxCoeff();
  c.cutoff_hz = o.cutoff_hz;
  return std::make_unique<control::CompositeAdaptiveController>(model, layout, base, gains, c);
}

void print_table(const std::vector<sim::RunSummary>& runs) {
  std::cout << "\n" << std::left << std::setw(20) << "controller" << std::setw(10) << "phase"
            << std::right << std::setw(14) << "RMS |e| [rad]" << std::setw(14) << "max |e| [rad]"
            << std::setw(15) << "RMS tau_fb" << std::setw(15) << "RMS tau_ff" << std::setw(14)
            << "param. error" << "\n"
            << std::setw(20 + 10 + 14 + 14) << "" << std::setw(15) << "[N m]" << std::setw(15)
            << "[N m]" << std::setw(14) << "(relative)" << "\n";
  for (const auto& run : runs) {
    for (const auto& p : run.phases)
      std::cout << std::left << std::setw(20) << run.controller << std::setw(10)
                << (p.completed ? p.name : p.name + "*") << std::right
                << column(p.rms_position_error_all, 14, 4) << column(p.max_position_error_all, 14, 4)
                << column(p.rms_feedback_all, 15, 4) << column(p.rms_feedforward_all, 15, 4)
                << (std::isnan(p.parameter_error) ? std::string(14 - 1, ' ') + "-"
                                                  : column(p.parameter_error, 14, 3))
                << "\n";
    if (!run.completed) std::cout << "  " << run.controller << ": " << run.status << "\n";
  }
}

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
  demo->add_option("--model", o.model, "URDF of the robot for ARDL")->check(CLI::ExistingFile)->capture_default_str();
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

int run_demo(const DemoOptions& o) {
  if (!(o.feedback_end > 0 && o.feedback_end < o.learning_end && o.learning_end < o.end))
    throw InvalidArgumentError("need 0 < --feedback-end < --learning-end < --end, got " +
                               sig(o.feedback_end) + ", " + sig(o.learning_end) + ", " + sig(o.end));
  const Model model = io::load_urdf(o.model);
  JointParameterOptions joint;
  joint.viscous = joint.coulomb = o.learn_friction;
  joint.coulomb_width = 0.05;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(model, joint);
  const BaseParameters base = compute_base_parameters(model, layout);
  const Eigen::VectorXd theta_true = true_base_parameters(model, layout, base, !o.no_friction);

  sim::SimulationOptions so;
  so.control_rate_hz = o.rate_hz;
  so.joint_damping = so.joint_friction = !o.no_friction;
  so.q_noise_std = o.q_noise;
  so.qd_noise_std = o.qd_noise;
  so.tau_noise_std = o.tau_noise;
  so.seed = o.seed;
  sim::Simulation simulation(model, o.mjcf, so);
  sim::FourierTrajectoryOptions to;
  to.period = o.period;
  to.max_amplitude = o.amplitude;
  to.seed = o.seed;
  const sim::FourierTrajectory reference(model, to);

  const ReferenceSamples samples = sample_reference(reference, o.period, model.nv());
  const control::TrackingGains gains = tracking_gains(model, samples, 1.0 / o.rate_hz, o);
  std::filesystem::create_directories(o.output);
  if (!o.quiet)
    std::cout << "ARDL demo: " << model.name() << " (" << model.nv() << " joints, " << base.size()
              << " base parameters), MuJoCo joint damping and friction loss "
              << (o.no_friction ? "off" : "on") << ", " << sig(o.rate_hz) << " Hz; feedback only "
              << "0-" << sig(o.feedback_end) << " s, learning to " << sig(o.learning_end)
              << " s, frozen to " << sig(o.end) << " s\n";
  std::vector<sim::RunSummary> runs;
  bool all_completed = true;
  for (const std::string& name : o.controllers) {
    auto controller = make_controller(name, model, layout, base, theta_true, gains, samples, o);
    sim::ExperimentOptions eo;
    eo.feedback_end = o.feedback_end;
    eo.learning_end = o.learning_end;
    eo.end = o.end;
    eo.log_rate_hz = o.log_rate_hz;
    eo.output_dir = o.output;
    ProgressBar bar(name, !o.quiet && isatty(fileno(stderr)));
    const Eigen::VectorXd* truth = controller->parameters().size() == theta_true.size() ? &theta_true : nullptr;
    runs.push_back(sim::run_experiment(simulation, *controller, reference, eo, truth,
                                       [&](double f) { bar.update(f); }));
    bar.finish();
    all_completed = all_completed && runs.back().completed;
    if (!runs.back().completed) std::cerr << "ardl demo: " << name << ": " << runs.back().status << "\n";
  }
  const std::string summary = (std::filesystem::path(o.output) / "summary.json").string();
  sim::write_summary_json(summary, runs);

  std::string plots_note;
  if (o.plots) {
    const std::string command = std::string("/usr/bin/python3 '") + ARDL_PLOT_SCRIPT + "' '" + o.output + "'";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "ardl demo: the plots could not be drawn (" << command
                << "; needs Debian's python3-matplotlib)\n";
      all_completed = false;
    } else {
      plots_note = ", plots " + o.output + "/*.png";
    }
  }
  if (!o.quiet) {
    print_table(runs);
    std::cout << (all_completed ? "\n" : "\n(* phase not completed) ") << "logs " << o.output << "/<controller>.csv, summary " << summary
              << plots_note << "\n";
  }
  return all_completed ? 0 : 1;
}

}  // namespace ardl::app
