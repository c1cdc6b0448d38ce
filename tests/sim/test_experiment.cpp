// The experiment protocol on a shortened schedule: CSV, summary, phases, divergence.
#include "ardl/control/computed_torque_controller.hpp"
#include "ardl/control/feedback_controller.hpp"
#include "sim_test_support.hpp"

#include <charconv>

namespace ardl::test {
namespace {

using sim::ExperimentOptions;
using sim::RunSummary;

/// The LWR IV with its damping and friction, a Fourier reference, and the test controller with
/// the true rigid-body model as feed-forward.
struct Rig {
  Model model = lwr4();
  sim::Simulation simulation{model, lwr4_mjcf()};
  sim::FourierTrajectory reference{model, [] {
                                     sim::FourierTrajectoryOptions o;
                                     o.period = 4.0;
                                     o.max_amplitude = 0.8;
                                     return o;
                                   }()};
  Eigen::VectorXd theta = MujocoOracle(lwr4_mjcf()).parameters_for(model);
  TestController controller{model, theta, true};
};

ExperimentOptions short_protocol(const std::string& dir) {
  ExperimentOptions o;
  o.feedback_end = 0.5;
  o.learning_end = 1.5;
  o.end = 2.0;
  o.output_dir = dir;
  return o;
}

std::string joined(const std::string& group, int n) {
  std::string s;
  for (int j = 0; j < n; ++j) s += "," + group + "_" + std::to_string(j);
  return s;
}

/// RMS and max of |column group| over the rows of one phase, per joint and overall.
struct Figures {
  Eigen::VectorXd rms, max;
  double rms_all = 0, max_all = 0;
};

Figures figures(const CsvTable& csv, const std::string& phase, const std::string& group, int n) {
  Figures f;
  f.rms = f.max = Eigen::VectorXd::Zero(n);
  int rows = 0;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    if (csv.rows[r][1] != phase) continue;
    ++rows;
    for (int j = 0; j < n; ++j) {
      const double x = csv.number(r, group + "_" + std::to_string(j));
      f.rms[j] += x * x;
      f.max[j] = std::max(f.max[j], std::abs(x));
    }
  }
  f.rms_all = std::sqrt(f.rms.sum() / (rows * n));
  f.rms = (f.rms / rows).cwiseSqrt();
  f.max_all = f.max.maxCoeff();
  return f;
}

void expect_same(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + b.cwiseAbs().maxCoeff())) << what;
}

/// Runs python3 on `code` with the summary file as argv[1]; true when it exits 0.
bool python_check(const std::string& code, const std::string& file) {
  const std::string script = file + ".check.py";
  std::ofstream(script) << code;
  return std::system((std::string(ARDL_SIM_TEST_PYTHON) + " " + script + " " + file).c_str()) == 0;
}

