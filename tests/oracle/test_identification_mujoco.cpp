// Filtered regressor and identification on data simulated by MuJoCo (the LWR IV following an
// optimised excitation trajectory under PD + feed-forward control).
#include <iostream>

#include "ardl/sim/simulation.hpp"
#include "support/mujoco_oracle.hpp"
#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

struct SimulatedRun {
  JointTrajectoryData data;        // every `decimation`-th step
  std::vector<Eigen::VectorXd> q, qd, tau;  // every step
  Eigen::VectorXd theta_true;      // MuJoCo's compiled inertias
};

/// Tracks the excitation trajectory for `duration` seconds at `dt` in ardl::sim's MuJoCo
/// simulation with joint damping, friction loss and contacts off (M qacc + bias = tau exactly).
SimulatedRun simulate(const Model& model, const FourierTrajectory& tr, double duration, double dt,
                      int decimation) {
  sim::SimulationOptions options;
  options.control_rate_hz = 1.0 / dt;
  options.timestep = dt;
  options.joint_damping = false;
  options.joint_friction = false;
  options.contacts = false;
  sim::Simulation mj(model, model_path("kuka_lwr4.xml"), options);
  SimulatedRun run;
  run.theta_true = MujocoOracle(model_path("kuka_lwr4.xml")).parameters_for(model);
  const Model truth = model.with_parameters(run.theta_true);
  Workspace ws(truth);
  const int n = model.nv();
  Eigen::VectorXd qd_(n), qdd_(n), q_(n);
  tr.evaluate(0.0, q_, qd_, qdd_);
  mj.reset(q_, qd_);
  const int steps = static_cast<int>(duration / dt);
  std::vector<Eigen::VectorXd> Q, QD, QDD, TAU;
  for (int k = 0; k < steps; ++k) {
    tr.evaluate(k * dt, q_, qd_, qdd_);
    const Eigen::VectorXd q = mj.q(), qd = mj.qd();
    // Computed torque: exact feedback linearisation, so the gains are accelerations.
    const Eigen::VectorXd tau =
        inverse_dynamics(truth, ws, q, qd, qdd_ + 100.0 * (q_ - q) + 20.0 * (qd_ - qd));
    mj.step(tau);
    const Eigen::VectorXd qacc = mj.acceleration();
    run.q.push_back(q);
    run.qd.push_back(qd);
    run.tau.push_back(tau);
    if (k % decimation == 0) {
      Q.push_back(q);
      QD.push_back(qd);
      QDD.push_back(qacc);
      TAU.push_back(tau);
    }
  }
  auto to_matrix = [&](const std::vector<Eigen::VectorXd>& v) {
    Eigen::MatrixXd M(n, v.size());
    for (std::size_t k = 0; k < v.size(); ++k) M.col(k) = v[k];
    return M;
  };
  run.data = {to_matrix(Q), to_matrix(QD), to_matrix(QDD), to_matrix(TAU)};
  return run;
}

class IdentificationOnMujocoData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Model(io::load_urdf(model_path("kuka_lwr4.urdf")));
    layout_ = new ParameterLayout(ParameterLayout::inertial(*model_));
    base_ = new BaseParameters(compute_base_parameters(*model_, *layout_));
    ExcitationOptions o;
    o.base_frequency_hz = 0.2;
    o.harmonics = 4;
    o.iterations = 60;
    o.condition_samples = 60;
    trajectory_ = new FourierTrajectory(optimize_excitation(*model_, *layout_, *base_, o));
    run_ = new SimulatedRun(simulate(*model_, *trajectory_, 10.0, 1e-3, 10));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete trajectory_;
    delete base_;
    delete layout_;
    delete model_;
  }
  static Model* model_;
  static ParameterLayout* layout_;
  static BaseParameters* base_;
  static FourierTrajectory* trajectory_;
  static SimulatedRun* run_;
};
Model* IdentificationOnMujocoData::model_ = nullptr;
ParameterLayout* IdentificationOnMujocoData::layout_ = nullptr;
BaseParameters* IdentificationOnMujocoData::base_ = nullptr;
FourierTrajectory* IdentificationOnMujocoData::trajectory_ = nullptr;
SimulatedRun* IdentificationOnMujocoData::run_ = nullptr;

TEST_F(IdentificationOnMujocoData, ExcitationStaysWithinLimitsAndIsWellConditioned) {
  const Model& m = *model_;
  Eigen::VectorXd q(7), qd(7), qdd(7);
  // Checked on a grid other than the generator's (which uses 4000 points per period).
  for (int k = 0; k < 2999; ++k) {
    trajectory_->evaluate(trajectory_->period() * k / 2999.0, q, qd, qdd);
    for (int j = 0; j < 7; ++j) {
      EXPECT_LE(std::abs(q[j]), 0.9 * m.body(j).limits.upper * 1.0001);
      EXPECT_LE(std::abs(qd[j]), 0.9 * m.body(j).limits.velocity * 1.0001);
    }
  }
  const double cond = excitation_condition_number(m, *layout_, *base_, *trajectory_, 100);
  std::cout << "[ figures  ] base parameters " << base_->size() << ", cond(W_b) of the excitation " << cond << "\n";
  EXPECT_LT(cond, 1e4);
}

TEST_F(IdentificationOnMujocoData, ModelPredictsMujocoTorquesExactly) {
  // M qacc + bias = tau in MuJoCo; ARDL's regressor with MuJoCo's parameters reproduces it.
  const RegressionProblem pr = stack_regressors(*model_, *layout_, run_->data);
  EXPECT_LT(relative_error(pr.W * run_->theta_true, pr.T), 1e-9);
}

