// Scratch of the algorithms that take Spherical and Floating joints (src/algorithms/
// multi_dof_dynamics.cpp): one block per body, sized for up to 6 joint coordinates in place.
#pragma once

#include <Eigen/Core>

#include "ardl/model/joint_model.hpp"
#include "../spatial/matrix6.hpp"

namespace ardl::detail {

struct MultiDofBody {
  using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
  using Coordinates = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;
  JointSubspace S;    ///< the joint's motion subspace, 6 x nv_i (body coordinates)
  JointSubspace F;    ///< CRBA: IC_i S_i moved towards the root; ABA: U_i = IA_i S_i
  Block D_inverse;    ///< ABA: (S_i^T IA_i S_i)^-1, nv_i x nv_i
  Coordinates u;      ///< ABA: tau_i - S_i^T p_i
  Matrix6d composite; ///< ABA: the subtree's rigid-body inertia, which bounds IA_i (singularity test)
  /// Inverse-dynamics derivatives (multi_dof_derivatives.cpp), one column per joint coordinate k,
  /// in base coordinates: S_k; u_k = S_k x v_p and its qd form S_k x (v_p + v_i) / 2;
  /// w_k = u_k x v_p - S_k x a_p; IC_i S_k; PC_i^T S_k; the forces D_k and E_k.
  JointSubspace Sw, U, U_mean, W, R1, R2, D, E;
};

}  // namespace ardl::detail
