// `ardl identify`: the CSV reader's columns and refusals, and the whole command on data
// synthesised from the bundled LWR IV (torques from RNEA plus friction written by hand, not from
// the regressor the command uses): the base parameters recovered exactly with accelerations and
// to the filter's O(dt) without, and the identified URDF giving the data's torques back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ardl/ardl.hpp"
#include "apps/command_line_arguments.hpp"
#include "command_line.hpp"
#include "identify_command.hpp"
#include "trajectory_csv.hpp"

namespace ardl::test {
namespace {

using ::testing::HasSubstr;

const std::string kUrdf = std::string(ARDL_MODEL_DIR) + "/kuka_lwr4.urdf";
constexpr double kFv = 0.3, kFc = 0.2, kWidth = 0.01;

/// Samples of the LWR IV with torques tau = RNEA + Fv qd + Fc tanh(qd / width) (friction only
/// when asked): random states, or (smooth) a sum of sines sampled every dt.
struct Samples {
  Eigen::MatrixXd q, qd, qdd, tau;
  Eigen::VectorXd t;
};

Samples synthesise(const Model& model, int n, bool smooth, double dt, bool friction) {
  Workspace ws(model);
  const int nv = model.nv();
  Samples s{Eigen::MatrixXd(nv, n), Eigen::MatrixXd(nv, n), Eigen::MatrixXd(nv, n), Eigen::MatrixXd(nv, n),
            Eigen::VectorXd(n)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd amplitude(nv, 3), omega(nv, 3), phase(nv, 3);
  for (int j = 0; j < nv; ++j)
    for (int h = 0; h < 3; ++h) {
      amplitude(j, h) = 0.5 / (h + 1) * (0.6 + 0.4 * u(rng));
      omega(j, h) = 2.0 * M_PI * (0.2 + 0.1 * j + 0.35 * h);
      phase(j, h) = M_PI * u(rng);
    }
  for (int k = 0; k < n; ++k) {
    s.t[k] = k * dt;
    for (int j = 0; j < nv; ++j) {
      if (!smooth) {
        s.q(j, k) = 2.0 * u(rng);
        s.qd(j, k) = 1.5 * u(rng);
        s.qdd(j, k) = 3.0 * u(rng);
        continue;
      }
      s.q(j, k) = s.qd(j, k) = s.qdd(j, k) = 0.0;
      for (int h = 0; h < 3; ++h) {
        const double a = amplitude(j, h), w = omega(j, h), x = w * s.t[k] + phase(j, h);
        s.q(j, k) += a * std::sin(x);
        s.qd(j, k) += a * w * std::cos(x);
        s.qdd(j, k) -= a * w * w * std::sin(x);
      }
    }
    s.tau.col(k) = inverse_dynamics(model, ws, s.q.col(k), s.qd.col(k), s.qdd.col(k));
    if (friction)
      for (int j = 0; j < nv; ++j) s.tau(j, k) += kFv * s.qd(j, k) + kFc * std::tanh(s.qd(j, k) / kWidth);
  }
  return s;
}

/// A CSV with a time column, a text column the reader must ignore, q by joint name, qd by index,
/// qdd (if asked) and tau by name, columns in a mixed order.
std::string csv_text(const Model& model, const Samples& s, bool with_qdd) {
  std::ostringstream f;
  f.precision(17);
  const int nv = model.nv();
  f << "phase,t";
  for (int j = nv - 1; j >= 0; --j) f << ",tau_" << model.body(j).joint_name;
  for (int j = 0; j < nv; ++j) f << ",q_" << model.body(j).joint_name;
  for (int j = 0; j < nv; ++j) f << ",qd_" << j;
  if (with_qdd)
    for (int j = 0; j < nv; ++j) f << ",qdd_" << model.body(j).joint_name;
  f << "\n";
  for (Eigen::Index k = 0; k < s.q.cols(); ++k) {
    f << "\"learning, still\"," << s.t[k];
    for (int j = nv - 1; j >= 0; --j) f << ',' << s.tau(j, k);
    for (int j = 0; j < nv; ++j) f << ',' << s.q(j, k);
    for (int j = 0; j < nv; ++j) f << ',' << s.qd(j, k);
    if (with_qdd)
      for (int j = 0; j < nv; ++j) f << ',' << s.qdd(j, k);
    f << "\r\n";
  }
  return f.str();
}

class IdentifyCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("ardl_identify_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  app::IdentifyOptions options(const std::string& data) {
    app::IdentifyOptions o;
    o.data = data;
    o.model = kUrdf;
    o.output = (folder_ / "out").string();
    o.plots = false;
    o.quiet = true;
    return o;
  }
  nlohmann::json report() {
    std::ifstream f(folder_ / "out" / "identification.json");
    return nlohmann::json::parse(f);
  }
  /// The reported base parameters against the true ones: max |difference| / max |true|.
  double base_parameter_error(const Model& model, const ParameterLayout& layout, const Eigen::VectorXd& theta) {
    const BaseParameters base = compute_base_parameters(model, layout);
    const Eigen::VectorXd truth = base.project(theta);
    const nlohmann::json r = report();
    EXPECT_EQ(static_cast<int>(r["base_parameters"].size()), base.size());
    double error = 0.0;
    for (int k = 0; k < base.size(); ++k) {
      EXPECT_EQ(r["base_parameters"][k]["name"], base.names()[k]);
      error = std::max(error, std::abs(r["base_parameters"][k]["value"].get<double>() - truth[k]));
    }
    return error / truth.cwiseAbs().maxCoeff();
  }

  std::filesystem::path folder_;
  Model model_ = io::load_urdf(kUrdf);
};

TEST_F(IdentifyCommand, WithAccelerationsRecoversTheBaseParametersAndFrictionExactly) {
  const Samples s = synthesise(model_, 300, false, 1e-3, true);
  app::IdentifyOptions o = options(write("data.csv", csv_text(model_, s, true)));
  o.friction = true;
  o.coulomb_width = kWidth;
  ASSERT_EQ(app::run_identify(o), 0);
  JointParameterOptions jo;
  jo.viscous = jo.coulomb = true;
  jo.coulomb_width = kWidth;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(model_, jo);
  Eigen::VectorXd theta = layout.parameters(model_);
  for (int j = 0; j < model_.nv(); ++j) {
    theta[layout.joint_column(j, "Fv")] = kFv;
    theta[layout.joint_column(j, "Fc")] = kFc;
  }
  const double error = base_parameter_error(model_, layout, theta);
  std::printf("accelerations, friction: base-parameter error %.3g (relative to the largest)\n", error);
  EXPECT_LT(error, 1e-9);
  const nlohmann::json r = report();
  EXPECT_EQ(r["method"], "accelerations");
  EXPECT_EQ(r["samples"], 300);
  EXPECT_LT(r["residual_rms"].get<double>(), 1e-9);
  ASSERT_EQ(r["joints"].size(), 7u);
  EXPECT_EQ(r["joints"][2]["name"], model_.body(2).joint_name);

  // The identified URDF: physically consistent bodies whose torques are the data's.
  const Model identified = io::load_urdf((folder_ / "out" / "identified.urdf").string());
  ASSERT_EQ(identified.nv(), model_.nv());
  Workspace ws(identified);
  double worst = 0.0, scale = 0.0;
  for (Eigen::Index k = 0; k < s.q.cols(); ++k) {
    Eigen::VectorXd tau = inverse_dynamics(identified, ws, s.q.col(k), s.qd.col(k), s.qdd.col(k));
    for (int j = 0; j < identified.nv(); ++j) {
      const JointDynamics& d = identified.body(j).dynamics;
      tau[j] += d.damping * s.qd(j, k) + d.friction * std::tanh(s.qd(j, k) / kWidth);
    }
    worst = std::max(worst, (tau - s.tau.col(k)).cwiseAbs().maxCoeff());
    scale = std::max(scale, s.tau.col(k).cwiseAbs().maxCoeff());
  }
  for (int i = 0; i < identified.num_bodies(); ++i)
    EXPECT_TRUE(is_physically_consistent(identified.parameters().segment<10>(10 * i))) << i;
  std::printf("identified URDF: max torque error %.3g N m of %.3g N m\n", worst, scale);
  EXPECT_LT(worst, 1e-4 * scale);
  EXPECT_TRUE(std::filesystem::exists(folder_ / "out" / "fit.csv"));
}

TEST_F(IdentifyCommand, WithoutAccelerationsUsesTheFilteredRegressor) {
  const double dt = 1e-3;
  const Samples s = synthesise(model_, 6000, true, dt, false);
  app::IdentifyOptions o = options(write("data.csv", csv_text(model_, s, false)));
  o.physical = false;
  ASSERT_EQ(app::run_identify(o), 0);
  const nlohmann::json r = report();
  EXPECT_EQ(r["method"], "filtered");
  EXPECT_NEAR(r["dt"].get<double>(), dt, 1e-12);
  const ParameterLayout layout = ParameterLayout::inertial(model_);
  const double error = base_parameter_error(model_, layout, layout.parameters(model_));
  std::printf("filtered (dt = 1 ms, 5 Hz): base-parameter error %.3g (relative to the largest)\n", error);
  // The filter integrates the momentum by a first-order hold: an O(dt) error.
  EXPECT_LT(error, 1e-2);
  EXPECT_FALSE(std::filesystem::exists(folder_ / "out" / "identified.urdf"));
}

TEST_F(IdentifyCommand, DataThatDoNotExciteTheRobotAreRefusedWithTheRank) {
  Samples s = synthesise(model_, 200, false, 1e-3, false);
  // Held at one posture: the torques (gravity alone) determine at most 7 combinations.
  for (Eigen::Index k = 0; k < s.q.cols(); ++k) s.q.col(k) = s.q.col(0);
  s.qd.setZero();
  s.qdd.setZero();
  Workspace ws(model_);
  for (Eigen::Index k = 0; k < s.q.cols(); ++k)
    s.tau.col(k) = inverse_dynamics(model_, ws, s.q.col(k), s.qd.col(k), s.qdd.col(k));
  const app::IdentifyOptions o = options(write("data.csv", csv_text(model_, s, true)));
  try {
    app::run_identify(o);
    FAIL() << "no error";
  } catch (const InvalidArgumentError& e) {
    EXPECT_THAT(e.what(), HasSubstr("rank"));
  }
}

TEST_F(IdentifyCommand, NonUniformSamplingIsRefusedOnTheFilteredPath) {
  Samples s = synthesise(model_, 400, true, 1e-3, false);
  s.t[100] += 3e-4;
  const app::IdentifyOptions o = options(write("data.csv", csv_text(model_, s, false)));
  try {
    app::run_identify(o);
    FAIL() << "no error";
  } catch (const InvalidArgumentError& e) {
    EXPECT_THAT(e.what(), HasSubstr("row 102"));
    EXPECT_THAT(e.what(), HasSubstr("uniform sampling"));
  }
}

/// parse_trajectory_csv's message for `text`, which it must refuse.
std::string refusal(const Model& model, const std::string& text) {
  try {
    app::parse_trajectory_csv(text, "data.csv", model);
  } catch (const InvalidArgumentError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return {};
}

/// A header of the LWR IV's q, qd, tau columns by index, and `rows` rows of zeros.
std::string by_index(int rows, const std::string& extra_header = "", const std::string& extra_field = "") {
  std::string header, row;
  for (const char* g : {"q", "qd", "tau"})
    for (int j = 0; j < 7; ++j) {
      header += std::string(header.empty() ? "" : ",") + g + "_" + std::to_string(j);
      row += std::string(row.empty() ? "" : ",") + "0";
    }
  std::string text = header + extra_header + "\n";
  for (int k = 0; k < rows; ++k) text += row + extra_field + "\n";
  return text;
}

TEST(TrajectoryCsv, ReadsColumnsByNameOrIndex) {
  const Model model = io::load_urdf(kUrdf);
  const app::TrajectoryCsv c = app::parse_trajectory_csv(by_index(3, ",t", ",0.5"), "data.csv", model);
  EXPECT_EQ(c.data.q.rows(), 7);
  EXPECT_EQ(c.data.q.cols(), 3);
  EXPECT_FALSE(c.has_qdd);
  ASSERT_EQ(c.t.size(), 3);
  EXPECT_EQ(c.t[2], 0.5);
  // A joint named in the header by name.
  std::string text = by_index(1);
  const std::string name = "q_" + model.body(0).joint_name;
  text.replace(0, 3, name);
  text.replace(text.find("\n0,") + 1, 1, "1.25");
  EXPECT_EQ(app::parse_trajectory_csv(text, "data.csv", model).data.q(0, 0), 1.25);
}

TEST(TrajectoryCsv, RefusalsNameTheRowAndColumn) {
  const Model model = io::load_urdf(kUrdf);
  const std::string joint3 = model.body(3).joint_name;
  EXPECT_THAT(refusal(model, ""), HasSubstr("data.csv: no header row"));
  EXPECT_THAT(refusal(model, by_index(0)), HasSubstr("no data rows"));
  std::string missing = by_index(2);
  missing.replace(missing.find("tau_3"), 5, "tau_x");
  EXPECT_THAT(refusal(model, missing), HasSubstr("no column 'tau_" + joint3 + "' (or 'tau_3')"));
  EXPECT_THAT(refusal(model, by_index(2, ",q_0", ",0")), HasSubstr("column 'q_0' appears twice"));
  std::string both = by_index(2, ",q_" + model.body(0).joint_name, ",0");
  EXPECT_THAT(refusal(model, both), HasSubstr("both name joint 0"));
  EXPECT_THAT(refusal(model, by_index(2, ",qdd_0", ",0")), HasSubstr("qdd columns for 1 of 7 joints only"));
  std::string nan = by_index(3);
  nan.replace(nan.rfind("\n0,", nan.size() - 2) + 1, 1, "nan");
  EXPECT_THAT(refusal(model, nan), HasSubstr("row 4: column 'q_0' (1): not finite: 'nan'"));
  std::string text = by_index(2);
  text.replace(text.rfind(",0\n"), 2, ",abc");
  EXPECT_THAT(refusal(model, text), HasSubstr("row 3: column 'tau_6' (21): not a number: 'abc'"));
  std::string short_row = by_index(2);
  short_row.replace(short_row.rfind(",0\n"), 3, "\n");
  EXPECT_THAT(refusal(model, short_row), HasSubstr("row 3: has 20 fields, the header 21"));
  EXPECT_THAT(refusal(model, by_index(1) + "\"0,0\n"), HasSubstr("malformed CSV"));
  // Text in a column nobody reads is fine.
  EXPECT_NO_THROW(app::parse_trajectory_csv(by_index(2, ",note", ",\"a, b\""), "data.csv", model));
}

TEST(IdentifyCommandLine, OptionsAndRefusals) {
  const std::string csv = std::string(ARDL_MODEL_DIR) + "/kuka_lwr4.urdf";  // any existing file
  const Arguments a("identify\n" + csv + "\n--friction\n--cutoff\n2.5\n--weighted\n--no-physical");
  const app::CommandLine c = app::parse_command_line(a.argc(), a.argv());
  ASSERT_EQ(c.command, app::CommandLine::Command::Identify);
  EXPECT_EQ(c.identify.data, csv);
  EXPECT_TRUE(c.identify.friction);
  EXPECT_EQ(c.identify.cutoff_hz, 2.5);
  EXPECT_TRUE(c.identify.weighted);
  EXPECT_FALSE(c.identify.physical);
  EXPECT_THAT(c.identify.model, HasSubstr("kuka_lwr4.urdf"));
  for (const std::string& lines : {std::string("identify"), std::string("identify\n/no/such.csv"),
                                    "identify\n" + csv + "\n--cutoff\n-1"}) {
    const Arguments b(lines);
    const app::CommandLine r = app::parse_command_line(b.argc(), b.argv());
    EXPECT_EQ(r.command, app::CommandLine::Command::None) << lines;
    EXPECT_EQ(r.exit_code, 2) << lines;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace ardl::test