TEST(Experiment, ShortProtocolCsvAndSummary) {
  Rig s;
  const ScratchDir dir("protocol");
  const Eigen::VectorXd theta_true = s.controller.target();
  std::vector<double> progress;
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, short_protocol(dir),
                                             &theta_true, [&](double f) { progress.push_back(f); });
  EXPECT_EQ(run.status, "completed");
  EXPECT_TRUE(run.completed);
  EXPECT_EQ(run.name, "test_pd");
  EXPECT_NEAR(run.simulated_time, 2.0, 1e-9);
  ASSERT_EQ(run.phases.size(), 3u);
  const char* names[] = {"feedback", "learning", "frozen"};
  const int rows[] = {50, 100, 50};
  const double bounds[] = {0.0, 0.5, 1.5, 2.0};
  for (int p = 0; p < 3; ++p) {
    EXPECT_EQ(run.phases[p].name, names[p]);
    EXPECT_EQ(run.phases[p].rows, rows[p]);
    EXPECT_TRUE(run.phases[p].completed);
    EXPECT_NEAR(run.phases[p].start, bounds[p], 1e-12);
    EXPECT_NEAR(run.phases[p].end, bounds[p + 1], 1e-12);
  }

  // The columns, as documented.
  const CsvTable csv = read_csv(run.csv_path);
  std::string header = "t,phase";
  for (const char* g : {"q", "qd", "q_d", "qd_d", "e", "ed", "tau_ff", "tau_fb", "tau"}) header += joined(g, 7);
  header += joined("theta", 4);
  std::string got;
  for (const auto& h : csv.header) got += (got.empty() ? "" : ",") + h;
  EXPECT_EQ(got, header);
  ASSERT_EQ(csv.rows.size(), 200u);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const double t = csv.number(r, "t");
    EXPECT_NEAR(t, 0.01 * r, 1e-12);
    EXPECT_EQ(csv.rows[r][1], t < 0.5 - 1e-9 ? "feedback" : t < 1.5 - 1e-9 ? "learning" : "frozen");
    for (int j = 0; j < 7; ++j) {
      const std::string J = "_" + std::to_string(j);
      EXPECT_EQ(csv.number(r, "e" + J), csv.number(r, "q" + J) - csv.number(r, "q_d" + J));
      EXPECT_EQ(csv.number(r, "ed" + J), csv.number(r, "qd" + J) - csv.number(r, "qd_d" + J));
      const double ff = csv.number(r, "tau_ff" + J), fb = csv.number(r, "tau_fb" + J), tau = csv.number(r, "tau" + J);
      if (csv.rows[r][1] == "feedback") {
        EXPECT_EQ(ff, 0.0);  // the feedback-only window applies feedback only
        EXPECT_EQ(tau, fb);
      } else {
        EXPECT_NEAR(tau, ff + fb, 1e-12 * (1 + std::abs(ff)));
      }
    }
  }
  // The model's feed-forward was really there, and was not applied before 0.5 s.
  EXPECT_GT(run.phases[1].rms_feedforward_all, 1.0);
  // With the true rigid-body model as feed-forward, the feedback has little left to do.
  EXPECT_LT(run.phases[2].rms_feedback_all, 0.2 * run.phases[0].rms_feedback_all);
  EXPECT_LT(run.phases[2].max_position_error_all, 0.3);

  // Every figure of the summary, recomputed from the CSV.
  for (int p = 0; p < 3; ++p) {
    const auto& ph = run.phases[p];
    const Figures e = figures(csv, names[p], "e", 7), ed = figures(csv, names[p], "ed", 7),
                  fb = figures(csv, names[p], "tau_fb", 7), ff = figures(csv, names[p], "tau_ff", 7);
    expect_same(ph.rms_position_error, e.rms, "rms e");
    expect_same(ph.max_position_error, e.max, "max e");
    expect_same(ph.rms_velocity_error, ed.rms, "rms ed");
    expect_same(ph.max_velocity_error, ed.max, "max ed");
    expect_same(ph.rms_feedback, fb.rms, "rms fb");
    expect_same(ph.rms_feedforward, ff.rms, "rms ff");
    EXPECT_NEAR(ph.rms_position_error_all, e.rms_all, 1e-12 * e.rms_all);
    EXPECT_EQ(ph.max_position_error_all, e.max_all);
    EXPECT_NEAR(ph.rms_velocity_error_all, ed.rms_all, 1e-12 * ed.rms_all);
    EXPECT_EQ(ph.max_velocity_error_all, ed.max_all);
    EXPECT_NEAR(ph.rms_feedback_all, fb.rms_all, 1e-12 * fb.rms_all);
    EXPECT_NEAR(ph.rms_feedforward_all, ff.rms_all, 1e-12 * (1 + ff.rms_all));
  }

  // Learning only in the learning window: the parameters move there and nowhere else.
  const double initial_error = theta_true.norm() / theta_true.norm();
  EXPECT_DOUBLE_EQ(run.phases[0].parameter_error, initial_error);
  EXPECT_LT(run.phases[1].parameter_error, 1e-3);  // 1000 steps of 1 % towards the target
  EXPECT_EQ(run.phases[2].parameter_error, run.phases[1].parameter_error);
  const auto& log = s.controller.learning_log;
  ASSERT_EQ(log.size(), 2000u);
  for (std::size_t k = 0; k < log.size(); ++k) EXPECT_EQ(log[k], k >= 500 && k < 1500) << k;
  EXPECT_EQ(csv.number(0, "theta_3"), 0.0);
  EXPECT_NEAR(csv.number(199, "theta_3"), 4.0, 1e-3);

  // parameters.csv: index, (quoted) names, true values.
  const CsvTable params = read_csv(run.parameters_path);
  ASSERT_EQ(params.rows.size(), 4u);
  EXPECT_EQ(params.header, (std::vector<std::string>{"index", "name", "true_value"}));
  EXPECT_EQ(params.rows[2][1], "p2,comma");
  EXPECT_EQ(params.number(3, "true_value"), 4.0);

  // The run's summary.json: valid JSON (no NaN literal), the same figures.
  const std::string json = dir.path() + "/test_pd_summary.json";
  EXPECT_TRUE(python_check(R"(import json, sys
bad = lambda c: (_ for _ in ()).throw(ValueError(c))
d = json.load(open(sys.argv[1]), parse_constant=bad)
r = d["runs"][0]
assert r["status"] == "completed" and r["controller"] == "test_pd", r["status"]
assert [p["name"] for p in r["phases"]] == ["feedback", "learning", "frozen"]
assert len(r["joints"]) == 7 and r["timing"]["real_time_factor"] > 0
)", json));
  std::ifstream js(json);
  std::stringstream text;
  text << js.rdbuf();
  // Numbers are written as the shortest text that reads back as the same double.
  char number[32];
  const auto end = std::to_chars(number, number + sizeof(number), run.phases[2].rms_position_error_all).ptr;
  EXPECT_THAT(text.str(), ::testing::HasSubstr("\"rms_position_error\": " + std::string(number, end)));
  EXPECT_EQ(std::strtod(number, nullptr), run.phases[2].rms_position_error_all);

  EXPECT_GT(run.timing.simulation, 0.0);
  EXPECT_GT(run.timing.controller, 0.0);
  EXPECT_GT(run.timing.logging, 0.0);
  EXPECT_GE(run.timing.total, run.timing.simulation + run.timing.controller + run.timing.logging);
  EXPECT_GT(run.timing.real_time_factor, 0.0);
  ASSERT_GE(progress.size(), 100u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);
}

