// The controllers' contract apart from closed-loop behaviour: the sliding variable, the base
// products, learning on/off, reset(), the call order, and every documented error.
#include <Eigen/Eigenvalues>
#include <limits>
#include <memory>

#include "support/closed_loop.hpp"
#include "support/control_fixture.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

using control::CompositeAdaptiveController;
using control::CompositeAdaptiveOptions;
using control::ComputedTorqueController;
using control::Controller;
using control::DirectAdaptiveController;
using control::DirectAdaptiveOptions;
using control::FeedbackController;
using control::TrackingGains;
using testing::HasSubstr;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/// One of each controller, built on the shared LWR set-up.
std::vector<std::unique_ptr<Controller>> every_controller() {
  const LwrControlSetup& r = lwr_control_setup();
  std::vector<std::unique_ptr<Controller>> c;
  c.push_back(std::make_unique<FeedbackController>(r.model, r.gains));
  c.push_back(std::make_unique<ComputedTorqueController>(r.model, r.layout, r.base, r.theta_b, r.gains));
  c.push_back(std::make_unique<DirectAdaptiveController>(r.model, r.layout, r.base, r.gains,
                                                         r.direct_options()));
  c.push_back(std::make_unique<CompositeAdaptiveController>(r.model, r.layout, r.base, r.gains,
                                                            r.composite_options()));
  return c;
}

/// Everything a controller exposes, for before/after comparisons.
struct Snapshot {
  Eigen::VectorXd torque, feedforward, feedback, s, e, qd_r, qdd_r, parameters, prediction_error;
  Eigen::MatrixXd gain;
  explicit Snapshot(const Controller& c)
      : torque(c.torque()), feedforward(c.feedforward()), feedback(c.feedback()),
        s(c.sliding_variable()), e(c.position_error()), qd_r(c.reference_velocity()),
        qdd_r(c.reference_acceleration()), parameters(c.parameters()) {
    if (auto* composite = dynamic_cast<const CompositeAdaptiveController*>(&c)) {
      gain = composite->gain();
      prediction_error = composite->prediction_error();
    }
  }
  bool operator==(const Snapshot& o) const {
    return torque == o.torque && feedforward == o.feedforward && feedback == o.feedback &&
           s == o.s && e == o.e && qd_r == o.qd_r && qdd_r == o.qdd_r &&
           parameters == o.parameters && gain == o.gain && prediction_error == o.prediction_error;
  }
  /// Equal up to a relative tolerance.
  bool near(const Snapshot& o, double tolerance) const {
    auto close = [tolerance](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
      return a.rows() == b.rows() && a.cols() == b.cols() &&
             (a.size() == 0 || relative_error(a, b) <= tolerance);
    };
    return close(torque, o.torque) && close(feedforward, o.feedforward) &&
           close(feedback, o.feedback) && close(s, o.s) && close(e, o.e) && close(qd_r, o.qd_r) &&
           close(qdd_r, o.qdd_r) && close(parameters, o.parameters) && close(gain, o.gain) &&
           close(prediction_error, o.prediction_error);
  }
};

