// ARDL models from MJCF files, compiled by MuJoCo itself (mj_loadXML): the body inertias MuJoCo
// computes (also those it infers from geoms), the joints' axes, anchors and limits, damping,
// friction loss and armature, the sites as named frames.
#pragma once

#include <string>

#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"

namespace ardl::sim {

/// The fixed-base model of the MJCF file at `path`, validated by ModelBuilder like a URDF.
///
/// - Every MuJoCo body is a link named as the body ("world" is the base); a body without joints
///   is welded to its parent (a fixed joint named "<body>_weld").
/// - Hinge joints become revolute joints (continuous where MuJoCo leaves them unlimited), slide
///   joints prismatic ones, with MuJoCo's axis, range, damping, frictionloss (JointDynamics::
///   friction) and armature (JointDynamics::armature: data, not part of M, as in a URDF).
/// - A link's frame is at its joint's anchor (MJCF `<joint pos>`, usually the body origin): the
///   rotation is about that point. With several joints in one body, each but the last joint moves
///   a massless link "<body>/<joint>".
/// - Each site is a named frame (Model::frames) at its place in the body.
///
/// @throws ModelError naming the element for what ARDL does not represent: free and ball joints
///         (floating base and spherical joints are not supported yet), tendons, equality
///         constraints; for a file MuJoCo cannot load, with MuJoCo's message; and the errors of
///         ModelBuilder::build().
Model load_mjcf(const std::string& path, const ModelCheckOptions& options = {});

}  // namespace ardl::sim