TEST_F(IdentificationOnMujocoData, LeastSquaresRecoversBaseParametersFromNoisyTorques) {
  RegressionProblem pr = stack_regressors(*model_, *layout_, run_->data, base_);
  std::mt19937 rng(91);
  std::normal_distribution<double> noise(0.0, 0.5);  // 0.5 N m torque noise
  for (Eigen::Index k = 0; k < pr.T.size(); ++k) pr.T[k] += noise(rng);
  const Eigen::VectorXd truth = base_->project(run_->theta_true);
  for (const LeastSquaresResult& r : {least_squares(pr), weighted_least_squares(pr)}) {
    // Unbiased estimator (MuJoCo's acceleration is exact; only the added noise is left): every
    // base parameter lies within 5 of its standard deviations of the truth.
    const Eigen::VectorXd z = ((r.estimate - truth).array() / r.standard_deviation.array()).abs();
    EXPECT_LT(z.maxCoeff(), 5.0);
    EXPECT_NEAR(r.residual_rms, 0.5, 0.05);
    std::cout << "[ figures  ] max |error| / sigma " << z.maxCoeff() << ", residual rms " << r.residual_rms
              << " N m, cond " << r.condition_number << "\n";
  }
}

TEST_F(IdentificationOnMujocoData, PhysicallyConsistentEstimateIsPhysicalWhereLeastSquaresIsNot) {
  RegressionProblem full = stack_regressors(*model_, *layout_, run_->data);
  RegressionProblem reduced = stack_regressors(*model_, *layout_, run_->data, base_);
  std::mt19937 rng(92);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (Eigen::Index k = 0; k < full.T.size(); ++k) full.T[k] = reduced.T[k] = full.T[k] + noise(rng);
  const LeastSquaresResult ls = least_squares(reduced);
  // Least squares only determines base parameters; completed with zeros, the bodies are not physical.
  const Eigen::VectorXd ls_full = base_->full_parameters(ls.estimate, Eigen::VectorXd::Zero(layout_->size()));
  int physical_ls = 0;
  for (int i = 0; i < 7; ++i) physical_ls += is_physically_consistent(ls_full.segment<10>(10 * i));
  EXPECT_LT(physical_ls, 7);
  const PhysicalIdentificationResult pc = identify_physically_consistent(*model_, *layout_, full);
  EXPECT_TRUE(pc.converged);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(is_physically_consistent(pc.theta.segment<10>(10 * i))) << i;
  EXPECT_GT(pc.min_pseudo_inertia_eigenvalue.minCoeff(), 0.0);
  // The truth is physical, so the constraint costs (almost) nothing in fit.
  EXPECT_LT(pc.residual_rms, 1.01 * ls.residual_rms);
  std::cout << "[ figures  ] physically consistent residual " << pc.residual_rms << " N m (LS "
            << ls.residual_rms << "), Newton iterations " << pc.newton_iterations << "\n";
}

TEST_F(IdentificationOnMujocoData, IdentificationFromTheFilteredRegressorNeedsNoAcceleration) {
  // Every step at 1 kHz, torque of the interval (k-1, k]; the O(dt) mismatch of the filtered
  // identity is the only error: parameters within 0.5 % of the largest base parameter.
  const std::size_t N = run_->q.size();
  JointTrajectoryData d;
  d.q.resize(7, N);
  d.qd.resize(7, N);
  d.tau.resize(7, N);
  for (std::size_t k = 0; k < N; ++k) {
    d.q.col(k) = run_->q[k];
    d.qd.col(k) = run_->qd[k];
    d.tau.col(k) = run_->tau[k > 0 ? k - 1 : 0];
  }
  const RegressionProblem pr = stack_filtered_regressors(*model_, *layout_, d, 5.0, 1e-3, 500, base_);
  const LeastSquaresResult r = least_squares(pr);
  const Eigen::VectorXd truth = base_->project(run_->theta_true);
  const double error = (r.estimate - truth).cwiseAbs().maxCoeff() / truth.cwiseAbs().maxCoeff();
  std::cout << "[ figures  ] filtered identification: max base-parameter error " << error
            << " of the largest, residual " << r.residual_rms << " N m\n";
  EXPECT_LT(error, 5e-3);
}

TEST_F(IdentificationOnMujocoData, FilteredRegressorMatchesFilteredMujocoTorque) {
  // W_k theta against the same filter applied to the torques MuJoCo integrated: O(dt) mismatch.
  auto error_at = [&](double dt) {
    const SimulatedRun run = simulate(*model_, *trajectory_, 3.0, dt, 1000000);
    FilteredRegressor filter(*model_, *layout_, 10.0, dt);
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < run.q.size(); ++k) {
      const Eigen::MatrixXd& W = filter.update(run.q[k], run.qd[k]);
      // The torque applied over (k-1, k] is the one of step k-1.
      const Eigen::VectorXd& tf = filter.filter_torque(k > 0 ? run.tau[k - 1] : run.tau[0]);
      if (k * dt > 0.5) {
        worst = std::max(worst, (W * run.theta_true - tf).cwiseAbs().maxCoeff());
        scale = std::max(scale, tf.cwiseAbs().maxCoeff());
      }
    }
    return worst / scale;
  };
  const double e1 = error_at(1e-3), e2 = error_at(0.5e-3);
  std::cout << "[ figures  ] filtered regressor vs MuJoCo: relative error " << e1 << " at 1 kHz, "
            << e2 << " at 2 kHz\n";
  EXPECT_LT(e1, 5e-3);
  EXPECT_GT(e1 / e2, 1.6);
  EXPECT_LT(e1 / e2, 2.4);
}

}  // namespace
}  // namespace ardl::test