TEST(ControlApi, SlidingVariableAndFeedback) {
  const LwrControlSetup& r = lwr_control_setup();
  const int n = r.model.nv();
  EXPECT_EQ(TrackingGains::uniform(n, 2.0, 3.0).lambda, Eigen::VectorXd::Constant(n, 2.0));
  EXPECT_EQ(TrackingGains::uniform(n, 2.0, 3.0).kd, Eigen::VectorXd::Constant(n, 3.0));
  std::mt19937 rng(5);
  TrackingGains g{random_vector(rng, n).cwiseAbs().array() + 0.5, random_vector(rng, n).cwiseAbs().array() + 1.0};
  FeedbackController c(r.model, g);
  const Eigen::VectorXd q = random_configuration(r.model, rng), qd = random_vector(rng, n),
                        q_d = random_configuration(r.model, rng), qd_d = random_vector(rng, n),
                        qdd_d = random_vector(rng, n);
  const Eigen::VectorXd tau = c.compute(0.0, q, qd, q_d, qd_d, qdd_d);
  const Eigen::VectorXd e = q - q_d;
  const Eigen::VectorXd qd_r = qd_d - g.lambda.cwiseProduct(e);
  const Eigen::VectorXd qdd_r = qdd_d - g.lambda.cwiseProduct(qd - qd_d);
  EXPECT_EQ(c.position_error(), e);
  EXPECT_LT((c.reference_velocity() - qd_r).norm(), 1e-14);
  EXPECT_LT((c.reference_acceleration() - qdd_r).norm(), 1e-14);
  EXPECT_LT((c.sliding_variable() - (qd - qd_r)).norm(), 1e-14);
  EXPECT_LT((tau + g.kd.cwiseProduct(qd - qd_r)).norm(), 1e-13);
  EXPECT_EQ(c.feedback(), tau);
  EXPECT_EQ(c.name(), "feedback");
}

TEST(ControlApi, BaseProductsEqualTheFormedBaseRegressor) {
  for (const Model& m : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(3))}) {
    JointParameterOptions jo;
    jo.viscous = jo.offset = true;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, jo);
    const BaseParameters base = compute_base_parameters(m, layout);
    control::BaseRegressorProducts products(m, layout, base);
    Workspace ws(m, layout);
    std::mt19937 rng(11);
    const int n = m.nv();
    const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                          qd_r = random_vector(rng, n), qdd_r = random_vector(rng, n),
                          s = random_vector(rng, n), theta_b = random_vector(rng, base.size());
    const Eigen::MatrixXd Yb = base.reduce(slotine_li_regressor(m, ws, layout, q, qd, qd_r, qdd_r));
    EXPECT_LT(relative_error(products.times(q, qd, qd_r, qdd_r, theta_b), Yb * theta_b), 1e-12) << m.name();
    EXPECT_LT(relative_error(products.transpose_times(q, qd, qd_r, qdd_r, s), Yb.transpose() * s), 1e-12)
        << m.name();
    EXPECT_THROW(products.times(q, qd, qd_r, qdd_r, theta_b.head(3)), DimensionError);
    Eigen::VectorXd bad = theta_b;
    bad[0] = kNaN;
    EXPECT_THROW(products.times(q, qd, qd_r, qdd_r, bad), NonFiniteError);
  }
}

TEST(ControlApi, NamesAndParameters) {
  const LwrControlSetup& r = lwr_control_setup();
  const auto c = every_controller();
  EXPECT_EQ(c[0]->name(), "feedback");
  EXPECT_EQ(c[1]->name(), "computed_torque");
  EXPECT_EQ(c[2]->name(), "direct_adaptive");
  EXPECT_EQ(c[3]->name(), "composite_adaptive");
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(c[i]->parameter_names(), r.base.names());
    EXPECT_EQ(c[i]->parameters().size(), r.base.size());
  }
  for (int i = 2; i < 4; ++i) EXPECT_TRUE(c[i]->parameters().isZero()) << "the paper's start";
  for (const auto& x : c) EXPECT_TRUE(x->learning());
}

