// Closed-loop behaviour of the controllers on the LWR IV (docs/algorithms.md §5): the model integrated
// with ARDL's own forward dynamics at 1 kHz, no friction (support/closed_loop.hpp).
#include <Eigen/Eigenvalues>

#include "support/closed_loop.hpp"
#include "support/control_fixture.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using control::CompositeAdaptiveController;
using control::CompositeAdaptiveOptions;
using control::ComputedTorqueController;
using control::DirectAdaptiveController;
using control::DirectAdaptiveOptions;
using control::FeedbackController;

/// max_k |e_k| over ticks from `from` on.
double worst_tracking_error(control::Controller& c, const LwrControlSetup& r, double dt, int steps,
                            int from = 0) {
  ClosedLoop loop(r.model, r.reference, dt);
  double worst = 0.0;
  loop.run(c, steps, [&](int k, double) {
    if (k >= from) worst = std::max(worst, c.position_error().cwiseAbs().maxCoeff());
  });
  return worst;
}

TEST(ControlClosedLoop, ComputedTorqueWithTrueParametersTracksToIntegrationError) {
  const LwrControlSetup& r = lwr_control_setup();
  ComputedTorqueController ct(r.model, r.layout, r.base, r.theta_b, r.gains);
  const double at_1khz = worst_tracking_error(ct, r, 1e-3, 5000);
  ct.reset();
  const double at_2khz = worst_tracking_error(ct, r, 0.5e-3, 10000);
  EXPECT_LT(at_1khz, 1e-3);
  // The remaining error comes from the discretisation: first order in the period.
  EXPECT_NEAR(at_1khz / at_2khz, 2.0, 0.5) << at_1khz << " " << at_2khz;
  EXPECT_EQ(ct.parameters(), r.theta_b);
  EXPECT_EQ(ct.parameter_names(), r.base.names());

  // Feedback alone sags under gravity: a large error long after the start.
  FeedbackController fb(r.model, r.gains);
  const double feedback_only = worst_tracking_error(fb, r, 1e-3, 5000, 2000);
  EXPECT_GT(feedback_only, 0.05);
  EXPECT_GT(feedback_only, 100.0 * at_1khz);
  EXPECT_TRUE(fb.feedforward().isZero());
  EXPECT_TRUE(fb.parameters().size() == 0 && fb.parameter_names().empty());
}

TEST(ControlClosedLoop, DirectAdaptationLyapunovFunctionDoesNotIncrease) {
  const LwrControlSetup& r = lwr_control_setup();
  DirectAdaptiveController c(r.model, r.layout, r.base, r.gains, r.direct_options());
  ClosedLoop loop(r.model, r.reference);
  Workspace ws(r.model);
  const int steps = 20000, window = 2000;
  double lowest = 1e300, worst_rise = 0.0, first = 0.0, last = 0.0, v0 = 0.0;
  loop.run(c, steps, [&](int k, double) {
    // V with the estimate the plant moves under (the one compute() used): s^T M s / 2 +
    // theta_err^T Gamma^{-1} theta_err / 2 at the state of this tick.
    const Eigen::VectorXd& s = c.sliding_variable();
    const Eigen::VectorXd err = c.parameters() - r.theta_b;
    const double V = 0.5 * s.dot(mass_matrix(r.model, ws, loop.q) * s) +
                     0.5 * err.dot(err.cwiseQuotient(c.adaptation_gain()));
    if (k == 0) v0 = V;
    lowest = std::min(lowest, V);
    worst_rise = std::max(worst_rise, V - lowest);
    const double e2 = c.position_error().squaredNorm();
    if (k < window) first += e2;
    if (k >= steps - window) last += e2;
  });
  // No rise beyond the O(dt) of the discrete law (none at all on this run).
  EXPECT_LE(worst_rise, 1e-3 * v0) << "V(0) = " << v0;
  EXPECT_LT(lowest, 0.8 * v0);
  EXPECT_LT(last, 0.1 * first) << "rms first " << std::sqrt(first / window) << ", last "
                               << std::sqrt(last / window);
}

TEST(ControlClosedLoop, CompositeAdaptationConvergesWithBoundedGain) {
  const LwrControlSetup& r = lwr_control_setup();
  CompositeAdaptiveOptions o = r.composite_options();
  o.lambda0 = 20.0;  // fast forgetting: the gain runs up to its bound k0 within the run
  o.k0 = 1.5 * o.p0_diagonal.maxCoeff();
  CompositeAdaptiveController c(r.model, r.layout, r.base, r.gains, o);
  ClosedLoop loop(r.model, r.reference);
  const double initial = (c.parameters() - r.theta_b).norm() / r.theta_b.norm();
  double worst_norm = 0.0, worst_estimate = 0.0;
  loop.run(c, 10000, [&](int k, double) {
    worst_estimate = std::max(worst_estimate, c.gain_norm());
    if (k % 20 == 0) {
      const Eigen::MatrixXd& P = c.gain();
      ASSERT_EQ(P, P.transpose());  // symmetrised every step
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P, Eigen::EigenvaluesOnly);
      ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0) << "tick " << k;
      worst_norm = std::max(worst_norm, eig.eigenvalues().maxCoeff());
    }
  });
  const double final_error = (c.parameters() - r.theta_b).norm() / r.theta_b.norm();
  EXPECT_DOUBLE_EQ(initial, 1.0);  // from zero
  EXPECT_LT(final_error, 0.1 * initial);
  EXPECT_LE(worst_norm, o.k0);
  EXPECT_LE(worst_estimate, o.k0);
  EXPECT_GT(worst_norm, 0.9 * o.k0);  // the bound was reached, not just respected
  // Converged: the filtered prediction error is small against the filtered torque.
  EXPECT_LT(c.prediction_error().norm(),
            0.05 * c.filtered_regressor().filtered_torque().norm());
}

TEST(ControlClosedLoop, CompositeArdlListingVariantAlsoConverges) {
  const LwrControlSetup& r = lwr_control_setup();
  CompositeAdaptiveOptions o = r.composite_options();
  o.law = control::CompositeLaw::ArdlListing1;
  o.lambda0 = 1.0;
  o.k0 = 2.0 * o.p0_diagonal.maxCoeff();
  CompositeAdaptiveController c(r.model, r.layout, r.base, r.gains, o);
  ClosedLoop loop(r.model, r.reference);
  loop.run(c, 5000);
  EXPECT_LT((c.parameters() - r.theta_b).norm() / r.theta_b.norm(), 0.1);
  EXPECT_EQ(c.gain(), c.gain().transpose());
}

}  // namespace
}  // namespace ardl::test
