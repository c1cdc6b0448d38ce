// Shared pieces of the ardl::sim tests: the LWR IV, a test controller, a CSV reader.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "ardl/ardl.hpp"
#include "ardl/control/controller.hpp"
#include "ardl/sim/sim.hpp"
#include "support/mujoco_oracle.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {

/// tests/data/mjcf/space_robot.xml: a free-flying satellite (free joint) with a two-hinge arm
/// and a spherical wrist (ball joint), in zero gravity, for the floating-base closed loops.
inline std::string space_robot_mjcf() { return std::string(ARDL_TEST_DATA_DIR) + "/mjcf/space_robot.xml"; }

inline Model lwr4() { return io::load_urdf(model_path("kuka_lwr4.urdf")); }
inline std::string lwr4_mjcf() { return model_path("kuka_lwr4.xml"); }

/// A fresh, empty folder for one test's files, removed at the end unless the test failed.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_((std::filesystem::temp_directory_path() /
               ("ardl_sim_" + name + "_" + std::to_string(::getpid())))
                  .string()) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }
  operator const std::string&() const { return path_; }

 private:
  std::string path_;
};

/// Sliding-variable PD (the interface's feedback -K_D (ed + Lambda e)) for the LWR IV, plus an
/// optional inverse-dynamics feed-forward at the reference. The gains respect the stability of
/// a 1 kHz sampled loop, K_D,i h / I_eff,i < 1 with I_eff,i = 1 / (M^-1)_ii at its smallest
/// (~7e-5 kg m^2 for joint 7; ~0.012 for joints 1 and 3 where q2 = 0 lines up their axes).
/// Its "parameters" move towards `target` while learning is on, so a test can see when the
/// experiment lets it learn. `tamper` may change the torque parts in compute().
class TestController : public control::Controller {
 public:
  TestController(const Model& model, const Eigen::VectorXd& theta_model, bool feedforward)
      : control::Controller(model, lwr4_gains(), "TestController"),
        ws_(model), theta_model_(theta_model), use_feedforward_(feedforward) {
    theta0_ = Eigen::VectorXd::Zero(4);
    target_ = Eigen::VectorXd::LinSpaced(4, 1.0, 4.0);
    for (int i = 0; i < 4; ++i) names_.push_back("p" + std::to_string(i) + (i == 2 ? ",comma" : ""));
    theta_ = theta0_;
  }

  std::string name() const override { return "test_pd"; }
  void reset() override {
    clear_tracking();
    theta_ = theta0_;
    learning_log.clear();
    learn_inputs.clear();
  }
  const Eigen::VectorXd& compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d) override {
    check_compute_arguments("TestController::compute", t, q, qd, q_d, qd_d, qdd_d);
    track(q, qd, q_d, qd_d, qdd_d);
    if (use_feedforward_)
      feedforward_ = inverse_dynamics(model_, ws_, q_d, qd_d, qdd_d, theta_model_);
    else
      feedforward_.setZero();
    if (tamper) tamper(t, feedforward_, feedback_);
    finish_compute();
    learning_log.push_back(learning());
    return torque_;
  }
  void learn(const Eigen::Ref<const Eigen::VectorXd>& tau) override {
    check_learn_argument("TestController::learn", tau);  // also checks compute() came first
    learn_inputs.push_back(tau);
    if (learning()) theta_ += 0.01 * (target_ - theta_);
    finish_learn();
  }
  const Eigen::VectorXd& parameters() const override { return theta_; }
  const std::vector<std::string>& parameter_names() const override { return names_; }

  const Eigen::VectorXd& target() const { return target_; }

  std::function<void(double, Eigen::VectorXd&, Eigen::VectorXd&)> tamper;
  std::vector<bool> learning_log;
  std::vector<Eigen::VectorXd> learn_inputs;

 private:
  static control::TrackingGains lwr4_gains() {
    Eigen::VectorXd kd(7);
    kd << 10, 40, 10, 20, 2, 1, 0.04;
    return {Eigen::VectorXd::Constant(7, 20.0), kd};
  }

  Workspace ws_;
  Eigen::VectorXd theta_model_, theta0_, target_, theta_;
  std::vector<std::string> names_;
  bool use_feedforward_;
};

/// A CSV file read back: header names and rows of fields (quoted fields unquoted).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(static_cast<std::size_t>(column(name))));
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

inline CsvTable read_csv(const std::string& path) {
  CsvTable t;
  std::ifstream is(path);
  EXPECT_TRUE(is.good()) << path;
  std::string line;
  if (std::getline(is, line)) t.header = split_csv_line(line);
  while (std::getline(is, line)) {
    t.rows.push_back(split_csv_line(line));
    EXPECT_EQ(t.rows.back().size(), t.header.size()) << path << " row " << t.rows.size();
  }
  return t;
}

/// The LWR IV experiment as `ardl demo` sets it up: base parameters of the inertial layout, the
/// demo's reference (amplitude 0.5 rad), one period of it sampled, K_D from a 20 rad/s bandwidth
/// (Lambda 10), mass-normalised adaptation gains at rate 1 and the demo's composite options.
struct LwrDemoSetup {
  Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  ParameterLayout layout = ParameterLayout::inertial(model);
  BaseParameters base = compute_base_parameters(model, layout);
  Eigen::VectorXd theta_true = base.project(layout.parameters(model));
  sim::FourierTrajectory reference{model, [] {
                                     sim::FourierTrajectoryOptions o;
                                     o.max_amplitude = 0.5;
                                     return o;
                                   }()};
  Eigen::MatrixXd q, qd, qdd;  // one period of the reference
  control::TrackingGains gains;

  LwrDemoSetup() {
    const int n = model.nv(), samples = 200;
    q.resize(n, samples), qd.resize(n, samples), qdd.resize(n, samples);
    for (int k = 0; k < samples; ++k) reference.evaluate(10.0 * k / samples, q.col(k), qd.col(k), qdd.col(k));
    gains = control::TrackingGains::uniform(n, 10.0, 1.0);
    gains.kd = control::inertia_scaled_feedback_gains(model, q, 20.0, 1e-3);
  }
  Eigen::VectorXd adaptation_gains() const {
    return control::mass_normalized_adaptation_gains(model, layout, base, q, qd, qdd, 1.0);
  }
  control::CompositeAdaptiveOptions composite_options() const {
    control::CompositeAdaptiveOptions o;
    o.p0_diagonal = adaptation_gains();
    o.lambda0 = 0.1;
    o.k0 = 10.0 * o.p0_diagonal.maxCoeff();
    return o;
  }
};

}  // namespace ardl::test
