// Umbrella header of ARDL.
#pragma once

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/algorithms/jacobian.hpp"
#include "ardl/algorithms/kinematics.hpp"
#include "ardl/algorithms/workspace.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/joint.hpp"
#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "ardl/regressors/regressors.hpp"
#include "ardl/spatial/spatial.hpp"
#include "ardl/version.hpp"
