#include "ardl/sim/experiment.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

#include "ardl/model/configuration.hpp"
#include "csv_writer.hpp"
#include "phase_statistics.hpp"

namespace ardl::sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

const char* const kPhaseNames[3] = {"feedback", "learning", "frozen"};

/// A CSV text field, quoted when it holds a comma, quote or line break.
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A number in at most 6 significant digits, for messages.
std::string short_text(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", t);
  return buf;
}

/// Ticks of a time given in seconds at `rate` ticks per second.
long long ticks(const char* what, double seconds, double rate) {
  if (!(std::isfinite(seconds) && seconds >= 0.0))
    throw InvalidArgumentError(std::string("run_experiment: ") + what + " must be finite and >= 0");
  return std::llround(seconds * rate);
}

void write_parameters_csv(const std::string& path, const control::Controller& controller,
                          const Eigen::VectorXd* theta_true) {
  const Eigen::VectorXd& theta = controller.parameters();
  const std::vector<std::string>& names = controller.parameter_names();
  std::ofstream os(path);
  os << "index,name,true_value\n";
  char buf[40];
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    const std::string name = static_cast<Eigen::Index>(names.size()) == theta.size()
                                 ? names[static_cast<std::size_t>(i)]
                                 : "theta_" + std::to_string(i);
    os << i << ',' << csv_text(name) << ',';
    if (theta_true) os.write(buf, detail::format_number(buf, (*theta_true)[i]));
    os << '\n';
  }
  os.flush();
  if (!os) throw Error("cannot write " + path);
}

/// q and q_d have nq columns, the other groups nv.
void write_header(detail::CsvWriter& csv, int nq, int nv, Eigen::Index parameters) {
  csv.field("t");
  csv.field("phase");
  for (const char* group : {"q", "qd", "q_d", "qd_d", "e", "ed", "tau_ff", "tau_fb", "tau"}) {
    const int n = group == std::string("q") || group == std::string("q_d") ? nq : nv;
    for (int j = 0; j < n; ++j) csv.field((std::string(group) + "_" + std::to_string(j)).c_str());
  }
  for (Eigen::Index i = 0; i < parameters; ++i) csv.field(("theta_" + std::to_string(i)).c_str());
  csv.end_row();
}

void write_vector(detail::CsvWriter& csv, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) csv.field(v[i]);
}

void check_output_size(const char* what, const Eigen::VectorXd& v, int n) {
  if (v.size() != n)
    throw DimensionError(std::string("run_experiment: the controller's ") + what + " has size " +
                         std::to_string(v.size()) + ", expected " + std::to_string(n));
}

/// e = q - q_d on single-coordinate joints (as the controllers, without wrapping continuous
/// joints), difference(q_d, q) on spherical and floating ones; no allocation.
void position_error(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& q_d, Eigen::VectorXd& e) {
  if (!model.has_multi_dof_joints()) {
    e = q - q_d;
    return;
  }
  difference_into(model, q_d, q, e);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const JointModel& J = model.joint_model(i);
    if (J.single_dof()) e[J.idx_v()] = q[J.idx_q()] - q_d[J.idx_q()];
  }
}

}  // namespace

