// A test robot whose joints take every axis-aligned path of the fast passes.
#pragma once

#include <random>
#include <string>

#include <Eigen/Geometry>

#include "ardl/ardl.hpp"

namespace ardl::test {

/// A tree of 18 bodies whose joints are axis-aligned (every axis, both signs, revolute and
/// prismatic), every third placement rotated.
inline Model axis_aligned_tree() {
  ModelBuilder builder("axis_aligned_tree");
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 18;
  builder.add_link("base", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d com(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const Eigen::Vector3d d(1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng), 1.0 + 0.5 * u(rng));
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    // Principal moments (a + b >= c holds for d in [0.5, 1.5] scaled by 0.01).
    const Eigen::Matrix3d I = R * (0.01 * d).asDiagonal() * R.transpose();
    builder.add_link("l" + std::to_string(i), 0.5 + 0.5 * (u(rng) + 1.0), com, I);
    JointSpec j;
    j.name = "j" + std::to_string(i);
    j.type = i % 4 == 3 ? JointType::Prismatic : JointType::Revolute;
    // Parent: the previous body, or one a few back (branches).
    const int parent = i == 0 ? -1 : (i % 5 == 0 ? (i - 3) : i - 1);
    j.parent = parent < 0 ? "base" : "l" + std::to_string(parent);
    j.child = "l" + std::to_string(i);
    j.origin.translation = Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.3 + 0.1 * u(rng));
    if (i % 3 == 1)
      j.origin.rotation =
          Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    j.axis = Eigen::Vector3d::Zero();
    j.axis[i % 3] = (i / 3) % 2 == 0 ? 1.0 : -1.0;
    j.limits.lower = -2.0, j.limits.upper = 2.0, j.limits.velocity = 1.0, j.limits.effort = 1.0;
    builder.add_joint(j);
  }
  return builder.build();
}

}  // namespace ardl::test
