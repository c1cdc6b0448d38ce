// The control-loop path does not allocate. malloc (which operator new and Eigen both use) is
// interposed in this executable and counted while the algorithms run.
#include "support/test_helpers.hpp"
#include "ardl/control/regressor_correction.hpp"
#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"
#include "ardl/learning/semi_parametric_rbf_network.hpp"
#include "support/allocation_counter.hpp"

namespace ardl::test {
namespace {

TEST(NoAllocation, RegressorsDoNotAllocate) {
  for (const auto& r : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(29))}) {
    JointParameterOptions o;
    o.viscous = o.coulomb = o.offset = true;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(r, o);
    Workspace ws(r, layout);
    std::mt19937 rng(52);
    const Eigen::VectorXd q = random_configuration(r, rng), qd = random_vector(rng, r.nv()),
                          qdd = random_vector(rng, r.nv()), theta = layout.parameters(r);
    Eigen::MatrixXd Y(r.nv(), layout.size());
    const long n = allocations_during([&] {
      inverse_dynamics_regressor(r, ws, layout, q, qd, qdd);
      inverse_dynamics_regressor_into(r, ws, layout, q, qd, qdd, Y);
      slotine_li_regressor(r, ws, layout, q, qd, qd, qdd);
      inverse_dynamics_regressor_times(r, ws, layout, q, qd, qdd, theta);
      slotine_li_regressor_times(r, ws, layout, q, qd, qd, qdd, theta);
      inverse_dynamics_regressor_transpose_times(r, ws, layout, q, qd, qdd, qd);
      slotine_li_regressor_transpose_times(r, ws, layout, q, qd, qd, qdd, qd);
    });
    EXPECT_EQ(n, 0) << r.name();
    FilteredRegressor filter(r, layout, 5.0, 1e-3);
    FilteredRegressor reduced(r, layout, compute_base_parameters(r, layout), 5.0, 1e-3);
    filter.update(q, qd);  // first call initialises
    reduced.update(q, qd);
    const long m = allocations_during([&] {
      for (int k = 0; k < 3; ++k) {
        filter.update(q, qd);
        filter.filter_torque(qd);
        reduced.update(q, qd);
      }
    });
    EXPECT_EQ(m, 0) << r.name();
  }
}

TEST(NoAllocation, ControllerStepsDoNotAllocate) {
  for (const auto& r : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(3))}) {
    JointParameterOptions o;
    o.viscous = o.offset = true;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(r, o);
    const BaseParameters base = compute_base_parameters(r, layout);
    const control::TrackingGains gains = control::TrackingGains::uniform(r.nv(), 5.0, 10.0);
    control::DirectAdaptiveOptions direct;
    direct.lower_bound = Eigen::VectorXd::Constant(base.size(), -10.0);  // with the box
    control::CompositeAdaptiveOptions composite;
    composite.lambda0 = 1.0;
    composite.k0 = 10.0;
    control::CompositeAdaptiveOptions listing = composite;
    listing.law = control::CompositeLaw::ArdlListing1;
    control::FeedbackController c0(r, gains);
    control::ComputedTorqueController c1(r, layout, base, base.project(layout.parameters(r)), gains);
    control::DirectAdaptiveController c2(r, layout, base, gains, direct);
    control::CompositeAdaptiveController c3(r, layout, base, gains, composite);
    control::CompositeAdaptiveController c4(r, layout, base, gains, listing);
    std::mt19937 rng(53);
    const Eigen::VectorXd q = random_configuration(r, rng), qd = random_vector(rng, r.nv()),
                          q_d = random_configuration(r, rng), qd_d = random_vector(rng, r.nv()),
                          qdd_d = random_vector(rng, r.nv()), tau = random_vector(rng, r.nv());
    for (control::Controller* c : std::initializer_list<control::Controller*>{&c0, &c1, &c2, &c3, &c4}) {
      const long n = allocations_during([&] {
        for (int k = 0; k < 3; ++k) {  // the first step starts the filters
          c->compute(0.001 * k, q, qd, q_d, qd_d, qdd_d);
          c->learn(tau);
        }
        c->set_learning(false);
        c->compute(0.003, q, qd, q_d, qd_d, qdd_d);
        c->learn(tau);
        c->set_learning(true);
      });
      EXPECT_EQ(n, 0) << r.name() << " " << c->name();
    }
  }
}

