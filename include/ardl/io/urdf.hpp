// Loading models from URDF (through urdfdom).
#pragma once

#include <string>

#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"

/// Model loaders (URDF through urdfdom); they build through ModelBuilder, so a loaded model is
/// validated like one built in code.
namespace ardl::io {

/// Loads a URDF file. Fixed joints are merged into their parent body (their links stay as
/// named frames); the inertial frame's rotation is applied; limits, damping and friction are
/// kept (a velocity or effort limit of 0, URDF's default, reads as none). Gravity is
/// (0, 0, -9.81).
///
/// Loads what real robot files contain (docs/loading_models.md): kinematics-only files and
/// massless subtrees, models without a moving joint (0 DOF), point-mass and thin-rod inertias,
/// axes written to a few decimals (normalised) and, unless options.strict, physically impossible
/// nominal inertias; everything remarkable is recorded in Model::diagnostics() and passed to
/// options.on_diagnostic. Reads the whole file; O(file size + links log links), allocates. May
/// be called from several threads at once (urdfdom's console hooks are guarded by one lock).
/// @throws ModelError naming the file, element and line (unreadable file, malformed XML, every
///         error urdfdom logs (captured, not printed), missing links, unsupported joint types,
///         zero or non-finite axes, ...), PhysicalConsistencyError (non-finite or negative mass;
///         in strict mode impossible inertias).
Model load_urdf(const std::string& path, const ModelCheckOptions& options = {});

/// The same for URDF text in memory; `source_name` stands in for the file name in messages and
/// in ModelDiagnostic::file. Throws as load_urdf (except for the unreadable file).
Model load_urdf_string(const std::string& xml, const std::string& source_name = "<string>",
                       const ModelCheckOptions& options = {});

}  // namespace ardl::io
