// The semi-parametric controllers in closed loop with MuJoCo, joint damping and friction loss on
// (what a rigid-body model cannot represent), on a shortened protocol of the paper's experiment
// (feedback only 0-2 s, learning 2-26 s, frozen 26-30 s) with the gains `ardl demo` designs: in
// the frozen window they track better and need less feedback than composite adaptation alone
// (the paper's finding, §4.1.3-4.1.4), and worse without the consistency transform. The Gaussian
// mixture runs the paper's whole protocol (16 / 96 / 112 s).
#include <ardl/control/regressor_correction.hpp>
#include <ardl/learning/semi_parametric_gaussian_mixture.hpp>
#include <ardl/learning/semi_parametric_rbf_network.hpp>
#include <ardl/sim/experiment.hpp>

#include <iostream>

#include "sim_test_support.hpp"

namespace ardl::test {
namespace {

struct Setup : LwrDemoSetup {
  /// Each input's range along the reference, widened by half of it on either side.
  void input_box(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
    const Eigen::Index n = q.rows();
    lower.resize(3 * n), upper.resize(3 * n);
    const Eigen::MatrixXd* parts[3] = {&q, &qd, &qdd};
    for (int part = 0; part < 3; ++part) {
      const Eigen::VectorXd lo = parts[part]->rowwise().minCoeff(), hi = parts[part]->rowwise().maxCoeff();
      lower.segment(part * n, n) = lo - 0.5 * (hi - lo);
      upper.segment(part * n, n) = hi + 0.5 * (hi - lo);
    }
  }
  std::unique_ptr<control::Controller> semi_parametric_rbf(bool consistency) const {
    learning::RbfNetworkOptions r;
    input_box(r.input_lower, r.input_upper);
    r.outputs = model.nv();
    r.basis_count = 256;
    r.p0 = 1.0;
    control::SemiParametricOptions o;
    o.composite = composite_options();
    o.control_input = control::ResidualInput::Desired;
    return std::make_unique<control::SemiParametricController>(
        model, layout, base, gains, std::make_unique<learning::SemiParametricRbfNetwork>(r, base.size(), consistency), o);
  }
  std::unique_ptr<control::Controller> semi_parametric_gmm(bool consistency) const {
    const int n = model.nv();
    learning::IncrementalGaussianMixtureOptions g;
    g.inputs = 3 * n;
    g.outputs = n;
    Eigen::VectorXd lower, upper;
    input_box(lower, upper);
    g.range.resize(4 * n);
    g.range.head(3 * n) = upper - lower;
    // A tenth of each joint's torque range along the reference, as ardl demo scales it.
    Workspace ws(model);
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, 1e300), hi = -lo;
    for (Eigen::Index k = 0; k < q.cols(); ++k) {
      const Eigen::VectorXd& tau = inverse_dynamics(model, ws, q.col(k), qd.col(k), qdd.col(k));
      lo = lo.cwiseMin(tau), hi = hi.cwiseMax(tau);
    }
    g.range.tail(n) = (0.1 * (hi - lo)).cwiseMax(0.01);
    g.delta = 0.2;  // as ardl demo sets it
    learning::SemiParametricGaussianMixtureOptions gs;
    gs.consistency = consistency;
    control::SemiParametricOptions o;
    o.composite = composite_options();
    o.control_input = control::ResidualInput::Desired;
    return std::make_unique<control::SemiParametricController>(
        model, layout, base, gains,
        std::make_unique<learning::SemiParametricGaussianMixture>(
            g, base.size(), control::regressor_correction(model, layout, base), gs),
        o);
  }
  /// The shortened protocol, or the paper's (16 / 96 / 112 s) with `full`.
  sim::RunSummary run(control::Controller& c, bool full = false) const {
    sim::Simulation simulation(model, model_path("kuka_lwr4.xml"));  // damping and friction loss on
    sim::ExperimentOptions eo;
    eo.feedback_end = full ? 16.0 : 2.0;
    eo.learning_end = full ? 96.0 : 26.0;
    eo.end = full ? 112.0 : 30.0;
    return sim::run_experiment(simulation, c, reference, eo);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

const sim::RunSummary& composite_run(bool full) {
  static const sim::RunSummary short_run = [] {
    control::CompositeAdaptiveController c(setup().model, setup().layout, setup().base, setup().gains,
                                           setup().composite_options());
    return setup().run(c, false);
  }();
  static const sim::RunSummary full_run = [] {
    control::CompositeAdaptiveController c(setup().model, setup().layout, setup().base, setup().gains,
                                           setup().composite_options());
    return setup().run(c, true);
  }();
  return full ? full_run : short_run;
}

/// The frozen-window figures of a semi-parametric controller with and without the consistency
/// transform against composite adaptation, printed and checked (at most `factor` of its errors;
/// where `consistency_shows`, without the transform a larger tracking error and feedback torque).
void compare(const char* what, control::Controller& with, control::Controller& without, double factor,
             bool full, bool consistency_shows) {
  const sim::RunSummary& composite = composite_run(full);
  ASSERT_TRUE(composite.completed) << composite.status;
  const sim::RunSummary consistent = setup().run(with, full), inconsistent = setup().run(without, full);
  ASSERT_TRUE(consistent.completed) << consistent.status;
  const sim::PhaseSummary &c = composite.phases.back(), &sp = consistent.phases.back();
  ASSERT_EQ(sp.name, "frozen");
  std::cout << "frozen window, RMS |e| [rad] / RMS tau_fb [N m]: composite " << c.rms_position_error_all << " / "
            << c.rms_feedback_all << ", " << what << " " << sp.rms_position_error_all << " / "
            << sp.rms_feedback_all;
  if (inconsistent.completed)
    std::cout << ", without the consistency transform " << inconsistent.phases.back().rms_position_error_all
              << " / " << inconsistent.phases.back().rms_feedback_all;
  else
    std::cout << ", without the consistency transform: " << inconsistent.status;
  std::cout << "\n";
  EXPECT_LT(sp.rms_feedback_all, factor * c.rms_feedback_all);
  EXPECT_LT(sp.rms_position_error_all, factor * c.rms_position_error_all);
  if (!inconsistent.completed) return;
  const sim::PhaseSummary& uncorrected = inconsistent.phases.back();
  // Without the transform the residual model keeps what it learned for the old theta: worse
  // tracking and more feedback. The mixture's closed-loop figures, with and without it, move
  // either way with rounding-level changes of its inputs (docs/adaptive_control.md: a change in
  // the last bits of the adaptation direction W^T R e doubles its frozen RMS error, 0.013 ->
  // 0.029 rad, and puts the run without the transform below it), so for the mixture the transform is checked
  // where it is exact, in the unit tests (test_gaussian_mixture.cpp: ConsistencyTransform.*,
  // SemiParametricGaussianMixture.ConsistencyEqualsRetrainingWithTheFinalTheta).
  if (!consistency_shows) return;
  EXPECT_GT(uncorrected.rms_feedback_all, sp.rms_feedback_all);
  EXPECT_GT(uncorrected.rms_position_error_all, sp.rms_position_error_all);
}

TEST(SemiParametricInMujoco, RbfNetworkTracksBetterThanCompositeAdaptationWithFriction) {
  const auto with = setup().semi_parametric_rbf(true), without = setup().semi_parametric_rbf(false);
  compare("semi-parametric RBF network", *with, *without, 0.5, false, true);
}

// The mixture on the paper's whole protocol (80 s of learning), as `ardl demo` runs it: its runs
// are sensitive to small changes (docs/adaptive_control.md), and 24 s of learning is not enough
// for it to settle.
TEST(SemiParametricInMujoco, GaussianMixtureTracksBetterThanCompositeAdaptationWithFriction) {
  const auto with = setup().semi_parametric_gmm(true), without = setup().semi_parametric_gmm(false);
  compare("semi-parametric Gaussian mixture", *with, *without, 0.9, true, false);
}

}  // namespace
}  // namespace ardl::test
