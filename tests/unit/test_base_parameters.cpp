// Base parameters (docs/algorithms.md §6, §10.9).
#include <Eigen/SVD>

#include "support/test_helpers.hpp"

namespace ardl::test {
namespace {

Model planar_2r(const Eigen::Vector3d& gravity) {
  // COMs off the link axes, so that every first moment acts.
  const Eigen::Matrix3d I = Eigen::Vector3d(0.01, 0.02, 0.025).asDiagonal();
  return planar_2r_model({1.3, 0.8, 0.7, {0.3, 0.02, 0.01}, {0.25, -0.03, 0.02}, I, I, gravity});
}

int svd_rank(const Model& m, const ParameterLayout& layout, unsigned seed) {
  // Independent rank computation: SVD of the column-scaled stacked regressor.
  Workspace ws(m, layout);
  std::mt19937 rng(seed);
  const int samples = 60;
  Eigen::MatrixXd W(samples * m.nv(), layout.size());
  for (int k = 0; k < samples; ++k)
    W.middleRows(k * m.nv(), m.nv()) = inverse_dynamics_regressor(
        m, ws, layout, random_configuration(m, rng), random_vector(rng, m.nv(), 2.0), random_vector(rng, m.nv(), 2.0));
  const double largest = W.colwise().norm().maxCoeff();
  for (int c = 0; c < W.cols(); ++c)
    W.col(c) = W.col(c).norm() > 1e-10 * largest ? W.col(c).normalized().eval() : Eigen::VectorXd::Zero(W.rows()).eval();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(W).singularValues();
  int rank = 0;
  for (int k = 0; k < sv.size(); ++k) rank += sv[k] > 1e-9 * sv[0];
  return rank;
}

TEST(BaseParameters, ReferenceCountsOfThePlanar2RArm) {
  const Model in_plane = planar_2r({0, -9.81, 0});
  EXPECT_EQ(compute_base_parameters(in_plane, ParameterLayout::inertial(in_plane)).size(), 6);
  const Model along_axes = planar_2r({0, 0, -9.81});
  EXPECT_EQ(compute_base_parameters(along_axes, ParameterLayout::inertial(along_axes)).size(), 4);
}

TEST(BaseParameters, RankAgreesWithSvdAndDoesNotDependOnSeedOrSamples) {
  for (const auto& r : {io::load_urdf(model_path("kuka_lwr4.urdf")), io::load_urdf(model_path("franka_panda.urdf"))}) {
    JointParameterOptions o;
    o.viscous = o.coulomb = true;
    for (const auto& layout : {ParameterLayout::inertial(r), ParameterLayout::with_joint_parameters(r, o)}) {
      const BaseParameters base = compute_base_parameters(r, layout);
      EXPECT_EQ(base.size(), svd_rank(r, layout, 7)) << r.name();
      BaseParameterOptions other;
      other.seed = 99;
      other.samples = 300;
      EXPECT_EQ(compute_base_parameters(r, layout, other).size(), base.size());
      // A clear gap between kept and dropped pivots.
      const double last_kept = base.relative_pivots()[base.size() - 1];
      const double first_dropped = base.size() < base.relative_pivots().size() ? base.relative_pivots()[base.size()] : 0;
      EXPECT_GT(last_kept, 1e4 * first_dropped);
    }
  }
  // The classical count for the LWR-type 7R arm without friction.
  const Model lwr = io::load_urdf(model_path("kuka_lwr4.urdf"));
  RecordProperty("lwr4_base_parameters", compute_base_parameters(lwr, ParameterLayout::inertial(lwr)).size());
}

TEST(BaseParameters, BaseRegressorReproducesTorquesOnHeldOutStates) {
  for (const auto& r : all_robots()) {
    const Model& m = r.model;
    JointParameterOptions o;
    o.viscous = o.coulomb = o.offset = true;
    const ParameterLayout layout = ParameterLayout::with_joint_parameters(m, o);
    const BaseParameters base = compute_base_parameters(m, layout);
    const Eigen::MatrixXd& K = base.regrouping_matrix();
    // K E_b = 1.
    Eigen::MatrixXd KEb(base.size(), base.size());
    for (int i = 0; i < base.size(); ++i) KEb.col(i) = K.col(base.independent_columns()[i]);
    EXPECT_LT(relative_error(KEb, Eigen::MatrixXd::Identity(base.size(), base.size())), 1e-15);
    Workspace ws(m, layout);
    std::mt19937 rng(71);  // other states than the reduction used
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd q = random_configuration(m, rng), qd = random_vector(rng, m.nv(), 2.0),
                            qdd = random_vector(rng, m.nv(), 2.0), theta = random_vector(rng, layout.size());
      const Eigen::MatrixXd Y = inverse_dynamics_regressor(m, ws, layout, q, qd, qdd);
      EXPECT_LT(relative_error(base.reduce(Y) * base.project(theta), Y * theta), 1e-10) << r.label;
      // Back to full parameters: any theta with K theta = theta_b reproduces the torques.
      const Eigen::VectorXd back = base.full_parameters(base.project(theta), Eigen::VectorXd::Zero(layout.size()));
      EXPECT_LT(relative_error(Y * back, Y * theta), 1e-10);
    }
  }
}

TEST(BaseParameters, NamesShowTheRegrouping) {
  const Model m = planar_2r({0, -9.81, 0});
  const BaseParameters base = compute_base_parameters(m, ParameterLayout::inertial(m));
  ASSERT_EQ(base.names().size(), 6u);
  bool regrouped = false;
  for (const auto& n : base.names()) regrouped = regrouped || n.find(" + ") != std::string::npos;
  EXPECT_TRUE(regrouped);
  EXPECT_THROW(base.project(Eigen::VectorXd::Zero(3)), DimensionError);
}

}  // namespace
}  // namespace ardl::test