/// One learning step against the information form of docs/algorithms.md §5.2:
///   theta_k = theta_{k-1} - dt P_{k-1} (Y_b^T s + W_b^T R e),  P_k^{-1} = alpha P_{k-1}^{-1} + dt W_b^T R W_b.
TEST(ControlApi, CompositeStepMatchesTheInformationForm) {
  for (const Model& m : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(3))}) {
    const ParameterLayout layout = ParameterLayout::inertial(m);
    const BaseParameters base = compute_base_parameters(m, layout);
    const int n = m.nv();
    std::mt19937 rng(21);
    CompositeAdaptiveOptions o;
    o.p0_diagonal = (random_vector(rng, base.size()).array().abs() + 0.1).matrix();
    o.r_diagonal = (random_vector(rng, n).array().abs() + 0.5).matrix();
    o.lambda0 = 50.0;
    o.k0 = 2.0;
    o.cutoff_hz = 20.0;
    CompositeAdaptiveController c(m, layout, base, TrackingGains::uniform(n, 5.0, 10.0), o);
    control::BaseRegressorProducts products(m, layout, base);
    for (int k = 0; k < 6; ++k) {
      const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, n),
                            q_d = random_configuration(m, rng), qd_d = random_vector(rng, n),
                            qdd_d = random_vector(rng, n), tau = random_vector(rng, n, 20.0);
      const Eigen::MatrixXd P = c.gain();
      const Eigen::VectorXd theta = c.parameters();
      c.compute(0.001 * k, q, qd, q_d, qd_d, qdd_d);
      c.learn(tau);
      const Eigen::MatrixXd& W = c.filtered_regressor().regressor();
      const Eigen::VectorXd e = W * theta - c.filtered_regressor().filtered_torque();
      EXPECT_LT(relative_error(c.prediction_error(), e), 1e-12);
      const Eigen::VectorXd yts = products.transpose_times(q, qd, c.reference_velocity(),
                                                           c.reference_acceleration(), c.sliding_variable());
      const Eigen::VectorXd expected_theta =
          theta - o.dt * P * (yts + W.transpose() * o.r_diagonal.asDiagonal() * e);
      EXPECT_LT(relative_error(c.parameters(), expected_theta), 1e-12) << m.name() << " tick " << k;
      const double alpha = 1.0 - c.forgetting_rate() * o.dt;
      EXPECT_GT(c.forgetting_rate(), 0.0);
      const Eigen::MatrixXd information =
          alpha * P.inverse() + o.dt * W.transpose() * o.r_diagonal.asDiagonal() * W;
      EXPECT_LT(relative_error(c.gain().inverse(), information), 1e-9) << m.name() << " tick " << k;
      EXPECT_EQ(c.gain(), c.gain().transpose());
      // The norm estimate is a lower bound of the spectral norm of the gain it was taken from.
      EXPECT_LE(c.gain_norm(), P.operatorNorm() * (1 + 1e-12));
      EXPECT_NEAR(c.forgetting_rate(), o.lambda0 * std::max(0.0, 1.0 - c.gain_norm() / o.k0), 1e-12);
    }
  }
}

TEST(ControlApi, LearningOffFreezesEstimatesButRunsTheFilters) {
  const LwrControlSetup& r = lwr_control_setup();
  DirectAdaptiveController direct(r.model, r.layout, r.base, r.gains, r.direct_options());
  CompositeAdaptiveController composite(r.model, r.layout, r.base, r.gains, r.composite_options());
  for (Controller* c : {static_cast<Controller*>(&direct), static_cast<Controller*>(&composite)}) {
    ClosedLoop loop(r.model, r.reference);
    loop.run(*c, 300);  // learn a little first
    const Eigen::VectorXd learnt = c->parameters();
    ASSERT_FALSE(learnt.isZero());
    c->set_learning(false);
    EXPECT_FALSE(c->learning());
    const Eigen::MatrixXd gain = composite.gain();
    loop.run(*c, 500);
    EXPECT_EQ(c->parameters(), learnt) << c->name();
    EXPECT_EQ(composite.gain(), gain);
    c->set_learning(true);
    loop.run(*c, 10);
    EXPECT_NE(c->parameters(), learnt) << c->name();
  }
  // The filters ran while frozen: a controller that never learnt predicts with its filtered
  // regressor and torque all the same.
  CompositeAdaptiveController frozen(r.model, r.layout, r.base, r.gains, r.composite_options());
  frozen.set_learning(false);
  ClosedLoop loop(r.model, r.reference);
  loop.run(frozen, 200);
  EXPECT_TRUE(frozen.parameters().isZero());
  EXPECT_EQ(frozen.gain(), Eigen::MatrixXd(r.composite_options().p0_diagonal.asDiagonal()));
  EXPECT_GT(frozen.filtered_regressor().filtered_torque().norm(), 1.0);
  // Estimate zero: the prediction error is minus the filtered torque.
  EXPECT_EQ(frozen.prediction_error(), -frozen.filtered_regressor().filtered_torque());
}

