// Loading models from URDF (through urdfdom).
#pragma once

#include <string>

#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"

namespace ardl::io {

/// Loads a URDF file. Fixed joints are merged into their parent body (their links stay as
/// named frames); the inertial frame's rotation is applied; limits, damping and friction are
/// kept. Gravity is (0, 0, -9.81).
///
/// Loads what real robot files contain (docs/loading_models.md): kinematics-only files and
/// massless subtrees, models without a moving joint (0 DOF), point-mass and thin-rod inertias,
/// axes written to a few decimals (normalised) and, unless options.strict, physically impossible
/// nominal inertias; everything remarkable is recorded in Model::diagnostics().
/// @throws ModelError naming the file, element and line (unreadable file, malformed XML, every
///         error urdfdom logs (captured, not printed), missing links, unsupported joint types,
///         zero or non-finite axes, ...), PhysicalConsistencyError (non-finite or negative mass;
///         in strict mode impossible inertias).
Model load_urdf(const std::string& path, const ModelCheckOptions& options = {});

/// The same for URDF text in memory; `source_name` stands in for the file name in messages.
Model load_urdf_string(const std::string& xml, const std::string& source_name = "<string>",
                       const ModelCheckOptions& options = {});

}  // namespace ardl::io