TEST(Experiment, LearnGetsTheTorqueOfTheLastPeriod) {
  Rig s;
  const ScratchDir dir("learn_input");
  ExperimentOptions o = short_protocol(dir);
  o.learning_end = o.end = 0.8;
  o.log_rate_hz = 1000;  // every tick
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, o);
  ASSERT_TRUE(run.completed) << run.status;
  const CsvTable csv = read_csv(run.csv_path);
  const auto& inputs = s.controller.learn_inputs;
  ASSERT_EQ(inputs.size(), 800u);
  ASSERT_EQ(csv.rows.size(), 800u);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const std::size_t row = k == 0 ? 0 : k - 1;  // the first tick learns from its own torque
    for (int j = 0; j < 7; ++j)
      ASSERT_EQ(inputs[k][j], csv.number(row, "tau_" + std::to_string(j))) << k << " " << j;
  }
  EXPECT_TRUE(std::isnan(run.phases[0].parameter_error));  // no theta_true given
}

TEST(Experiment, FeedForwardIsNotAppliedBeforeLearning) {
  // A feed-forward that would throw the arm away: harmless in the feedback-only window, fatal
  // at its end.
  Rig s;
  s.controller.tamper = [](double, Eigen::VectorXd& ff, Eigen::VectorXd&) { ff.setConstant(1e12); };
  const ScratchDir dir("feedforward");
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, short_protocol(dir));
  EXPECT_FALSE(run.completed);
  EXPECT_THAT(run.status, ::testing::StartsWith("diverged at t = 0.5 s: "));
  EXPECT_THAT(run.status, ::testing::HasSubstr("MuJoCo met a NaN, Inf or huge value"));
  ASSERT_EQ(run.phases.size(), 2u);
  EXPECT_TRUE(run.phases[0].completed);
  EXPECT_EQ(run.phases[0].rows, 50);
  EXPECT_LT(run.phases[0].max_position_error_all, 0.2);
  EXPECT_FALSE(run.phases[1].completed);
  EXPECT_EQ(run.phases[1].rows, 0);
  EXPECT_EQ(read_csv(run.csv_path).rows.size(), 50u);
  EXPECT_TRUE(python_check(R"(import json, sys
d = json.load(open(sys.argv[1]), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
r = d["runs"][0]
assert r["status"].startswith("diverged at t = 0.5 s") and not r["completed"]
assert [p["completed"] for p in r["phases"]] == [True, False]
assert r["phases"][1]["rms_position_error"] == [0] * 7 and r["phases"][0]["parameter_error"] is None
)", dir.path() + "/test_pd_summary.json"));
}

TEST(Experiment, NonFiniteTorqueStopsTheRun) {
  Rig s;
  s.controller.tamper = [](double t, Eigen::VectorXd&, Eigen::VectorXd& fb) {
    if (t >= 0.2995) fb[2] = std::nan("");
  };
  const ScratchDir dir("nan");
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, short_protocol(dir));
  EXPECT_EQ(run.status, "diverged at t = 0.3 s: the controller's torque on lwr_joint_3 is nan");
  ASSERT_EQ(run.phases.size(), 1u);
  EXPECT_FALSE(run.phases[0].completed);
  EXPECT_NEAR(run.phases[0].end, 0.3, 1e-12);
  EXPECT_EQ(run.phases[0].rows, 30);
  EXPECT_EQ(read_csv(run.csv_path).rows.size(), 30u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/test_pd_summary.json"));
}

TEST(Experiment, TrackingErrorAboveTheThresholdStopsTheRun) {
  Rig s;
  s.controller.tamper = [](double t, Eigen::VectorXd& ff, Eigen::VectorXd& fb) {
    if (t >= 0.5995) ff = fb = Eigen::VectorXd::Zero(7);  // the arm falls
  };
  const ScratchDir dir("threshold");
  ExperimentOptions o = short_protocol(dir);
  o.divergence_threshold = 0.2;
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, o);
  EXPECT_FALSE(run.completed);
  EXPECT_THAT(run.status, ::testing::MatchesRegex("diverged at t = 0\\.[6-9][0-9]* s: \\|q - q_d\\| of "
                                                  "lwr_joint_[0-9] is 0\\.2[0-9]* > 0\\.2"));
  ASSERT_EQ(run.phases.size(), 2u);
  EXPECT_LE(run.phases[1].max_position_error_all, 0.2);
}

