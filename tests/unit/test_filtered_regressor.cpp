// The filtered regressor (docs/algorithms.md §4.3, §10.8) on a smooth analytic trajectory.
#include <cmath>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

struct Trajectory {
  Eigen::VectorXd amp, freq, phase;
  void at(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
    q = (amp.array() * (freq.array() * t + phase.array()).sin()).matrix();
    qd = (amp.array() * freq.array() * (freq.array() * t + phase.array()).cos()).matrix();
    qdd = (-amp.array() * freq.array().square() * (freq.array() * t + phase.array()).sin()).matrix();
  }
};

Trajectory make_trajectory(int n) {
  std::mt19937 rng(81);
  Trajectory tr;
  tr.amp = 0.5 * (random_vector(rng, n).array() + 1.5).matrix();
  tr.freq = 2.0 * (random_vector(rng, n).array() + 1.5).matrix();
  tr.phase = random_vector(rng, n, 3.0);
  return tr;
}

/// max over steps of |W theta - F[tau]| / max |F[tau]| against the true torque; also checks the
/// exact discrete identity with the backward-difference torque.
double filtered_error(const Model& m, const ParameterLayout& layout, double dt, double duration,
                      double* identity_error) {
  FilteredRegressor filter(m, layout, 5.0, dt);
  const Eigen::VectorXd theta = layout.parameters(m) + 0.1 * Eigen::VectorXd::Ones(layout.size());
  const Trajectory tr = make_trajectory(m.nv());
  Workspace ws(m, layout);
  Eigen::VectorXd q, qd, qdd, tau_tilde_f = Eigen::VectorXd::Zero(m.nv()), Mqd_prev;
  double worst = 0, scale = 0, worst_identity = 0;
  const int steps = static_cast<int>(duration / dt);
  Eigen::VectorXd tau_prev;
  for (int k = 0; k <= steps; ++k) {
    tr.at(k * dt, q, qd, qdd);
    const Eigen::MatrixXd W = filter.update(q, qd);
    // The true torque at the middle of the interval (k-1, k].
    Eigen::VectorXd qm, qdm, qddm;
    tr.at((k - 0.5) * dt, qm, qdm, qddm);
    const Eigen::VectorXd tau_mid = inverse_dynamics_regressor_times(m, ws, layout, qm, qdm, qddm, theta);
    const Eigen::VectorXd tau_f = filter.filter_torque(tau_mid);
    // Backward-difference torque: (M_k qd_k - M_{k-1} qd_{k-1}) / dt + g - C^T qd + friction.
    const Eigen::VectorXd Mqd = mass_matrix(m, ws, q, theta.head(layout.num_inertial())) * qd;
    Eigen::VectorXd y2 = gravity_torques(m, ws, q, theta.head(layout.num_inertial())) -
                         coriolis_transpose_times_velocity(m, ws, q, qd, theta.head(layout.num_inertial()));
    for (int j = 0; j < m.nv(); ++j) {
      if (int c = layout.joint_column(j, "Fv"); c >= 0) y2[j] += theta[c] * qd[j];
      if (int c = layout.joint_column(j, "Fc"); c >= 0) y2[j] += theta[c] * std::tanh(qd[j] / layout.coulomb_width(j));
      if (int c = layout.joint_column(j, "Fo"); c >= 0) y2[j] += theta[c];
    }
    if (k > 0) {
      const Eigen::VectorXd tau_tilde = (Mqd - Mqd_prev) / dt + y2;
      tau_tilde_f = filter.pole() * tau_tilde_f + (1 - filter.pole()) * tau_tilde;
    }
    Mqd_prev = Mqd;
    worst_identity = std::max(worst_identity, relative_error(W * theta, tau_tilde_f));
    if (k * dt > 1.0) {  // after the start transient of the true-torque comparison
      worst = std::max(worst, (W * theta - tau_f).cwiseAbs().maxCoeff());
      scale = std::max(scale, tau_f.cwiseAbs().maxCoeff());
    }
  }
  *identity_error = worst_identity;
  return worst / scale;
}

/// max over steps of the relative gap between W_b theta_b (base coordinates) and W theta (full).
double base_against_full(const Model& m, const ParameterLayout& layout, const BaseParameters& base,
                         FilterStart start, int steps, unsigned seed) {
  FilteredRegressor full(m, layout, 5.0, 1e-3, start), reduced(m, layout, base, 5.0, 1e-3, start);
  const Trajectory tr = make_trajectory(m.nv());
  std::mt19937 rng(seed);
  const Eigen::VectorXd theta = random_vector(rng, layout.size()), theta_b = base.project(theta);
  Eigen::VectorXd q, qd, qdd;
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    tr.at(k * 1e-3, q, qd, qdd);
    const Eigen::VectorXd tf = full.update(q, qd) * theta;
    const Eigen::MatrixXd& Wb = reduced.update(q, qd);
    EXPECT_EQ(Wb.cols(), base.size());
    worst = std::max(worst, relative_error(Wb * theta_b, tf));
  }
  return worst;
}

