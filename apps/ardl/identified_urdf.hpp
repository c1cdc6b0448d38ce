// A URDF file rewritten with identified parameters (the URDF output of `ardl identify`).
#pragma once

#include <string>

#include <Eigen/Core>

#include "ardl/model/model.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::app {

/// The text of the URDF file `urdf_path` (the file `model` was loaded from) with, for every
/// moving body, its link's <inertial> replaced by the body's parameters in `theta` (layout order;
/// mass, centre of mass and inertia about it, in the link's axes) and, where the layout has the
/// columns, the joint's <dynamics damping= friction=> set to Fv and Fc. Links merged into a body
/// through fixed joints lose their <inertial>: the body's carries the merged inertia. Everything
/// else in the file is kept. Loading the result gives a model whose parameters are `theta`.
/// @throws InvalidArgumentError if the file cannot be parsed, DimensionError if theta does not
///         have layout.size() entries, PhysicalConsistencyError for a body mass <= 0 (a URDF
///         inertial needs a positive mass), ModelError for friction columns on a spherical or
///         floating joint (a URDF joint has one damping and one friction).
std::string urdf_with_parameters(const std::string& urdf_path, const Model& model,
                                 const ParameterLayout& layout, const Eigen::VectorXd& theta);

}  // namespace ardl::app
