// ARDL models from MJCF files, compiled by MuJoCo itself (mj_loadXML): the body inertias MuJoCo
// computes (also those it infers from geoms), the joints' axes, anchors and limits, damping,
// friction loss and armature, the sites as named frames.
#pragma once

#include <string>

#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"

namespace ardl::sim {

/// The model of the MJCF file at `path`, validated by ModelBuilder like a URDF.
///
/// - Every MuJoCo body is a link named as the body ("world" is the base); a body without joints
///   is welded to its parent (a fixed joint named "<body>_weld").
/// - Hinge joints become revolute joints (continuous where MuJoCo leaves them unlimited), slide
///   joints prismatic ones, with MuJoCo's axis, range, damping, frictionloss (JointDynamics::
///   friction) and armature (JointDynamics::armature: data, not part of M, as in a URDF).
/// - Free joints become floating joints and ball joints spherical ones; ARDL's coordinates are
///   MuJoCo's reordered: a quaternion (w, x, y, z) in qpos is (x, y, z, w) in q, and a free
///   joint's velocity (world linear, body angular) is ARDL's body twist (angular, linear)
///   (docs/conventions.md, "Floating base", has the conversion). A ball joint's range (a bound on
///   its rotation angle) is not carried over.
/// - A link's frame is at its joint's anchor (MJCF `<joint pos>`, usually the body origin): the
///   rotation is about that point. With several joints in one body, each but the last joint moves
///   a massless link "<body>/<joint>".
/// - Each site is a named frame (Model::frames) at its place in the body.
///
/// @throws ModelError naming the element for what ARDL does not represent: tendons, equality
///         constraints; for a file MuJoCo cannot load, with MuJoCo's message; and the errors of
///         ModelBuilder::build().
Model load_mjcf(const std::string& path, const ModelCheckOptions& options = {});

}  // namespace ardl::sim
