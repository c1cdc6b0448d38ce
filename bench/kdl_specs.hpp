// Conversion of an ardl::Model (a serial chain) into the plain-double KdlBodySpec list of the KDL
// peer. Header-only on purpose: it is compiled with the includer's flags (the ARDL side, e.g.
// -march=native) and hands only doubles to kdl_peer.cpp.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/model.hpp"
#include "kdl_peer.hpp"

namespace ardl::bench {

/// One spec per body. Requires a serial chain (parent of body i is i - 1) with v_index = i and
/// revolute, continuous or prismatic joints. Bodies with zero mass get a zero inertia.
inline std::vector<KdlBodySpec> kdl_specs_from_model(const Model& model) {
  std::vector<KdlBodySpec> specs(model.num_bodies());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    if (b.parent != i - 1 || model.joint_model(i).idx_v() != i || model.joint_model(i).idx_q() != i)
      throw std::invalid_argument("kdl_specs_from_model: model \"" + model.name() +
                                  "\" is not a serial chain in body order (body " +
                                  std::to_string(i) + ")");
    KdlBodySpec& s = specs[i];
    if (is_rotational(b.joint_type))
      s.type = 0;
    else if (b.joint_type == JointType::Prismatic)
      s.type = 1;
    else
      throw std::invalid_argument("kdl_specs_from_model: unsupported joint type of body " +
                                  std::to_string(i));
    // joint_placement.rotation maps parent coordinates to joint coordinates: its transpose is
    // the joint frame's orientation in the parent frame.
    const Eigen::Matrix3d R = b.joint_placement.rotation.transpose();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s.joint_rotation[3 * r + c] = R(r, c);
    for (int k = 0; k < 3; ++k) {
      s.joint_translation[k] = b.joint_placement.translation[k];
      s.axis[k] = b.axis[k];
    }
    const Vector10d pi = model.body_parameters(i);
    if (pi[0] != 0.0) {
      const RigidBodyInertia in = inertia_from_parameters(pi);
      s.mass = in.mass;
      for (int k = 0; k < 3; ++k) s.com[k] = in.com[k];
      const Eigen::Matrix3d& I = in.inertia_com;
      const double ic[6] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
      for (int k = 0; k < 6; ++k) s.inertia_com[k] = ic[k];
    }
  }
  return specs;
}

/// A KDL peer for the model, with the model's gravity.
inline KdlPeer make_kdl_peer(const Model& model) {
  const Eigen::Vector3d& g = model.gravity();
  const double gravity[3] = {g.x(), g.y(), g.z()};
  return KdlPeer(kdl_specs_from_model(model), gravity);
}

}  // namespace ardl::bench
