// sin and cos of every rotational joint's angle, computed once at the start of a pass in SIMD
// lanes (lane_sincos.hpp) instead of one libm call per joint inside the recursion.
#pragma once

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "lane_sincos.hpp"

namespace ardl::detail {

/// Per body: the joint angle (0 for a prismatic joint), its sine and cosine, padded to a
/// multiple of eight bodies.
struct JointSines {
  explicit JointSines(int nb)
      : stride((nb + 7) / 8 * 8), angle(Eigen::VectorXd::Zero(stride)), sin(stride), cos(stride) {}
  Eigen::Index stride;
  Eigen::VectorXd angle, sin, cos;
};

/// The bodies of `model` padded to a multiple of eight: the lanes a pass over a structure of
/// arrays computes. A workspace's stride can be larger (the subtree of a floating root runs in
/// the whole model's workspace), and lanes beyond these are never read.
inline Eigen::Index lane_count(const Model& model) { return (model.num_bodies() + 7) / 8 * 8; }

/// Fills js for the configuration q (size model.nq()).
inline void compute_joint_sines(const Model& model, JointSines& js, const double* q) {
  const auto& joints = model.joint_models();
  for (int i = 0; i < model.num_bodies(); ++i)
    js.angle[i] = joints[i].rotational() ? q[joints[i].idx_q()] : 0.0;
  for (Eigen::Index i = 0; i < lane_count(model); i += 8) {
    Lanes sin_q, cos_q;
    lane_sincos(Eigen::Map<const Lanes>(js.angle.data() + i), sin_q, cos_q);
    Eigen::Map<Lanes>(js.sin.data() + i) = sin_q;
    Eigen::Map<Lanes>(js.cos.data() + i) = cos_q;
  }
}

/// X_i(q) = X_J(q) X_T of body i, its sine and cosine read from js.
__attribute__((always_inline)) inline Transform joint_transform(const JointModel& J,
                                                                const JointSines& js, int i,
                                                                const double* q) {
  return J.rotational() ? J.rotated_placement(js.cos[i], js.sin[i]) : J.transform(q);
}

}  // namespace ardl::detail