TEST(ControlApi, ResetRestoresTheInitialState) {
  const LwrControlSetup& r = lwr_control_setup();
  auto controllers = every_controller();
  auto fresh = every_controller();
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    Controller& c = *controllers[i];
    const Snapshot initial(*fresh[i]);
    ClosedLoop first(r.model, r.reference);
    first.run(c, 400);
    c.reset();
    EXPECT_TRUE(Snapshot(c) == initial) << c.name();
    // After reset() the controller behaves exactly as a new one (filters empty included).
    ClosedLoop again(r.model, r.reference), reference_run(r.model, r.reference);
    again.run(c, 50);
    reference_run.run(*fresh[i], 50);
    EXPECT_TRUE(Snapshot(c).near(Snapshot(*fresh[i]), 1e-13)) << c.name();
    EXPECT_NO_THROW(c.reset()) << c.name();
  }
}

TEST(ControlApi, LearnNeedsANewCompute) {
  const LwrControlSetup& r = lwr_control_setup();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.model.nv());
  for (auto& c : every_controller()) {
    EXPECT_THROW(c->learn(zero), InvalidArgumentError) << c->name();
    c->compute(0.0, r.reference.center, zero, r.reference.center, zero, zero);
    c->learn(zero);
    try {
      c->learn(zero);
      ADD_FAILURE() << c->name() << ": a second learn() after one compute()";
    } catch (const InvalidArgumentError& e) {
      EXPECT_THAT(e.what(), HasSubstr("no compute() since the last learn()"));
    }
    c->compute(0.001, r.reference.center, zero, r.reference.center, zero, zero);
    c->reset();
    EXPECT_THROW(c->learn(zero), InvalidArgumentError) << c->name();
  }
}

TEST(ControlApi, BoxProjectionKeepsTheEstimateInTheBox) {
  const LwrControlSetup& r = lwr_control_setup();
  const Eigen::VectorXd lower = -0.5 * r.theta_b.cwiseAbs(), upper = 0.5 * r.theta_b.cwiseAbs();
  DirectAdaptiveOptions d = r.direct_options();
  d.lower_bound = lower;
  d.upper_bound = upper;
  CompositeAdaptiveOptions o = r.composite_options();
  o.lower_bound = lower;
  o.upper_bound = upper;
  DirectAdaptiveController direct(r.model, r.layout, r.base, r.gains, d);
  CompositeAdaptiveController composite(r.model, r.layout, r.base, r.gains, o);
  for (Controller* c : {static_cast<Controller*>(&direct), static_cast<Controller*>(&composite)}) {
    ClosedLoop loop(r.model, r.reference);
    bool inside = true, touched = false;
    loop.run(*c, 2000, [&](int, double) {
      const Eigen::VectorXd& p = c->parameters();
      inside = inside && (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
      touched = touched || (p.array() == upper.array()).any() || (p.array() == lower.array()).any();
    });
    EXPECT_TRUE(inside) << c->name();
    EXPECT_TRUE(touched) << c->name() << ": the box never acted";
  }
  // A one-sided box: zero is clipped into it at the start.
  DirectAdaptiveOptions one_sided = r.direct_options();
  one_sided.lower_bound = Eigen::VectorXd::Constant(r.base.size(), 0.5);
  DirectAdaptiveController clipped(r.model, r.layout, r.base, r.gains, one_sided);
  EXPECT_EQ(clipped.parameters(), Eigen::VectorXd::Constant(r.base.size(), 0.5));
}

// ---- errors ------------------------------------------------------------------------------------

TEST(ControlErrors, WrongSizesNameFunctionArgumentAndSizes) {
  const LwrControlSetup& r = lwr_control_setup();
  const int n = r.model.nv();
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(n), short_vector = Eigen::VectorXd::Zero(n - 1);
  const char* classes[] = {"FeedbackController", "ComputedTorqueController", "DirectAdaptiveController",
                           "CompositeAdaptiveController"};
  auto controllers = every_controller();
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    Controller& c = *controllers[i];
    const std::string compute = std::string(classes[i]) + "::compute(): ";
    for (int which = 0; which < 5; ++which) {
      const Eigen::VectorXd* in[5] = {&ok, &ok, &ok, &ok, &ok};
      in[which] = &short_vector;
      const char* names[] = {"q", "qd", "q_d", "qd_d", "qdd_d"};
      const char* expected[] = {"model.nq() = 7", "model.nv() = 7", "model.nq() = 7", "model.nv() = 7",
                                "model.nv() = 7"};
      try {
        c.compute(0.0, *in[0], *in[1], *in[2], *in[3], *in[4]);
        ADD_FAILURE() << compute << names[which];
      } catch (const DimensionError& e) {
        EXPECT_THAT(e.what(), HasSubstr(compute + names[which] + " has size 6, expected " +
                                        expected[which] + " (model \"kuka_lwr4\")"));
      }
    }
    c.compute(0.0, r.reference.center, ok, r.reference.center, ok, ok);
    try {
      c.learn(short_vector);
      ADD_FAILURE() << classes[i] << "::learn";
    } catch (const DimensionError& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string(classes[i]) +
                                      "::learn(): tau_measured has size 6, expected model.nv() = 7"));
    }
  }
}

