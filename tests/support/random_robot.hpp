// Random kinematic trees for property tests, written both as URDF and as MJCF text so that the
// same robot can be loaded by ARDL and by MuJoCo.
#pragma once

#include <random>
#include <string>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::test {

struct RandomRobotOptions {
  int moving_joints = 8;
  bool trees = true;           ///< false: a serial chain
  bool prismatic = true;       ///< some joints prismatic
  bool fixed_joints = true;    ///< insert a few fixed joints (merged by ARDL)
  bool rotated_inertials = true;
};

struct RandomRobot {
  std::string urdf;
  std::string mjcf;
};

/// A random robot: random joint placements (rotation and offset), random unit axes, random
/// physical inertias with rotated inertial frames, revolute/continuous/prismatic/fixed joints.
RandomRobot make_random_robot(unsigned seed, const RandomRobotOptions& options = {});

/// Random state within [-range, range].
Eigen::VectorXd random_vector(std::mt19937& rng, int n, double range = 1.0);

/// Path of a bundled model file (models/NAME) or a generated chain (in the build tree).
std::string model_path(const std::string& file);
std::string chain_path(int arms);

}  // namespace ardl::test
