// The regressors' per-body data in base coordinates (docs/algorithms.md §2, §3.3, §4.1), from one
// forward pass that never transforms a motion between frames.
//
// For every body i the pass writes the joint axis S_i as a spatial motion about the base origin
// (row v_index of s.Sw) and the force block K_i (s.blocks) with f_i = K_i pi_i the body's force
// about the base origin in base coordinates, pi_i its 10 parameters in its own frame. The entry
// of joint j and body i of the regressor is then S_j . K_i.
#pragma once

#include "../workspace/scratch.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

enum class BlockKind {
  kStandard,   ///< f_i = I_i a_i + v_i x* I_i v_i at (q, qd, qdd)
  kSlotineLi,  ///< the Christoffel-consistent f_i at (q, qd, qd_r, qdd_r)
  kMomentum,   ///< f_i = I_i v_i at (q, qd); also s.Sdw = v_j x S_j (for Y3 = (v x S)^T K)
};

/// The motion of the frame the model's roots hang from, in that frame's coordinates at this
/// instant (a floating root body; Model::floating_base_subtree()): its velocity, its reference
/// angular velocity (kSlotineLi) and its reference acceleration (kStandard: its acceleration),
/// -a_g included. The blocks and axes are then in that frame, about its origin.
struct MovingBase {
  Motion velocity;
  Eigen::Vector3d reference_angular = Eigen::Vector3d::Zero();
  Motion acceleration;
};

/// qd_r is read only for kSlotineLi, qdd_r (qdd for kStandard) not for kMomentum. `base`:
/// nullptr for a fixed base (at rest, accelerating by -a_g).
void base_frame_force_blocks(BlockKind kind, const Model& model, Scratch& s, const double* q,
                             const double* qd, const double* qd_r, const double* qdd_r,
                             const MovingBase* base = nullptr);

/// The blocks of gravity alone, f_i = I_i (-a_g) (kStandard at qd = qdd = 0), into gravity.K
/// from the poses that a pass of any kind left in s.blocks.kinematics. Writes the moment and
/// force of m and the moments of h; the other rows of gravity.K (the forces of h, the Ibar
/// columns) are zero for gravity and stay as they are (zero since construction).
void gravity_force_blocks(const Model& model, const Scratch& s, BodyForceBlocks& gravity);

}  // namespace ardl::detail
