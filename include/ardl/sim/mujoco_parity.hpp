// Does a MuJoCo model describe the same robot as an ARDL model? Mass matrix and bias forces of
// both at random states, joints matched by name.
#pragma once

#include <string>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl::sim {

/// How closely a MuJoCo model and an ARDL model agree (compare_with_mujoco()).
struct MujocoParity {
  int samples = 0;  ///< number of states compared
  /// max over the states of max_ij |M + diag(armature) - M_mujoco|, relative to the largest
  /// |M_mujoco| entry met (MuJoCo adds the joints' armature to M; ARDL's M is the bodies' alone).
  double mass_matrix_error = 0.0;
  /// max over the states of max_i |C qd + g - qfrc_bias_mujoco|, relative to the largest
  /// |qfrc_bias_mujoco| entry met.
  double bias_error = 0.0;
  /// MuJoCo's dof_armature in ARDL's joint order.
  Eigen::VectorXd armature;
};

/// Compares at `samples` states: q uniform within the joint limits (within [-pi, pi] for
/// unlimited joints), qd uniform in [-1, 1] per joint, drawn from `seed`. Loads the file as
/// Simulation does (joints matched by name); O(samples nv^2) besides MuJoCo's own work,
/// allocates.
/// @throws ModelError if MuJoCo cannot load the file or its joints do not match the model's
///         (names, kinds, count); InvalidArgumentError for samples < 1; SimulationError for an
///         error MuJoCo reports.
MujocoParity compare_with_mujoco(const Model& model, const std::string& mujoco_file, int samples = 20,
                                 unsigned seed = 1);

}  // namespace ardl::sim
