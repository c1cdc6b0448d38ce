// KDL (Debian's Orocos KDL 1.5) as an independent oracle for ARDL's dynamics on serial chains:
// tau = RNEA, M, C qd, g, plus C(q, qd) qd from the Coriolis matrix and forward dynamics checked
// through KDL's M and bias. KDL is reached only through the plain-double KdlPeer (kdl_peer.hpp;
// the KDL code is a module built without -march=native and loaded in isolation), so this file
// may be built with any flags. Link the targets ardl_kdl_peer and ardl_kdl_peer_module (see
// bench/kdl_peer.cmake, included by tests/CMakeLists.txt).
//
// Build definitions: ARDL_MODEL_DIR (the bundled models) and, optionally,
// ARDL_KDL_ORACLE_CHAIN_URDF (a generated 3-arm chain, `make_robot_models.py lwr4-chain DIR
// --arms 3 --twist 90 --bend 30`); without it the chain test is skipped.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/model/model_builder.hpp"
#include "kdl_peer.hpp"
#include "kdl_specs.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTol = 1e-10;  // relative, max-norm

/// max |a - b| / max(|b|, floor), max-norm over all entries.
double rel_err(const Eigen::Ref<const MatrixXd>& a, const Eigen::Ref<const MatrixXd>& b,
               double floor = 1e-300) {
  const double scale = std::max(b.cwiseAbs().maxCoeff(), floor);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// Worst errors seen by compare(), printed per model.
struct Worst {
  double tau = 0, M = 0, g = 0, c = 0, Cqd = 0, qdd = 0;
};

VectorXd uniform(std::mt19937_64& rng, const VectorXd& lo, const VectorXd& hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VectorXd x(lo.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = lo[i] + (hi[i] - lo[i]) * u(rng);
  return x;
}

/// Compares ARDL and KDL on `states` random states (q within limits or [-pi, pi], qd and qdd in
/// [-1, 1]). Also checks the state q = qd = qdd = 0.
void compare(const ardl::Model& model, int states, unsigned seed) {
  ardl::bench::KdlPeer kdl = ardl::bench::make_kdl_peer(model);
  const int n = model.nv();
  ASSERT_EQ(kdl.dof(), n);
  ardl::Workspace ws(model);
  VectorXd lo = model.lower_position_limits(), hi = model.upper_position_limits();
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(lo[i])) lo[i] = -M_PI;
    if (!std::isfinite(hi[i])) hi[i] = M_PI;
  }
  const VectorXd one = VectorXd::Ones(n);
  std::mt19937_64 rng(seed);
  VectorXd tau_k(n), c_k(n), g_k(n);
  MatrixXd M_k(n, n);
  Worst w;
  for (int s = 0; s <= states; ++s) {
    VectorXd q = VectorXd::Zero(n), qd = VectorXd::Zero(n), qdd = VectorXd::Zero(n);
    if (s > 0) {
      q = uniform(rng, lo, hi);
      qd = uniform(rng, -one, one);
      qdd = uniform(rng, -one, one);
    }
    SCOPED_TRACE("model " + model.name() + ", state " + std::to_string(s));
    kdl.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau_k.data());
    kdl.mass_matrix(q.data(), M_k.data());
    kdl.coriolis(q.data(), qd.data(), c_k.data());
    kdl.gravity(q.data(), g_k.data());

    const VectorXd tau = ardl::inverse_dynamics(model, ws, q, qd, qdd);
    w.tau = std::max(w.tau, rel_err(tau, tau_k));
    EXPECT_LT(rel_err(tau, tau_k), kTol) << "tau\nARDL " << tau.transpose() << "\nKDL  "
                                         << tau_k.transpose();
    const MatrixXd M = ardl::mass_matrix(model, ws, q);
    w.M = std::max(w.M, rel_err(M, M_k));
    EXPECT_LT(rel_err(M, M_k), kTol) << "M\nARDL\n" << M << "\nKDL\n" << M_k;
    const VectorXd g = ardl::gravity_torques(model, ws, q);
    w.g = std::max(w.g, rel_err(g, g_k));
    EXPECT_LT(rel_err(g, g_k), kTol) << "g\nARDL " << g.transpose() << "\nKDL  " << g_k.transpose();
    if (s > 0) {  // C qd = 0 at qd = 0: a relative error means nothing there
      const VectorXd c = ardl::coriolis_times_velocity(model, ws, q, qd);
      w.c = std::max(w.c, rel_err(c, c_k));
      EXPECT_LT(rel_err(c, c_k), kTol) << "C qd\nARDL " << c.transpose() << "\nKDL  "
                                       << c_k.transpose();
      const VectorXd Cqd = ardl::coriolis_matrix(model, ws, q, qd) * qd;
      w.Cqd = std::max(w.Cqd, rel_err(Cqd, c_k));
      EXPECT_LT(rel_err(Cqd, c_k), kTol) << "C(q, qd) qd\nARDL " << Cqd.transpose() << "\nKDL  "
                                         << c_k.transpose();
    }
    // Forward dynamics: ARDL's ABA against KDL's M^{-1} (tau - C qd - g), with tau = KDL's
    // inverse dynamics at qdd (so the expected answer is qdd itself, up to conditioning). The
    // error is relative to max(|qdd|, 1), since qdd = 0 at the zero state.
    const VectorXd qdd_k = M_k.llt().solve(tau_k - c_k - g_k);
    const VectorXd qdd_a = ardl::forward_dynamics(model, ws, q, qd, tau_k);
    w.qdd = std::max(w.qdd, rel_err(qdd_a, qdd_k, 1.0));
    EXPECT_LT(rel_err(qdd_a, qdd_k, 1.0), 1e-8) << "qdd\nARDL " << qdd_a.transpose() << "\nKDL  "
                                           << qdd_k.transpose();
  }
  std::printf("  %s (%d DOF, %d states): worst relative error tau %.1e, M %.1e, g %.1e, C qd %.1e, "
              "C(q,qd) qd %.1e, FD %.1e\n",
              model.name().c_str(), n, states + 1, w.tau, w.M, w.g, w.c, w.Cqd, w.qdd);
}

