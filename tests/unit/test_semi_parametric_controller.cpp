// SemiParametricController: the protocol around its residual model (what it is given, when),
// checked with stand-in residual models on the ARDL closed loop, where the plant is the model.
#include <memory>
#include <vector>

#include "ardl/control/semi_parametric_controller.hpp"
#include "support/control_fixture.hpp"

namespace ardl::test {
namespace {

/// A residual model that predicts a constant and records what learn() receives.
class RecordingResidual : public learning::ResidualModel {
 public:
  struct Sample {
    Eigen::VectorXd x, tau, theta, dtheta;
    Eigen::MatrixXd Y;
  };
  RecordingResidual(int nq, int nv, int parameters, double constant = 0.0)
      : nq_(nq), nv_(nv), parameters_(parameters), constant_(constant) {}

  std::string name() const override { return "recording"; }
  int inputs() const override { return nq_ + 2 * nv_; }
  int outputs() const override { return nv_; }
  int parameters() const override { return parameters_; }
  void predict(const learning::VectorRef& x, Eigen::Ref<Eigen::VectorXd> y) override {
    last_x = x;
    y.setConstant(constant_);
  }
  void learn(const learning::VectorRef& x, const learning::VectorRef& tau, const learning::MatrixRef& Y,
             const learning::VectorRef& theta, const learning::VectorRef& dtheta) override {
    samples.push_back({x, tau, theta, dtheta, Y});
  }
  void reset() override { samples.clear(); }
  std::size_t memory_bytes() const override { return 0; }

  std::vector<Sample> samples;
  Eigen::VectorXd last_x;