TEST(ControlErrors, NonFiniteInputThrowsAndLeavesTheStateUnchanged) {
  const LwrControlSetup& r = lwr_control_setup();
  for (auto& c : every_controller()) {
    ClosedLoop loop(r.model, r.reference);
    loop.run(*c, 300);
    // A copy that never sees the bad input: the controller must go on exactly like it.
    std::unique_ptr<Controller> twin;
    if (auto* x = dynamic_cast<FeedbackController*>(c.get())) twin = std::make_unique<FeedbackController>(*x);
    if (auto* x = dynamic_cast<ComputedTorqueController*>(c.get()))
      twin = std::make_unique<ComputedTorqueController>(*x);
    if (auto* x = dynamic_cast<DirectAdaptiveController*>(c.get()))
      twin = std::make_unique<DirectAdaptiveController>(*x);
    if (auto* x = dynamic_cast<CompositeAdaptiveController*>(c.get()))
      twin = std::make_unique<CompositeAdaptiveController>(*x);
    ASSERT_TRUE(twin);
    const Snapshot before(*c);
    const Eigen::VectorXd q = loop.q, qd = loop.qd;
    for (int which = 0; which < 5; ++which) {
      for (double bad : {kNaN, kInf}) {
        Eigen::VectorXd in[5] = {q, qd, loop.q_d, loop.qd_d, loop.qdd_d};
        in[which][3] = bad;
        EXPECT_THROW(c->compute(0.3, in[0], in[1], in[2], in[3], in[4]), NonFiniteError);
      }
    }
    EXPECT_THROW(c->compute(kNaN, q, qd, loop.q_d, loop.qd_d, loop.qdd_d), NonFiniteError);
    EXPECT_TRUE(Snapshot(*c) == before) << c->name() << " changed on a bad compute()";
    // learn() with a bad torque after a good compute().
    c->compute(0.3, q, qd, loop.q_d, loop.qd_d, loop.qdd_d);
    twin->compute(0.3, q, qd, loop.q_d, loop.qd_d, loop.qdd_d);
    const Snapshot computed(*c);
    Eigen::VectorXd tau = loop.tau_previous;
    tau[2] = kNaN;
    try {
      c->learn(tau);
      ADD_FAILURE() << c->name();
    } catch (const NonFiniteError& e) {
      EXPECT_THAT(e.what(), HasSubstr("::learn(): tau_measured[2] is nan"));
    }
    EXPECT_TRUE(Snapshot(*c) == computed) << c->name() << " changed on a bad learn()";
    // The good torque is still accepted for this tick, and both go on identically.
    c->learn(loop.tau_previous);
    twin->learn(loop.tau_previous);
    // (To rounding: the copy's buffers have other alignments, so Eigen's vectorised sums may
    // group terms differently.)
    EXPECT_TRUE(Snapshot(*c).near(Snapshot(*twin), 1e-13)) << c->name();
  }
}