RunSummary run_experiment(Simulation& sim, control::Controller& controller, const Trajectory& reference,
                          const ExperimentOptions& o, const Eigen::VectorXd* theta_true,
                          const std::function<void(double)>& progress) {
  const Model& model = sim.model();
  const int n = sim.nv(), nq = sim.nq();
  const double rate = sim.options().control_rate_hz;
  if (reference.size() != n || reference.configuration_size() != nq)
    throw DimensionError("run_experiment: the trajectory has " + std::to_string(reference.size()) +
                         " velocity and " + std::to_string(reference.configuration_size()) +
                         " configuration coordinates, the simulation " + std::to_string(n) + " and " +
                         std::to_string(nq));
  // Phase p covers ticks [phase_begin[p], phase_begin[p + 1]).
  const long long phase_begin[4] = {0, ticks("feedback_end", o.feedback_end, rate),
                                    ticks("learning_end", o.learning_end, rate), ticks("end", o.end, rate)};
  if (!(phase_begin[1] <= phase_begin[2] && phase_begin[2] <= phase_begin[3] && phase_begin[3] > 0))
    throw InvalidArgumentError("run_experiment: need 0 <= feedback_end <= learning_end <= end, end > 0");
  const long long log_every = std::isfinite(o.log_rate_hz) && o.log_rate_hz > 0.0
                                  ? std::llround(rate / o.log_rate_hz) : 0;
  if (log_every < 1 || std::abs(static_cast<double>(log_every) * o.log_rate_hz - rate) > 1e-9 * rate)
    throw InvalidArgumentError("run_experiment: log_rate_hz (" + std::to_string(o.log_rate_hz) +
                               ") must divide the control rate (" + std::to_string(rate) + " Hz)");
  if (!(o.divergence_threshold > 0.0))
    throw InvalidArgumentError("run_experiment: divergence_threshold must be positive");

  controller.reset();
  const Eigen::VectorXd& theta = controller.parameters();
  const bool know_theta = theta_true && theta.size() > 0;
  if (know_theta && theta_true->size() != theta.size())
    throw DimensionError("run_experiment: theta_true has size " + std::to_string(theta_true->size()) +
                         ", the controller has " + std::to_string(theta.size()) + " parameters");
  const auto parameter_error = [&] {
    if (!know_theta) return std::numeric_limits<double>::quiet_NaN();
    return (controller.parameters() - *theta_true).norm() / theta_true->norm();
  };

  RunSummary run;
  run.name = o.run_name.empty() ? controller.name() : o.run_name;
  run.controller = controller.name();
  run.control_rate_hz = rate;
  run.log_rate_hz = o.log_rate_hz;
  run.joints = velocity_coordinate_names(model);

  detail::CsvWriter csv;
  std::string summary_path;
  if (!o.output_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.output_dir, error);
    if (error)
      throw Error("run_experiment: cannot create the output folder '" + o.output_dir + "': " + error.message());
    const std::string stem = (std::filesystem::path(o.output_dir) / run.name).string();
    run.csv_path = stem + ".csv";
    run.parameters_path = stem + "_parameters.csv";
    summary_path = stem + "_summary.json";
    write_parameters_csv(run.parameters_path, controller, theta_true);
    csv.open(run.csv_path);
    write_header(csv, nq, n, theta.size());
    csv.flush();
  }

  // The tick's measurement is copied: sim.q() and sim.qd() change with the step, before logging.
  Eigen::VectorXd q(nq), qd(n), q_d(nq), qd_d(n), qdd_d(n), e(n), ed(n), ff(n), fb(n), applied(n);
  reference.evaluate(0.0, q_d, qd_d, qdd_d);
  sim.reset(q_d, qd_d);

  detail::PhaseStatistics stats;
  std::string failure;  // why the run stopped early
  int phase = -1;
  long long rows = 0;
  const long long total = phase_begin[3];
  const long long rows_per_flush = std::max<long long>(1, std::llround(o.log_rate_hz));  // 1 s
  const long long progress_every = std::max<long long>(1, total / 200);
  const Clock::time_point run_start = Clock::now();
  long long k = 0;
  for (; k < total; ++k) {
    const double t = static_cast<double>(k) / rate;  // k / rate: 5.6, not 5600 * 0.001
    // Enter the phase of tick k (skipping empty ones), closing the one before.
    while (k >= phase_begin[phase + 1]) {
      if (stats.active()) run.phases.push_back(stats.finish(t, true, parameter_error()));
      ++phase;
      if (phase_begin[phase] < phase_begin[phase + 1]) stats.begin(kPhaseNames[phase], t, n);
      controller.set_learning(phase == 1);
    }

    q = sim.q();
    qd = sim.qd();
    reference.evaluate(t, q_d, qd_d, qdd_d);
    position_error(model, q, q_d, e);
    ed = qd - qd_d;
    Eigen::Index worst = 0;
    if (e.cwiseAbs().maxCoeff(&worst) > o.divergence_threshold) {
      failure = "|q - q_d| of " + run.joints[worst] + " is " + short_text(std::abs(e[worst])) +
                " > " + short_text(o.divergence_threshold);
      break;
    }

    Clock::time_point start = Clock::now();
    try {
      controller.compute(t, q, qd, q_d, qd_d, qdd_d);
      if (k == 0) {
        check_output_size("torque", controller.torque(), n);
        check_output_size("feedforward", controller.feedforward(), n);
        check_output_size("feedback", controller.feedback(), n);
      }
      fb = controller.feedback();
      if (phase == 0) {
        ff.setZero();
        applied = fb;
      } else {
        ff = controller.feedforward();
        applied = controller.torque();
      }
      if (!applied.allFinite()) {
        Eigen::Index j = 0;
        while (std::isfinite(applied[j])) ++j;
        failure = "the controller's torque on " + run.joints[j] + " is " + std::to_string(applied[j]);
      } else if (k == 0) {
        controller.learn(applied);  // no period before the first tick
      } else {
        controller.learn(sim.tau());
      }
    } catch (const DimensionError&) {
      throw;
    } catch (const Error& ex) {
      failure = std::string("the controller failed: ") + ex.what();
    }
    run.timing.controller += seconds_since(start);
    if (!failure.empty()) break;

    start = Clock::now();
    try {
      sim.step(applied);
    } catch (const Error& ex) {  // NonFiniteError, SimulationError
      failure = ex.what();
    }
    run.timing.simulation += seconds_since(start);
    if (!failure.empty()) break;

    if (k % log_every == 0) {
      start = Clock::now();
      stats.add(e, ed, fb, ff);
      csv.field(t);
      csv.field(kPhaseNames[phase]);
      for (const Eigen::VectorXd* v : {&q, &qd, &q_d, &qd_d, &e, &ed, &ff, &fb}) write_vector(csv, *v);
      write_vector(csv, sim.applied_torque());
      write_vector(csv, controller.parameters());
      csv.end_row();
      if (++rows % rows_per_flush == 0) csv.flush();
      run.timing.logging += seconds_since(start);
    }
    if (progress && k % progress_every == 0) progress(static_cast<double>(k) / static_cast<double>(total));
  }

  const double t_stop = static_cast<double>(k) / rate;
  run.completed = failure.empty();
  run.status = run.completed ? "completed" : "diverged at t = " + short_text(t_stop) + " s: " + failure;
  if (stats.active()) run.phases.push_back(stats.finish(t_stop, run.completed, parameter_error()));
  run.simulated_time = sim.time();
  run.timing.total = seconds_since(run_start);
  run.timing.real_time_factor = run.timing.total > 0.0 ? t_stop / run.timing.total : 0.0;
  csv.flush();
  if (!summary_path.empty()) write_summary_json(summary_path, {run});
  if (progress) progress(static_cast<double>(k) / static_cast<double>(total));
  return run;
}

}  // namespace ardl::sim