 private:
  int nq_, nv_, parameters_;
  double constant_;
};

std::unique_ptr<RecordingResidual> recording(const LwrControlSetup& s, double constant = 0.0) {
  return std::make_unique<RecordingResidual>(s.model.nq(), s.model.nv(), s.base.size(), constant);
}

control::SemiParametricOptions options(const LwrControlSetup& s) {
  control::SemiParametricOptions o;
  o.composite = s.composite_options();
  return o;
}

TEST(SemiParametricController, ZeroResidualGivesTheCompositeControllersTorques) {
  const auto& s = lwr_control_setup();
  control::CompositeAdaptiveController composite(s.model, s.layout, s.base, s.gains, s.composite_options());
  control::SemiParametricController sp(s.model, s.layout, s.base, s.gains, recording(s), options(s));
  ClosedLoop loop_c(s.model, s.reference), loop_sp(s.model, s.reference);
  std::vector<Eigen::VectorXd> torques, estimates;
  loop_c.run(composite, 400, [&](int, double) {
    torques.push_back(composite.torque());
    estimates.push_back(composite.parameters());
  });
  loop_sp.run(sp, 400, [&](int k, double) {
    ASSERT_EQ(sp.torque(), torques[static_cast<std::size_t>(k)]) << "tick " << k;
    ASSERT_EQ(sp.parameters(), estimates[static_cast<std::size_t>(k)]) << "tick " << k;
  });
  EXPECT_GT(sp.parameters().norm(), 0.0);
  EXPECT_EQ(sp.name(), "semi_parametric_recording");
}

TEST(SemiParametricController, EachSampleIsTheStateAndTorqueOfOnePeriod) {
  // The plant is the model integrated by semi-implicit Euler: tau_k = ID(q_k, qd_k, (qd_k+1 -
  // qd_k) / dt) exactly, so Y_b(x) theta_true must give each sample's torque back.
  const auto& s = lwr_control_setup();
  auto owned = recording(s);
  RecordingResidual& r = *owned;
  control::SemiParametricController sp(s.model, s.layout, s.base, s.gains, std::move(owned), options(s));
  ClosedLoop loop(s.model, s.reference);
  const Eigen::VectorXd theta0 = sp.parameters();
  loop.run(sp, 300);
  ASSERT_EQ(r.samples.size(), 299u);  // the first tick has no previous state
  Eigen::VectorXd dtheta_sum = Eigen::VectorXd::Zero(s.base.size());
  double worst = 0.0;
  for (const auto& smp : r.samples) {
    const Eigen::VectorXd predicted = smp.Y * s.theta_b;
    worst = std::max(worst, (predicted - smp.tau).norm() / std::max(1.0, smp.tau.norm()));
    dtheta_sum += smp.dtheta;
  }
  EXPECT_LT(worst, 1e-9);
  // The changes handed on add up to the whole change of the estimate (the first tick's with the
  // second tick's sample), and the last sample carries the current estimate.
  EXPECT_LT((dtheta_sum - (sp.parameters() - theta0)).norm(), 1e-12 * std::max(1.0, theta0.norm()));
  EXPECT_EQ(r.samples.back().theta, sp.parameters());
  EXPECT_GT(dtheta_sum.norm(), 0.0);
}

TEST(SemiParametricController, ResidualIsAddedToTheFeedforwardAtTheChosenInput) {
  const auto& s = lwr_control_setup();
  for (const auto input : {control::ResidualInput::Measured, control::ResidualInput::Desired}) {
    auto owned = recording(s, 0.25);
    RecordingResidual& r = *owned;
    control::SemiParametricOptions o = options(s);
    o.control_input = input;
    control::SemiParametricController sp(s.model, s.layout, s.base, s.gains, std::move(owned), o);
    ClosedLoop loop(s.model, s.reference);
    loop.run(sp, 50, [&](int, double) {
      const int n = s.model.nv();
      Eigen::VectorXd expected(3 * n);
      if (input == control::ResidualInput::Measured)
        expected << loop.q, loop.qd, sp.reference_acceleration();
      else
        expected << loop.q_d, loop.qd_d, loop.qdd_d;
      ASSERT_EQ(r.last_x, expected);
      EXPECT_EQ(sp.residual_prediction(), Eigen::VectorXd::Constant(n, 0.25));
      EXPECT_EQ(sp.torque(), sp.feedforward() + sp.feedback());
    });
  }
}

TEST(SemiParametricController, NothingIsLearnedWithLearningOffAndTheFirstTickAfterHasNoSample) {
  const auto& s = lwr_control_setup();
  auto owned = recording(s);
  RecordingResidual& r = *owned;
  control::SemiParametricController sp(s.model, s.layout, s.base, s.gains, std::move(owned), options(s));
  ClosedLoop loop(s.model, s.reference);
  sp.set_learning(false);
  const Eigen::VectorXd theta0 = sp.parameters();
  loop.run(sp, 20);
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(sp.parameters(), theta0);
  sp.set_learning(true);
  loop.run(sp, 5);
  EXPECT_EQ(r.samples.size(), 4u);
  sp.reset();
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(sp.parameters(), theta0);
}

TEST(SemiParametricController, SampleFilterLowPassesEverySignalOfTheSamplesAlike) {
  // A zero residual leaves the loops identical: the filtered samples must be the first-order
  // low-pass of the raw ones, started on the first.
  const auto& s = lwr_control_setup();
  auto raw_owned = recording(s), filtered_owned = recording(s);
  RecordingResidual &raw = *raw_owned, &filtered = *filtered_owned;
  control::SemiParametricOptions o = options(s);
  control::SemiParametricController c_raw(s.model, s.layout, s.base, s.gains, std::move(raw_owned), o);
  o.sample_cutoff_hz = 20.0;
  control::SemiParametricController c_filtered(s.model, s.layout, s.base, s.gains, std::move(filtered_owned), o);
  ClosedLoop loop_raw(s.model, s.reference), loop_filtered(s.model, s.reference);
  loop_raw.run(c_raw, 60);
  loop_filtered.run(c_filtered, 60);
  ASSERT_EQ(raw.samples.size(), filtered.samples.size());
  const double a = std::exp(-2.0 * M_PI * 20.0 * o.composite.dt);
  Eigen::VectorXd x = raw.samples[0].x, tau = raw.samples[0].tau;
  for (std::size_t k = 0; k < raw.samples.size(); ++k) {
    if (k > 0) {
      x = a * x + (1 - a) * raw.samples[k].x;
      tau = a * tau + (1 - a) * raw.samples[k].tau;
    }
    EXPECT_LT((filtered.samples[k].x - x).norm(), 1e-12 * x.norm()) << k;
    EXPECT_LT((filtered.samples[k].tau - tau).norm(), 1e-12 * std::max(1.0, tau.norm())) << k;
  }
  o.sample_cutoff_hz = -1.0;
  EXPECT_THROW(control::SemiParametricController(s.model, s.layout, s.base, s.gains, recording(s), o),
               InvalidArgumentError);
}

TEST(SemiParametricController, MismatchedResidualModelsAreRefused) {
  const auto& s = lwr_control_setup();
  const int nq = s.model.nq(), nv = s.model.nv(), b = s.base.size();
  EXPECT_THROW(control::SemiParametricController(s.model, s.layout, s.base, s.gains, nullptr), InvalidArgumentError);
  for (const auto& [inputs_nq, outputs, parameters] :
       {std::tuple{nq + 1, nv, b}, std::tuple{nq, nv + 1, b}, std::tuple{nq, nv, b - 1}}) {
    EXPECT_THROW(control::SemiParametricController(
                     s.model, s.layout, s.base, s.gains,
                     std::make_unique<RecordingResidual>(inputs_nq, outputs, parameters)),
                 InvalidArgumentError);
  }
  control::SemiParametricController sp(s.model, s.layout, s.base, s.gains, recording(s), options(s));
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(nv);
  EXPECT_THROW(sp.learn(z), InvalidArgumentError);  // no compute() yet
  EXPECT_THROW(sp.compute(0.0, Eigen::VectorXd::Zero(nv + 1), z, z, z, z), DimensionError);
}

TEST(RegressorCorrection, IsTheBaseRegressorTimesDthetaAndItsDerivatives) {
  // Friction columns too: the correction's qd-derivative includes the smooth Coulomb slope.
  const Model model = io::load_urdf(model_path("kuka_lwr4.urdf"));
  JointParameterOptions jo;
  jo.viscous = jo.coulomb = jo.armature = true;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(model, jo);
  const BaseParameters base = compute_base_parameters(model, layout);
  const control::RegressorCorrection correction = control::regressor_correction(model, layout, base);
  std::mt19937 rng(81);
  const int n = model.nv(), b = base.size();
  Workspace ws(model, layout);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = random_vector(rng, 3 * n), dtheta = random_vector(rng, b);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(layout.size());
    for (int i = 0; i < b; ++i) theta[base.independent_columns()[static_cast<std::size_t>(i)]] = dtheta[i];
    const auto h_of = [&](const Eigen::VectorXd& at) -> Eigen::VectorXd {
      return inverse_dynamics_regressor_times(model, ws, layout, at.head(n), at.segment(n, n), at.tail(n), theta);
    };
    Eigen::VectorXd h(n);
    Eigen::MatrixXd G(n, 3 * n);
    correction(x, dtheta, h, G);
    // h against Y_b dtheta formed explicitly.
    const Eigen::MatrixXd& Y = inverse_dynamics_regressor(model, ws, layout, x.head(n), x.segment(n, n), x.tail(n));
    Eigen::MatrixXd Y_b(n, b);
    for (int i = 0; i < b; ++i) Y_b.col(i) = Y.col(base.independent_columns()[static_cast<std::size_t>(i)]);
    EXPECT_LT((h - Y_b * dtheta).norm(), 1e-12 * std::max(1.0, h.norm()));
    const double step = 1e-6;
    for (int c = 0; c < 3 * n; ++c) {
      Eigen::VectorXd plus = x, minus = x;
      plus[c] += step;
      minus[c] -= step;
      const Eigen::VectorXd column = (h_of(plus) - h_of(minus)) / (2 * step);
      EXPECT_LT((G.col(c) - column).norm(), 1e-6 * std::max(1.0, column.norm())) << "column " << c;
    }
  }
  EXPECT_THROW(control::regressor_correction(model, ParameterLayout::inertial(model), base), InvalidArgumentError);
}

}  // namespace
}  // namespace ardl::test