TEST(ControlErrors, InvalidGainsAndModels) {
  const LwrControlSetup& r = lwr_control_setup();
  const int n = r.model.nv();
  TrackingGains g = r.gains;
  g.kd = Eigen::VectorXd::Ones(n - 1);
  EXPECT_THROW(FeedbackController(r.model, g), DimensionError);
  g = r.gains;
  g.lambda[2] = 0.0;
  try {
    FeedbackController c(r.model, g);
    ADD_FAILURE();
  } catch (const InvalidArgumentError& e) {
    EXPECT_THAT(e.what(), HasSubstr("FeedbackController(): gains.lambda[2] is 0, expected positive"));
  }
  g = r.gains;
  g.kd[0] = kNaN;
  EXPECT_THROW(DirectAdaptiveController(r.model, r.layout, r.base, g), InvalidArgumentError);
  EXPECT_THROW(TrackingGains::uniform(-1, 1.0, 1.0), InvalidArgumentError);

  // theta_b of the computed-torque controller.
  EXPECT_THROW(ComputedTorqueController(r.model, r.layout, r.base, r.theta_b.head(5), r.gains),
               DimensionError);
  Eigen::VectorXd bad = r.theta_b;
  bad[1] = kInf;
  EXPECT_THROW(ComputedTorqueController(r.model, r.layout, r.base, bad, r.gains), NonFiniteError);
  // A layout and base parameters of another model, or of another layout.
  const Model other = io::load_urdf(chain_path(3));
  const ParameterLayout other_layout = ParameterLayout::inertial(other);
  EXPECT_THROW(DirectAdaptiveController(r.model, other_layout, r.base, r.gains), DimensionError);
  JointParameterOptions jo;
  jo.viscous = true;
  const ParameterLayout with_friction = ParameterLayout::with_joint_parameters(r.model, jo);
  EXPECT_THROW(CompositeAdaptiveController(r.model, with_friction, r.base, r.gains), DimensionError);
  EXPECT_THROW(ComputedTorqueController(r.model, with_friction, r.base, r.theta_b, r.gains),
               DimensionError);
}