TEST(FilteredRegressor, ExactDiscreteIdentityAndFirstOrderAccuracy) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  JointParameterOptions o;
  o.viscous = o.coulomb = o.offset = true;
  o.coulomb_width = 0.5;  // smooth on the trajectory's velocities: first-order accurate
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  double id1 = 0, id2 = 0;
  const double e1 = filtered_error(m, layout, 1e-3, 3.0, &id1);
  const double e2 = filtered_error(m, layout, 0.5e-3, 3.0, &id2);
  EXPECT_LT(id1, 1e-10);
  EXPECT_LT(id2, 1e-10);
  EXPECT_LT(e1, 5e-3);
  // O(dt): halving dt halves the error.
  EXPECT_GT(e1 / e2, 1.7);
  EXPECT_LT(e1 / e2, 2.3);
  RecordProperty("relative_error_1kHz", std::to_string(e1));
}

TEST(FilteredRegressor, StartingAtRestBothInitialisationsAgree) {
  // From rest (qd = qdd = 0 at t = 0) ARDL's initialisation leaves no transient (docs/algorithms.md §4.3).
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(m);
  Workspace ws(m, layout);
  FilteredRegressor exact(m, layout, 5.0, 1e-3), at_rest(m, layout, 5.0, 1e-3, FilterStart::AtRest);
  const Eigen::VectorXd theta = m.parameters();
  double worst = 0, scale = 0, start_gap = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 1e-3;
    // q(t) = q0 + c t^3: starts at rest with zero acceleration.
    const Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(7, 0.2, 0.8);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3) + c * t * t * t, qd = 3 * c * t * t,
                          qdd = 6 * c * t;
    const Eigen::VectorXd tau = inverse_dynamics(m, ws, q, qd, qdd);
    const Eigen::VectorXd e1 = exact.update(q, qd) * theta - exact.filter_torque(tau);
    const Eigen::VectorXd e2 = at_rest.update(q, qd) * theta - at_rest.filter_torque(tau);
    worst = std::max(worst, (e1 - e2).cwiseAbs().maxCoeff());
    scale = std::max(scale, tau.cwiseAbs().maxCoeff());
    if (k == 0) start_gap = (at_rest.regressor() * theta - tau).cwiseAbs().maxCoeff();
  }
  EXPECT_LT(start_gap, 1e-12 * scale);  // W_0 theta = g = tau_0 at rest
  // Afterwards the two differ by a^k (Y2_0 theta - tau_0) = 0: the same errors.
  EXPECT_LT(worst, 1e-10 * scale);
}

TEST(FilteredRegressor, BaseCoordinatesGiveTheSameFilteredTorque) {
  // The null spaces of Y, Y1 and Y2 coincide, so filtering the kept columns only loses nothing.
  const Model m = io::load_urdf(model_path("franka_panda.urdf"));
  JointParameterOptions o;
  o.viscous = o.coulomb = true;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  const BaseParameters base = compute_base_parameters(m, layout);
  EXPECT_LT(base_against_full(m, layout, base, FilterStart::Exact, 500, 83), 1e-9);
}

TEST(FilteredRegressor, LongChainsUseOnlyTheStructuralEntriesAndLoseNothing) {
  // Above 16 joints the update runs over the structural rows of each column only: the exact
  // identity must hold as on the arm, and base coordinates (kept columns, with friction
  // columns and the at-rest start) must give the full filter's torques.
  const Model m = io::load_urdf(chain_path(3));
  JointParameterOptions o;
  o.viscous = true;
  const ParameterLayout viscous = ParameterLayout::with_joint_parameters(m, o);
  double identity = 0;
  filtered_error(m, viscous, 1e-3, 0.3, &identity);
  EXPECT_LT(identity, 1e-10);
  o.coulomb = o.armature = true;
  const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
  const BaseParameters base = compute_base_parameters(m, layout);
  EXPECT_LT(base_against_full(m, layout, base, FilterStart::AtRest, 200, 84), 1e-9);
}

TEST(FilteredRegressor, CutoffIsTheMinus3dBFrequency) {
  // A sinusoidal torque at the cut-off frequency comes out with gain 1/sqrt(2).
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(m);
  const double fc = 4.0, dt = 1e-4;
  FilteredRegressor filter(m, layout, fc, dt);
  double peak = 0;
  for (int k = 0; k < 40000; ++k) {
    const double u = std::sin(2 * M_PI * fc * k * dt);
    const double y = filter.filter_torque(Eigen::VectorXd::Constant(7, u))[0];
    if (k > 20000) peak = std::max(peak, std::abs(y));
  }
  EXPECT_NEAR(peak, 1 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(filter.pole(), std::exp(-2 * M_PI * fc * dt), 1e-15);
  EXPECT_THROW(FilteredRegressor(m, layout, -1.0, dt), InvalidArgumentError);
  EXPECT_THROW(filter.update(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(7)), DimensionError);
}

}  // namespace
}  // namespace ardl::test
