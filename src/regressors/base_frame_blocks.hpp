// The regressor's per-body data in base coordinates (algorithms.md §2, §3.3), from one forward
// pass that never transforms a motion between frames.
//
// For every body i the pass writes the joint axis S_i as a spatial motion about the base origin
// (row v_index of s.Sw) and the force block K_i (6 x 10, columns 10 i.. of s.Kw) with
// f_i = K_i pi_i the body's force about the base origin in base coordinates, pi_i its 10
// parameters in its own frame. The entry of joint j and body i of Y is then S_j . K_i.
#pragma once

#include "../detail/scratch.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

/// Standard regressor (qd_r == nullptr: reference velocity = qd, qdd_r = qdd) or Slotine-Li
/// regressor blocks at (q, qd, qd_r, qdd_r).
void base_frame_force_blocks(const Model& model, Scratch& s, const double* q, const double* qd,
                             const double* qd_r, const double* qdd_r);

}  // namespace ardl::detail