/// InvalidArgumentError (or `E`) whose message contains `text`.
template <class E = InvalidArgumentError, class F>
void expect_error(F make, const std::string& text) {
  try {
    make();
    ADD_FAILURE() << "no error for " << text;
  } catch (const E& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

TEST(ControlErrors, InvalidDirectOptions) {
  const LwrControlSetup& r = lwr_control_setup();
  const int b = r.base.size();
  auto make = [&](auto edit) {
    return [&r, edit] {
      DirectAdaptiveOptions o;
      edit(o);
      DirectAdaptiveController c(r.model, r.layout, r.base, r.gains, o);
    };
  };
  expect_error(make([](DirectAdaptiveOptions& o) { o.dt = 0.0; }), "options.dt is 0");
  expect_error(make([](DirectAdaptiveOptions& o) { o.dt = kNaN; }), "options.dt is nan");
  expect_error(make([](DirectAdaptiveOptions& o) { o.gamma = -1.0; }), "options.gamma is -1");
  expect_error<DimensionError>(make([](DirectAdaptiveOptions& o) { o.gamma_diagonal = Eigen::VectorXd::Ones(3); }),
                               "options.gamma_diagonal has size 3, expected base.size() = 43");
  expect_error(make([b](DirectAdaptiveOptions& o) {
                 o.gamma_diagonal = Eigen::VectorXd::Ones(b);
                 o.gamma_diagonal[4] = 0.0;
               }),
               "options.gamma_diagonal[4] is 0");
  expect_error<DimensionError>(make([](DirectAdaptiveOptions& o) { o.initial_estimate = Eigen::VectorXd::Ones(2); }),
                               "options.initial_estimate has size 2");
  expect_error<NonFiniteError>(make([b](DirectAdaptiveOptions& o) {
                                 o.initial_estimate = Eigen::VectorXd::Zero(b);
                                 o.initial_estimate[1] = kNaN;
                               }),
                               "options.initial_estimate[1] is nan");
  expect_error<DimensionError>(make([](DirectAdaptiveOptions& o) { o.lower_bound = Eigen::VectorXd::Zero(1); }),
                               "options.lower_bound has size 1");
  expect_error<DimensionError>(make([](DirectAdaptiveOptions& o) { o.upper_bound = Eigen::VectorXd::Zero(1); }),
                               "options.upper_bound has size 1");
  expect_error(make([b](DirectAdaptiveOptions& o) {
                 o.lower_bound = Eigen::VectorXd::Constant(b, 1.0);
                 o.upper_bound = Eigen::VectorXd::Constant(b, 2.0);
                 o.upper_bound[6] = 0.5;
               }),
               "the box of parameter 6 is [1, 0.5]");
  expect_error(make([b](DirectAdaptiveOptions& o) {
                 o.upper_bound = Eigen::VectorXd::Constant(b, 1.0);
                 o.initial_estimate = Eigen::VectorXd::Zero(b);
                 o.initial_estimate[9] = 2.0;
               }),
               "options.initial_estimate[9] is 2, outside its box");
}

TEST(ControlErrors, InvalidCompositeOptions) {
  const LwrControlSetup& r = lwr_control_setup();
  auto make = [&](auto edit) {
    return [&r, edit] {
      CompositeAdaptiveOptions o;
      edit(o);
      CompositeAdaptiveController c(r.model, r.layout, r.base, r.gains, o);
    };
  };
  using O = CompositeAdaptiveOptions;
  expect_error(make([](O& o) { o.dt = -1e-3; }), "options.dt is -0.001");
  expect_error(make([](O& o) { o.cutoff_hz = 0.0; }), "options.cutoff_hz is 0");
  expect_error(make([](O& o) { o.p0 = 0.0; }), "options.p0 is 0");
  expect_error<DimensionError>(make([](O& o) { o.p0_diagonal = Eigen::VectorXd::Ones(3); }),
                               "options.p0_diagonal has size 3, expected base.size() = 43");
  expect_error(make([](O& o) { o.r = kInf; }), "options.r is inf");
  expect_error<DimensionError>(make([](O& o) { o.r_diagonal = Eigen::VectorXd::Ones(3); }),
                               "options.r_diagonal has size 3, expected model.nv() = 7");
  expect_error(make([](O& o) { o.lambda0 = -1.0; }), "options.lambda0 is -1");
  expect_error(make([](O& o) { o.k0 = 0.0; }), "options.k0 is 0");
  expect_error(make([](O& o) {
                 o.lambda0 = 2000.0;  // alpha = 1 - lambda0 dt = -1
               }),
               "alpha = 1 - options.lambda0 * options.dt = -1, expected positive");
  expect_error(make([](O& o) {
                 o.p0 = 2.0;
                 o.k0 = 2.0;
               }),
               "||P0|| = 2 is not below options.k0 = 2");
  // The Listing-1 variant has no bounded-gain proof: it accepts ||P0|| >= k0.
  CompositeAdaptiveOptions listing;
  listing.law = control::CompositeLaw::ArdlListing1;
  listing.p0 = 2.0;
  listing.k0 = 1.0;
  EXPECT_NO_THROW(CompositeAdaptiveController(r.model, r.layout, r.base, r.gains, listing));
  expect_error(make([&r](O& o) {
                 o.lower_bound = Eigen::VectorXd::Zero(r.base.size());
                 o.upper_bound = Eigen::VectorXd::Zero(r.base.size());
                 o.upper_bound[0] = kNaN;
               }),
               "the box of parameter 0 is [0, nan]");
}

}  // namespace
}  // namespace ardl::test
