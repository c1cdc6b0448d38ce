#include "demo_command.hpp"

#include <ardl/ardl.hpp>
#include <ardl/learning/semi_parametric_gaussian_mixture.hpp>
#include <ardl/learning/semi_parametric_rbf_network.hpp>
#include <ardl/sim/experiment.hpp>
#include <ardl/sim/mjcf.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command_line.hpp"
#include "format.hpp"
#include "installed_files.hpp"
#include "progress_bar.hpp"

namespace ardl::app {

namespace {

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

ReferenceSamples sample_reference(const sim::Trajectory& reference, double period) {
  const int count = 200, nq = reference.configuration_size(), n = reference.size();
  ReferenceSamples r{Eigen::MatrixXd(nq, count), Eigen::MatrixXd(n, count), Eigen::MatrixXd(n, count)};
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

/// The box of the residual models' inputs x = [q; qd; qdd]: each one's range along the
/// reference, widened by half of it on either side (the closed loop leaves the reference,
/// most in the feedback-only window).
void input_box(const ReferenceSamples& s, Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  const Eigen::Index n = s.q.rows();
  lower.resize(3 * n);
  upper.resize(3 * n);
  const Eigen::MatrixXd* parts[3] = {&s.q, &s.qd, &s.qdd};
  for (int part = 0; part < 3; ++part) {
    const Eigen::VectorXd lo = parts[part]->rowwise().minCoeff(), hi = parts[part]->rowwise().maxCoeff();
    const Eigen::VectorXd margin = (0.5 * (hi - lo)).cwiseMax(1e-3);
    lower.segment(part * n, n) = lo - margin;
    upper.segment(part * n, n) = hi + margin;
  }
}

/// The scale of the torque residual per joint for the Gaussian mixture's initial covariance:
/// a tenth of the range of the model's torque along the reference (at least 0.01 N m).
Eigen::VectorXd residual_range(const Model& model, const ReferenceSamples& s) {
  Workspace ws(model);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(model.nv(), 1e300), hi = -lo;
  for (Eigen::Index k = 0; k < s.q.cols(); ++k) {
    const Eigen::VectorXd& tau = inverse_dynamics(model, ws, s.q.col(k), s.qd.col(k), s.qdd.col(k));
    lo = lo.cwiseMin(tau);
    hi = hi.cwiseMax(tau);
  }
  return (0.1 * (hi - lo)).cwiseMax(0.01);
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
  if (name == "composite_adaptive")
    return std::make_unique<control::CompositeAdaptiveController>(model, layout, base, gains, c);
  control::SemiParametricOptions sp;
  sp.composite = c;
  sp.sample_cutoff_hz = o.sample_cutoff_hz;
  sp.control_input = o.residual_input == "measured" ? control::ResidualInput::Measured : control::ResidualInput::Desired;
  std::unique_ptr<learning::ResidualModel> residual;
  if (name == "semi_parametric_rbf_network") {
    learning::RbfNetworkOptions r;
    input_box(samples, r.input_lower, r.input_upper);
    r.outputs = model.nv();
    r.basis_count = o.rbf_count;
    r.p0 = o.rbf_p0;
    residual = std::make_unique<learning::SemiParametricRbfNetwork>(r, base.size(), o.consistency);
  } else if (name == "semi_parametric_gaussian_mixture") {
    learning::IncrementalGaussianMixtureOptions g;
    const int n = model.nv();
    g.inputs = 3 * n;
    g.outputs = n;
    Eigen::VectorXd lower, upper;
    input_box(samples, lower, upper);
    g.range.resize(4 * n);
    g.range.head(3 * n) = upper - lower;
    g.range.tail(n) = residual_range(model, samples);
    g.max_components = o.gmm_components;
    // Initial component widths of a fifth of each range: 0.1 (the FIGMN default) left the LWR
    // IV's runs sensitive to rounding and diverged on two of four reference seeds, 0.2 did not.
    g.delta = 0.2;
    learning::SemiParametricGaussianMixtureOptions gs;
    gs.consistency = o.consistency;
    residual = std::make_unique<learning::SemiParametricGaussianMixture>(
        g, base.size(), control::regressor_correction(model, layout, base), gs);
  } else {
    throw InvalidArgumentError("ardl demo: unknown controller '" + name + "'");
  }
  return std::make_unique<control::SemiParametricController>(model, layout, base, gains, std::move(residual), sp);
}

void print_table(const std::vector<sim::RunSummary>& runs) {
  int width = 20;
  for (const auto& run : runs) width = std::max(width, static_cast<int>(run.controller.size()) + 2);
  std::cout << "\n" << std::left << std::setw(width) << "controller" << std::setw(10) << "phase"
            << std::right << std::setw(14) << "RMS |e| [rad]" << std::setw(14) << "max |e| [rad]"
            << std::setw(15) << "RMS tau_fb" << std::setw(15) << "RMS tau_ff" << std::setw(14)
            << "param. error" << "\n"
            << std::setw(width + 10 + 14 + 14) << "" << std::setw(15) << "[N m]" << std::setw(15)
            << "[N m]" << std::setw(14) << "(relative)" << "\n";
  for (const auto& run : runs) {
    for (const auto& p : run.phases)
      std::cout << std::left << std::setw(width) << run.controller << std::setw(10)
                << (p.completed ? p.name : p.name + "*") << std::right
                << column(p.rms_position_error_all, 14, 4) << column(p.max_position_error_all, 14, 4)
                << column(p.rms_feedback_all, 15, 4) << column(p.rms_feedforward_all, 15, 4)
                << (std::isnan(p.parameter_error) ? std::string(14 - 1, ' ') + "-"
                                                  : column(p.parameter_error, 14, 3))
                << "\n";
    if (!run.completed) std::cout << "  " << run.controller << ": " << run.status << "\n";
  }
}

}  // namespace

int run_demo(const DemoOptions& o) {
  if (const std::string problem = demo_options_problem(o); !problem.empty()) throw InvalidArgumentError(problem);
  const Model model = is_mjcf_path(o.model) ? sim::load_mjcf(o.model) : io::load_urdf(o.model);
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
  sim::Simulation simulation(model, o.mjcf.empty() && is_mjcf_path(o.model) ? o.model : o.mjcf, so);
  sim::FourierTrajectoryOptions to;
  to.period = o.period;
  to.max_amplitude = o.amplitude;
  to.seed = o.seed;
  const sim::FourierTrajectory reference(model, to);

  const ReferenceSamples samples = sample_reference(reference, o.period);
  const control::TrackingGains gains = tracking_gains(model, samples, 1.0 / o.rate_hz, o);
  std::filesystem::create_directories(o.output);
  if (!o.quiet)
    std::cout << "ARDL demo: " << model.name() << " (" << model.nv()
              << (model.has_multi_dof_joints() ? " velocity coordinates, " : " joints, ") << base.size()
              << " base parameters), MuJoCo joint damping and friction loss "
              << (o.no_friction ? "off" : "on") << ", " << sig(o.rate_hz) << " Hz; feedback only "
              << "0-" << sig(o.feedback_end) << " s, learning to " << sig(o.learning_end)
              << " s, frozen to " << sig(o.end) << " s\n";
  std::vector<sim::RunSummary> runs;
  bool all_completed = true;
  for (const std::string& name : o.controllers) {
    // The residual models low-pass q coordinate by coordinate, which needs single-coordinate
    // joints (SemiParametricController refuses the others).
    if (model.has_multi_dof_joints() && name.rfind("semi_parametric", 0) == 0) {
      if (!o.quiet) std::cout << "  skipped " << name << ": it needs single-coordinate joints\n";
      continue;
    }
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
    const std::string command = std::string("/usr/bin/python3 '") + plot_script() + "' experiment '" + o.output + "'";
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
