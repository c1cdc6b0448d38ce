// Configuration-space operations: moving from q along a velocity, the velocity between two
// configurations, the neutral and random configurations, and the canonical form of q. Each works
// joint by joint through the joint model (nq_i coordinates at idx_q, nv_i velocities at idx_v),
// so a joint whose configuration is not a vector space (a unit quaternion) adds its case in one
// place.
#pragma once

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl {

/// The configuration with every joint at its zero: q = 0 for revolute, continuous and prismatic
/// joints (the pose the URDF describes), whatever the limits say; the identity quaternion
/// (0, 0, 0, 1) and zero position for spherical and floating joints. Size nq.
Eigen::VectorXd neutral_configuration(const Model& model);

/// q (+) v dt, the configuration reached from q (size nq) moving with the constant velocity v
/// (size nv) for dt seconds: q + v dt for revolute, continuous and prismatic joints; for a
/// spherical joint R exp(w dt), for a floating joint T exp(xi dt) with its body twist xi
/// (pose_exp(); the quaternion of the result is normalised). Throws DimensionError for wrong
/// sizes, NonFiniteError for a NaN or infinite entry of q or v and InvalidArgumentError for a
/// non-finite dt or a quaternion in q whose norm is off 1 by more than kQuaternionNormTolerance.
Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt);
/// The same into a caller's q_out (size nq; it may be q itself). No allocation.
void integrate_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                    Eigen::Ref<Eigen::VectorXd> q_out);

/// q1 (-) q0: the velocity v (size nv) with integrate(q0, v, 1) = q1. Revolute and prismatic
/// joints: q1 - q0. Continuous joints: the shortest rotation from q0 to q1, wrapped into
/// [-pi, pi), so that q0 and q0 + 2 pi are the same configuration (integrate(q0, v, 1) then
/// equals q1 up to whole turns). Spherical joints: log(R0^T R1) (rotation_log(), at most pi);
/// floating joints: the body twist pose_log(T0^-1 T1). Throws as integrate().
Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1);
/// The same into a caller's v_out (size nv). No allocation.
void difference_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                     const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

/// The Jacobians of q' = integrate(q, v, dt) in the tangent spaces (nv x nv each, block diagonal
/// by joint): moving q to integrate(q, dq, 1) and v to v + dv moves q' to
/// integrate(q', J_q dq + J_v dv, 1), to first order. Single-coordinate joints: 1 and dt; a
/// spherical joint: exp(w dt)^T and J_r(w dt) dt; a floating joint: Ad(exp(xi dt)^-1) and
/// J_r(xi dt) dt (rotation_right_jacobian(), pose_right_jacobian()). Every entry of J_q and J_v
/// is written; no allocation. Throws as integrate(), and DimensionError for a J that is not
/// nv x nv.
void integrate_jacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                         Eigen::Ref<Eigen::MatrixXd> J_q, Eigen::Ref<Eigen::MatrixXd> J_v);

/// The Jacobians of u = difference(q0, q1) in the tangent spaces (nv x nv each, block diagonal
/// by joint): moving q0 to integrate(q0, d0, 1) and q1 to integrate(q1, d1, 1) moves u by
/// J_q0 d0 + J_q1 d1, to first order. Single-coordinate joints: -1 and 1; spherical and floating
/// joints: -J_r(u)^-1 Ad(exp(u)^-1) and J_r(u)^-1 (rotation_right_jacobian_inverse(),
/// pose_right_jacobian_inverse(); the derivatives of the branch difference() returns, which
/// jumps at a rotation of pi). Every entry is written; no allocation. Throws as difference(), and
/// DimensionError for a J that is not nv x nv.
void difference_jacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                          const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::MatrixXd> J_q0,
                          Eigen::Ref<Eigen::MatrixXd> J_q1);

/// A configuration drawn uniformly from each joint's position window, the window base
/// parameters and excitation sample from (docs/loading_models.md, "Sampling ranges"): within
/// the joint's limits, at most one turn wide for rotation (a continuous joint: [-pi, pi)) and
/// 2 m for translation. Spherical and floating joints: a rotation drawn uniformly over all
/// rotations and, for floating joints, a position within 1 m of the joint frame's origin along
/// each axis. Size nq.
Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng);

/// q in its canonical form: continuous joints' angles wrapped into [-pi, pi), the quaternions of
/// spherical and floating joints scaled to unit norm with w >= 0, every other coordinate as it
/// is. Throws DimensionError for a wrong size, NonFiniteError for a NaN or infinite entry and
/// InvalidArgumentError for a quaternion of norm below 1e-6 (no rotation).
Eigen::VectorXd normalize(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/// A name per velocity coordinate (size nv, in velocity order): the joint's name for a
/// single-coordinate joint; "<joint>_x", "_y", "_z" for a spherical joint (its body-frame
/// angular velocity); "<joint>_wx", "_wy", "_wz", "_vx", "_vy", "_vz" for a floating joint (its
/// body twist, angular then linear). Allocates.
std::vector<std::string> velocity_coordinate_names(const Model& model);

}  // namespace ardl
