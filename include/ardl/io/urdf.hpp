// Loading models from URDF (through urdfdom).
#pragma once

#include <string>

#include "ardl/model/model.hpp"

namespace ardl::io {

/// Loads a URDF file. Fixed joints are merged into their parent body (their links stay as
/// named frames); the inertial frame's rotation is applied; limits, damping and friction are
/// kept. Gravity is (0, 0, -9.81).
/// @throws ModelError naming the file, element and line (unreadable file, malformed XML, urdfdom
///         parse errors (captured, not printed), missing links, unsupported joint types, non-unit
///         axes, ...), PhysicalConsistencyError (mass, inertia, triangle inequality).
Model load_urdf(const std::string& path);

/// The same for URDF text in memory; `source_name` stands in for the file name in messages.
Model load_urdf_string(const std::string& xml, const std::string& source_name = "<string>");

}  // namespace ardl::io
