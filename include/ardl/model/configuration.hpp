// Configuration-space operations: moving from q along a velocity, the velocity between two
// configurations, the neutral and random configurations, and the canonical form of q. Each works
// joint by joint through the joint model (nq_i coordinates at idx_q, nv_i velocities at idx_v),
// so a joint whose configuration is not a vector space (a unit quaternion) adds its case in one
// place.
#pragma once

#include <random>

#include <Eigen/Core>

#include "ardl/model/model.hpp"

namespace ardl {

/// The configuration with every joint at its zero: q = 0 for revolute, continuous and prismatic
/// joints (the pose the URDF describes), whatever the limits say. Size nq.
Eigen::VectorXd neutral_configuration(const Model& model);

/// q (+) v dt, the configuration reached from q (size nq) moving with the constant velocity v
/// (size nv) for dt seconds: q + v dt for revolute, continuous and prismatic joints. Throws
/// DimensionError for wrong sizes, NonFiniteError for a NaN or infinite entry of q or v and
/// InvalidArgumentError for a non-finite dt.
Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt);
/// The same into a caller's q_out (size nq; it may be q itself). No allocation.
void integrate_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                    Eigen::Ref<Eigen::VectorXd> q_out);

/// q1 (-) q0: the velocity v (size nv) with integrate(q0, v, 1) = q1. Revolute and prismatic
/// joints: q1 - q0. Continuous joints: the shortest rotation from q0 to q1, wrapped into
/// [-pi, pi), so that q0 and q0 + 2 pi are the same configuration (integrate(q0, v, 1) then
/// equals q1 up to whole turns). Throws as integrate().
Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1);
/// The same into a caller's v_out (size nv). No allocation.
void difference_into(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                     const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

/// A configuration drawn uniformly from each joint's position window, the window base
/// parameters and excitation sample from (docs/loading_models.md, "Sampling ranges"): within
/// the joint's limits, at most one turn wide for rotation (a continuous joint: [-pi, pi)) and
/// 2 m for translation. Size nq.
Eigen::VectorXd random_configuration(const Model& model, std::mt19937_64& rng);

/// q in its canonical form: continuous joints' angles wrapped into [-pi, pi), every other
/// coordinate as it is. Throws as integrate().
Eigen::VectorXd normalize(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace ardl