TEST(Experiment, WithoutOutputFolderOnlyTheSummary) {
  Rig s;
  ExperimentOptions o = short_protocol("");
  o.feedback_end = 0.0;  // no feedback-only window
  o.run_name = "quiet";
  const RunSummary run = sim::run_experiment(s.simulation, s.controller, s.reference, o);
  EXPECT_TRUE(run.completed);
  EXPECT_EQ(run.name, "quiet");
  EXPECT_TRUE(run.csv_path.empty());
  ASSERT_EQ(run.phases.size(), 2u);
  EXPECT_EQ(run.phases[0].name, "learning");
  EXPECT_EQ(run.phases[0].rows, 150);
}

TEST(Experiment, BadOptions) {
  Rig s;
  ExperimentOptions o = short_protocol("");
  o.log_rate_hz = 300;  // does not divide 1000 Hz
  EXPECT_THROW(sim::run_experiment(s.simulation, s.controller, s.reference, o), InvalidArgumentError);
  o = short_protocol("");
  o.learning_end = 0.2;
  EXPECT_THROW(sim::run_experiment(s.simulation, s.controller, s.reference, o), InvalidArgumentError);
  o = short_protocol("");
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(sim::run_experiment(s.simulation, s.controller, s.reference, o, &wrong), DimensionError);
  const sim::FourierTrajectory other(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Zero(2, 1),
                                     Eigen::MatrixXd::Zero(2, 1), 1.0);
  EXPECT_THROW(sim::run_experiment(s.simulation, s.controller, other, o), DimensionError);
  // An output folder that cannot be made: an ardl::Error naming it, not std::filesystem's.
  o = short_protocol("/proc/ardl_cannot_write_here");
  try {
    sim::run_experiment(s.simulation, s.controller, s.reference, o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot create the output folder '/proc/ardl_cannot_write_here'"));
  }
}

TEST(Experiment, LibraryControllersRunTheProtocol) {
  // The library's feedback and computed-torque controllers (true base parameters) through the
  // same protocol, with the LWR gains of TestController; one summary.json for both.
  Rig s;
  const ScratchDir dir("library");
  const ParameterLayout layout = ParameterLayout::inertial(s.model);
  const BaseParameters base = compute_base_parameters(s.model, layout);
  const Eigen::VectorXd theta_b = base.project(s.theta);
  control::TrackingGains gains{Eigen::VectorXd::Constant(7, 20.0), Eigen::VectorXd(7)};
  gains.kd << 10, 40, 10, 20, 2, 1, 0.04;
  control::FeedbackController feedback(s.model, gains);
  control::ComputedTorqueController computed(s.model, layout, base, theta_b, gains);
  std::vector<RunSummary> runs;
  runs.push_back(sim::run_experiment(s.simulation, feedback, s.reference, short_protocol(dir), &theta_b));
  runs.push_back(sim::run_experiment(s.simulation, computed, s.reference, short_protocol(dir), &theta_b));
  for (const RunSummary& run : runs) {
    EXPECT_EQ(run.status, "completed") << run.name;
    ASSERT_EQ(run.phases.size(), 3u) << run.name;
  }
  EXPECT_EQ(runs[0].phases[2].rms_feedforward_all, 0.0);
  EXPECT_TRUE(std::isnan(runs[0].phases[2].parameter_error));  // no parameters
  EXPECT_EQ(runs[1].phases[2].parameter_error, 0.0);           // fixed, true
  // The feedback-only window is the same for both: the same simulation, feedback and reference.
  EXPECT_EQ(runs[0].phases[0].rms_position_error_all, runs[1].phases[0].rms_position_error_all);
  // The model-based feed-forward takes over from the feedback once applied.
  EXPECT_LT(runs[1].phases[2].rms_feedback_all, 0.2 * runs[0].phases[2].rms_feedback_all);
  EXPECT_EQ(read_csv(runs[1].parameters_path).rows.size(), static_cast<std::size_t>(base.size()));
  sim::write_summary_json(dir.path() + "/summary.json", runs);
  EXPECT_TRUE(python_check(R"(import json, sys
d = json.load(open(sys.argv[1]), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
assert [r["controller"] for r in d["runs"]] == ["feedback", "computed_torque"]
assert d["runs"][1]["phases"][2]["parameter_error"] == 0
)", dir.path() + "/summary.json"));
}

TEST(Experiment, SummaryOfSeveralRuns) {
  const ScratchDir dir("several");
  RunSummary a, b;
  a.name = "a\"quoted\"";
  a.status = "completed";
  a.completed = true;
  sim::PhaseSummary p;
  p.name = "feedback";
  p.rms_position_error = Eigen::VectorXd::Constant(2, 0.1);
  p.max_position_error = Eigen::VectorXd::Constant(2, std::numeric_limits<double>::infinity());
  a.phases.push_back(p);
  b.name = "b";
  b.status = "diverged at t = 1 s: x";
  sim::write_summary_json(dir.path() + "/summary.json", {a, b});
  EXPECT_TRUE(python_check(R"(import json, sys
d = json.load(open(sys.argv[1]), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
a, b = d["runs"]
assert a["name"] == 'a"quoted"' and b["name"] == "b" and b["phases"] == []
assert a["phases"][0]["rms_position_error"] == [0.1, 0.1]
assert a["phases"][0]["max_position_error"] == [None, None]
assert a["phases"][0]["parameter_error"] is None
)", dir.path() + "/summary.json"));
  EXPECT_THROW(sim::write_summary_json(dir.path() + "/no/such/folder/summary.json", {a}), Error);
}

}  // namespace
}  // namespace ardl::test
