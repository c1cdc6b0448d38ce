// The adaptive controllers in closed loop with MuJoCo on a shortened protocol of the paper's
// experiment (feedback only 0-2 s, learning 2-26 s, frozen 26-30 s), gains designed as `ardl
// demo` designs them: tracking and feedback effort improve, and without MuJoCo's joint damping
// and friction loss (the effects a rigid-body model cannot represent) composite adaptation
// identifies the base parameters.
#include <ardl/sim/experiment.hpp>

#include "sim_test_support.hpp"

namespace ardl::test {
namespace {

struct Setup : LwrDemoSetup {
  std::unique_ptr<control::Controller> direct() const {
    control::DirectAdaptiveOptions o;
    o.gamma_diagonal = adaptation_gains();
    return std::make_unique<control::DirectAdaptiveController>(model, layout, base, gains, o);
  }
  std::unique_ptr<control::Controller> composite() const {
    return std::make_unique<control::CompositeAdaptiveController>(model, layout, base, gains, composite_options());
  }
  sim::RunSummary run(control::Controller& c, bool friction) const {
    sim::SimulationOptions so;
    so.joint_damping = so.joint_friction = friction;
    sim::Simulation simulation(model, model_path("kuka_lwr4.xml"), so);
    sim::ExperimentOptions eo;
    eo.feedback_end = 2.0;
    eo.learning_end = 26.0;
    eo.end = 30.0;
    return sim::run_experiment(simulation, c, reference, eo, &theta_true);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

TEST(AdaptiveControlInMujoco, FeedbackEffortAndTrackingImproveWithFriction) {
  std::vector<std::unique_ptr<control::Controller>> controllers;
  controllers.push_back(setup().direct());
  controllers.push_back(setup().composite());
  for (auto& controller : controllers) {
    const sim::RunSummary r = setup().run(*controller, true);
    ASSERT_TRUE(r.completed) << r.status;
    const sim::PhaseSummary& first = r.phases.front();
    const sim::PhaseSummary& last = r.phases.back();
    EXPECT_EQ(last.name, "frozen");
    // Composite adaptation learns faster than direct adaptation (24 s of learning here).
    const double factor = r.controller == "composite_adaptive" ? 0.2 : 0.5;
    EXPECT_LT(last.rms_feedback_all, factor * first.rms_feedback_all) << r.controller;
    EXPECT_LT(last.rms_position_error_all, first.rms_position_error_all) << r.controller;
    // The gravity-loaded shoulder (joint 2) tracks far better once the model is learned.
    EXPECT_LT(last.rms_position_error[1], factor * first.rms_position_error[1]) << r.controller;
  }
}

TEST(AdaptiveControlInMujoco, CompositeIdentifiesTheBaseParametersWithoutFriction) {
  const auto controller = setup().composite();
  const sim::RunSummary r = setup().run(*controller, false);
  ASSERT_TRUE(r.completed) << r.status;
  EXPECT_NEAR(r.phases.front().parameter_error, 1.0, 1e-12);  // starts from zero
  EXPECT_LT(r.phases.back().parameter_error, 0.1);             // at least 10x lower
  EXPECT_LT(r.phases.back().rms_feedback_all, 0.05 * r.phases.front().rms_feedback_all);
  const auto* composite = dynamic_cast<const control::CompositeAdaptiveController*>(controller.get());
  ASSERT_NE(composite, nullptr);
  EXPECT_LE(composite->gain_norm(), 10.0 * setup().adaptation_gains().maxCoeff() * (1 + 1e-9));
}

TEST(AdaptiveControlInMujoco, DirectAdaptationStaysBoundedWithoutFriction) {
  const auto controller = setup().direct();
  const sim::RunSummary r = setup().run(*controller, false);
  ASSERT_TRUE(r.completed) << r.status;
  // The Lyapunov function s'Ms/2 + err' Gamma^-1 err/2 starts at err(0)' Gamma^-1 err(0)/2 (the
  // run starts on the reference, s = 0) and does not grow, so the Gamma^-1-weighted parameter
  // error stays below its start. The plain relative error is not bounded by 1 in that way (it
  // ends at about 1.0 here, just below or above depending on the last bits of libm and the
  // compiler); it must only stay bounded.
  const Eigen::VectorXd gamma = setup().adaptation_gains();
  const Eigen::VectorXd error = controller->parameters() - setup().theta_true;
  const double weighted = std::sqrt((error.array().square() / gamma.array()).sum() /
                                    (setup().theta_true.array().square() / gamma.array()).sum());
  std::printf("[ direct, no friction ] parameter error: Gamma^-1-weighted %.3f, plain %.3f (start 1)\n",
              weighted, r.phases.back().parameter_error);
  EXPECT_LT(weighted, 1.0);
  EXPECT_LT(r.phases.back().parameter_error, 1.5);
  EXPECT_LT(r.phases.back().rms_feedback_all, 0.3 * r.phases.front().rms_feedback_all);
}

}  // namespace
}  // namespace ardl::test