TEST(NoAllocation, ConfigurationIntoFormsDoNotAllocateAndMayWriteOverQ) {
  const Model m = io::load_urdf(model_path("kuka_lwr4.urdf"));
  std::mt19937_64 rng(11);
  Eigen::VectorXd q = ardl::random_configuration(m, rng), q1 = ardl::random_configuration(m, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(m.nv(), 0.5), expected = q + 0.01 * v;
  Eigen::VectorXd dv(m.nv());
  const long n = allocations_during([&] {
    integrate_into(m, q, v, 0.01, q);
    difference_into(m, q, q1, dv);
  });
  if (n >= 0) EXPECT_EQ(n, 0);
  EXPECT_EQ(q, expected);
  EXPECT_EQ(dv, q1 - q);
}

TEST(NoAllocation, DynamicsDerivativesDoNotAllocate) {
  for (const auto& r : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(29))}) {
    JointParameterOptions o;
    o.viscous = o.coulomb = o.offset = o.armature = true;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(r, o);
    Workspace ws(r, layout);
    std::mt19937 rng(54);
    const Eigen::VectorXd q = random_configuration(r, rng), qd = random_vector(rng, r.nv()),
                          qdd = random_vector(rng, r.nv()), theta = layout.parameters(r);
    const Eigen::VectorXd inertial = r.parameters();
    Eigen::MatrixXd dq(r.nv(), r.nv()), dqd(r.nv(), r.nv()), dqdd(r.nv(), r.nv());
    Eigen::MatrixXd G(r.nv(), 3 * r.nv());
    const long n = allocations_during([&] {
      inverse_dynamics_derivatives(r, ws, q, qd, qdd, dq, dqd);
      inverse_dynamics_derivatives(r, ws, q, qd, qdd, inertial, dq, dqd);
      regressor_times_derivatives(r, ws, layout, q, qd, qdd, theta, dq, dqd, dqdd);
      regressor_times_derivatives(r, ws, layout, q, qd, qdd, theta, G.leftCols(r.nv()),
                                  G.middleCols(r.nv(), r.nv()), G.rightCols(r.nv()));
    });
    EXPECT_EQ(n, 0) << r.name();
  }
}

TEST(NoAllocation, SemiParametricControllerStepsDoNotAllocate) {
  const Model r = io::load_urdf(model_path("kuka_lwr4.urdf"));
  const ParameterLayout layout = ParameterLayout::inertial(r);
  const BaseParameters base = compute_base_parameters(r, layout);
  const control::TrackingGains gains = control::TrackingGains::uniform(r.nv(), 5.0, 10.0);
  learning::RbfNetworkOptions rbf;
  rbf.input_lower = Eigen::VectorXd::Constant(3 * r.nv(), -2.0);
  rbf.input_upper = Eigen::VectorXd::Constant(3 * r.nv(), 2.0);
  rbf.outputs = r.nv();
  rbf.basis_count = 40;
  learning::IncrementalGaussianMixtureOptions gmm;
  gmm.inputs = 3 * r.nv();
  gmm.outputs = r.nv();
  gmm.range = Eigen::VectorXd::Constant(4 * r.nv(), 4.0);
  gmm.max_components = 5;
  control::SemiParametricController c_rbf(r, layout, base, gains,
                                          std::make_unique<learning::SemiParametricRbfNetwork>(rbf, base.size()));
  control::SemiParametricController c_gmm(
      r, layout, base, gains,
      std::make_unique<learning::SemiParametricGaussianMixture>(gmm, base.size(),
                                                                control::regressor_correction(r, layout, base)));
  std::mt19937 rng(54);
  for (control::Controller* c : {static_cast<control::Controller*>(&c_rbf), static_cast<control::Controller*>(&c_gmm)}) {
    // Varying states: the mixture creates and replaces components, the network folds its batch.
    std::vector<Eigen::VectorXd> q, qd, q_d, qd_d, qdd_d, tau;
    for (int k = 0; k < 12; ++k) {
      q.push_back(random_configuration(r, rng)), qd.push_back(random_vector(rng, r.nv()));
      q_d.push_back(random_configuration(r, rng)), qd_d.push_back(random_vector(rng, r.nv()));
      qdd_d.push_back(random_vector(rng, r.nv())), tau.push_back(random_vector(rng, r.nv()));
    }
    const long n = allocations_during([&] {
      for (std::size_t k = 0; k < q.size(); ++k) {
        c->compute(0.001 * static_cast<double>(k), q[k], qd[k], q_d[k], qd_d[k], qdd_d[k]);
        c->learn(tau[k]);
      }
      c->set_learning(false);
      c->compute(0.012, q[0], qd[0], q_d[0], qd_d[0], qdd_d[0]);
      c->learn(tau[0]);
    });
    EXPECT_EQ(n, 0) << c->name();
  }
}

