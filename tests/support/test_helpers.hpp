// Shared fixtures of the tests: the robots every identity is checked on, and comparisons.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "ardl/ardl.hpp"
#include "random_robot.hpp"

namespace ardl::test {

/// A robot to test on, with the MJCF (file or text) of the same robot for MuJoCo.
struct TestRobot {
  std::string label;
  Model model;
  std::string mjcf;
  bool mjcf_is_text = false;
};

inline std::vector<TestRobot> bundled_robots() {
  std::vector<TestRobot> r;
  r.push_back({"kuka_lwr4", io::load_urdf(model_path("kuka_lwr4.urdf")), model_path("kuka_lwr4.xml")});
  r.push_back({"franka_panda", io::load_urdf(model_path("franka_panda.urdf")),
               model_path("franka_panda.xml")});
  const std::string chain3 = chain_path(3);
  r.push_back({"lwr4_chain3", io::load_urdf(chain3), chain3.substr(0, chain3.size() - 5) + ".xml"});
  return r;
}

/// The random robot of make_random_robot(seed) with `joints` moving joints, a tree or a chain
/// (prismatic and fixed joints in both), labelled "random_<seed>".
inline TestRobot random_test_robot(unsigned seed, int joints, bool tree) {
  RandomRobotOptions o;
  o.moving_joints = joints;
  o.trees = tree;
  const RandomRobot rr = make_random_robot(seed, o);
  return {"random_" + std::to_string(seed), io::load_urdf_string(rr.urdf, "random.urdf"), rr.mjcf,
          true};
}

inline std::vector<TestRobot> random_robots(int count = 4) {
  std::vector<TestRobot> r;
  for (int k = 0; k < count; ++k)  // one chain, the rest trees
    r.push_back(random_test_robot(1000u + 17u * static_cast<unsigned>(k), 5 + 2 * k, k != 0));
  return r;
}

inline std::vector<TestRobot> all_robots() {
  auto r = bundled_robots();
  for (auto& x : random_robots()) r.push_back(std::move(x));
  return r;
}

/// A planar arm of two links turning about z: link1 at the base, link2 at (l1, 0, 0) of link1.
/// Inertias are about each link's COM in link axes.
struct Planar2RSpec {
  double m1, m2, l1;
  Eigen::Vector3d com1, com2;
  Eigen::Matrix3d inertia1, inertia2;
  Eigen::Vector3d gravity;
};

inline Model planar_2r_model(const Planar2RSpec& a) {
  ModelBuilder b("planar_2r");
  b.set_gravity(a.gravity);
  b.add_link("base", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.01);
  b.add_link("link1", a.m1, a.com1, a.inertia1);
  b.add_link("link2", a.m2, a.com2, a.inertia2);
  JointSpec j1;
  j1.name = "joint1";
  j1.parent = "base";
  j1.child = "link1";
  j1.type = JointType::Continuous;
  JointSpec j2 = j1;
  j2.name = "joint2";
  j2.parent = "link1";
  j2.child = "link2";
  j2.origin.translation = {a.l1, 0, 0};
  return b.add_joint(j1).add_joint(j2).build();
}

/// Largest |a - b| over the entries, relative to the largest |b| (fast passes against their
/// references: small matrices are compared at their own scale).
inline double entrywise_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

/// The Jacobian of f at x by central differences, column k = (f(x + h e_k) - f(x - h e_k)) / 2h
/// (x and f(x) fixed-size Eigen vectors).
template <class F, class Derived>
auto central_difference(F f, const Eigen::MatrixBase<Derived>& at, double h) {
  using Vector = typename Derived::PlainObject;
  const Vector x = at;
  using Out = typename std::decay_t<decltype(f(x))>::PlainObject;
  Eigen::Matrix<double, Out::RowsAtCompileTime, Vector::RowsAtCompileTime> J;
  for (int k = 0; k < x.size(); ++k) {
    const Vector e = h * Vector::Unit(k);
    J.col(k) = (f(x + e) - f(x - e)) / (2.0 * h);
  }
  return J;
}

/// max |a - b| / max(1, max |b|).
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// A random joint position within the limits (or [-pi, pi]) and random velocities.
inline Eigen::VectorXd random_configuration(const Model& m, std::mt19937& rng) {
  Eigen::VectorXd q(m.nq());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < m.nq(); ++i) {
    const auto& L = m.body(i).limits;
    const double lo = std::isfinite(L.lower) ? L.lower : -3.14159;
    const double hi = std::isfinite(L.upper) ? L.upper : 3.14159;
    q[i] = lo + (hi - lo) * u(rng);
  }
  return q;
}

}  // namespace ardl::test