std::string model_path(const std::string& file) { return std::string(ARDL_MODEL_DIR) + "/" + file; }

TEST(KdlOracle, KukaLwr4) { compare(ardl::io::load_urdf(model_path("kuka_lwr4.urdf")), 50, 1); }

TEST(KdlOracle, FrankaPanda) {
  compare(ardl::io::load_urdf(model_path("franka_panda.urdf")), 50, 2);
}

TEST(KdlOracle, Lwr4ThreeArmChain) {
#ifdef ARDL_KDL_ORACLE_CHAIN_URDF
  const ardl::Model model = ardl::io::load_urdf(ARDL_KDL_ORACLE_CHAIN_URDF);
  ASSERT_EQ(model.nv(), 21);
  compare(model, 20, 3);
#else
  GTEST_SKIP() << "ARDL_KDL_ORACLE_CHAIN_URDF not defined";
#endif
}

/// Prismatic and continuous joints, oblique axes, rotated joint frames, a fixed joint merged
/// into its parent and an inertial frame rotation: the paths the LWR and Panda do not take.
TEST(KdlOracle, MixedJointsBuiltInCode) {
  using Eigen::AngleAxisd;
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  auto rot = [](double a, double b, double c) {
    return Matrix3d(AngleAxisd(a, Vector3d::UnitZ()) * AngleAxisd(b, Vector3d::UnitY()) *
                    AngleAxisd(c, Vector3d::UnitX()));
  };
  auto inertia = [](double xx, double yy, double zz, double xy, double xz, double yz) {
    Matrix3d I;
    I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return I;
  };
  ardl::ModelBuilder mb("mixed");
  ardl::LinkSpec base;
  base.name = "base";
  mb.add_link(base);
  mb.add_link("l1", 2.0, Vector3d(0.1, -0.05, 0.2), inertia(0.05, 0.04, 0.03, 0.004, -0.002, 0.003));
  mb.add_link("l2", 1.5, Vector3d(-0.02, 0.1, 0.05), inertia(0.02, 0.03, 0.025, -0.001, 0.002, 0.001));
  mb.add_link("l2b", 0.7, Vector3d(0.05, 0.0, -0.1), inertia(0.01, 0.012, 0.008, 0.0, 0.001, -0.0005));
  ardl::LinkSpec l3;
  l3.name = "l3";
  l3.has_inertia = true;
  l3.inertia.mass = 1.1;
  l3.inertia.com = Vector3d(0.0, 0.03, 0.12);
  l3.inertia.inertia_com = inertia(0.015, 0.011, 0.007, 0.0, 0.0, 0.0);
  l3.inertia_rotation = rot(0.3, -0.4, 0.5);
  mb.add_link(l3);
  mb.add_link("l4", 0.9, Vector3d(0.02, 0.02, 0.02), inertia(0.006, 0.007, 0.005, 0.0005, 0.0, 0.0003));
  auto joint = [&](const std::string& name, ardl::JointType type, const std::string& parent,
                   const std::string& child, const Matrix3d& R, const Vector3d& p,
                   const Vector3d& axis) {
    ardl::JointSpec j;
    j.name = name;
    j.type = type;
    j.parent = parent;
    j.child = child;
    j.origin.rotation = R;
    j.origin.translation = p;
    j.axis = axis.normalized();
    if (type == ardl::JointType::Revolute || type == ardl::JointType::Prismatic) {
      j.limits.lower = -1.5;
      j.limits.upper = 1.5;
    }
    mb.add_joint(j);
  };
  joint("j1", ardl::JointType::Revolute, "base", "l1", rot(0.2, 0.1, -0.3), Vector3d(0.1, 0.2, 0.3),
        Vector3d(1, 2, 3));
  joint("j2", ardl::JointType::Prismatic, "l1", "l2", rot(-0.5, 0.7, 0.2), Vector3d(0.0, 0.3, 0.1),
        Vector3d(0, 1, 1));
  joint("j2b", ardl::JointType::Fixed, "l2", "l2b", rot(1.0, 0.0, 0.4), Vector3d(0.05, -0.1, 0.2),
        Vector3d(0, 0, 1));
  joint("j3", ardl::JointType::Continuous, "l2b", "l3", rot(0.0, 1.2, 0.0),
        Vector3d(0.2, 0.0, -0.1), Vector3d(-1, 0.5, 0.2));
  joint("j4", ardl::JointType::Prismatic, "l3", "l4", rot(0.4, -0.2, 0.9), Vector3d(0.0, 0.0, 0.25),
        Vector3d(0.3, -0.4, 0.5));
  const ardl::Model model = mb.build();
  ASSERT_EQ(model.nv(), 4);
  compare(model, 50, 4);
}

}  // namespace