TEST(NoAllocation, InterpositionWorks) {
  EXPECT_GT(allocations_during([] { Eigen::VectorXd x(100); x.setZero(); }), 0);
}

TEST(NoAllocation, DynamicsAndKinematicsDoNotAllocate) {
  for (const auto& r : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(chain_path(3))}) {
    Workspace ws(r);
    std::mt19937 rng(51);
    const Eigen::VectorXd q = random_configuration(r, rng), qd = random_vector(rng, r.nv()),
                          qdd = random_vector(rng, r.nv());
    const Eigen::VectorXd theta = r.parameters();
    Eigen::VectorXd out(r.nv());
    Eigen::MatrixXd J(6, r.nv());
    const long n = allocations_during([&] {
      inverse_dynamics(r, ws, q, qd, qdd);
      inverse_dynamics(r, ws, q, qd, qdd, theta);
      inverse_dynamics_into(r, ws, q, qd, qdd, theta, out);
      mass_matrix(r, ws, q);
      coriolis_matrix(r, ws, q, qd);
      coriolis_times_velocity(r, ws, q, qd);
      coriolis_transpose_times_velocity(r, ws, q, qd);
      gravity_torques(r, ws, q);
      slotine_li_torques(r, ws, q, qd, qd, qdd);
      forward_dynamics(r, ws, q, qd, qdd);
      kinetic_energy(r, ws, q, qd);
      potential_energy(r, ws, q);
      forward_kinematics(r, ws, q);
      body_velocities(r, ws, q, qd);
      frame_pose(r, ws, q, 3);
      frame_velocity(r, ws, q, qd, 3, ReferenceFrame::LocalWorldAligned);
      frame_jacobian(r, ws, q, 3);
      frame_jacobian_into(r, ws, q, 3, ReferenceFrame::Local, J);
      frame_jacobian_time_derivative(r, ws, q, qd, 3, ReferenceFrame::Local);
    });
    EXPECT_EQ(n, 0) << r.name();
  }
}

TEST(NoAllocation, FloatingBaseDynamicsAndConfigurationDoNotAllocate) {
  // The LWR on a floating root: the algorithms over multi-coordinate joints and the Lie-group
  // configuration operations.
  ModelCheckOptions floating;
  floating.root_joint = JointType::Floating;
  const Model r = io::load_urdf(model_path("kuka_lwr4.urdf"), floating);
  ASSERT_TRUE(r.has_multi_dof_joints());
  const ParameterLayout layout = ParameterLayout::inertial(r);
  const Eigen::VectorXd theta = layout.parameters(r);
  Workspace ws(r, layout);
  std::mt19937_64 rng(53);
  Eigen::VectorXd q = ardl::random_configuration(r, rng);
  const Eigen::VectorXd q1 = ardl::random_configuration(r, rng);
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(r.nv(), 0.3), qdd = Eigen::VectorXd::Constant(r.nv(), -0.2);
  Eigen::VectorXd out(r.nv());
  Eigen::MatrixXd dq(r.nv(), r.nv()), dqd(r.nv(), r.nv()), dqdd(r.nv(), r.nv());
  const long n = allocations_during([&] {
    inverse_dynamics(r, ws, q, qd, qdd);
    inverse_dynamics_into(r, ws, q, qd, qdd, out);
    mass_matrix(r, ws, q);
    coriolis_times_velocity(r, ws, q, qd);
    gravity_torques(r, ws, q);
    forward_dynamics(r, ws, q, qd, qdd);
    kinetic_energy(r, ws, q, qd);
    potential_energy(r, ws, q);
    forward_kinematics(r, ws, q);
    body_velocities(r, ws, q, qd);
    frame_pose(r, ws, q, 3);
    frame_jacobian(r, ws, q, 3);
    frame_jacobian_time_derivative(r, ws, q, qd, 3, ReferenceFrame::Local);
    coriolis_matrix(r, ws, q, qd);
    slotine_li_torques(r, ws, q, qd, qd, qdd);
    inverse_dynamics_regressor(r, ws, layout, q, qd, qdd);
    slotine_li_regressor(r, ws, layout, q, qd, qd, qdd);
    slotine_li_regressor_times_and_transpose_times(r, ws, layout, q, qd, qd, qdd, theta, qd);
    inverse_dynamics_derivatives(r, ws, q, qd, qdd, dq, dqd);
    regressor_times_derivatives(r, ws, layout, q, qd, qdd, theta, dq, dqd, dqdd);
    integrate_into(r, q, qd, 0.01, q);
    difference_into(r, q, q1, out);
  });
  if (n >= 0) EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace ardl::test
