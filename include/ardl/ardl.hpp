// Umbrella header of ARDL.
#pragma once

/// @namespace ardl
/// Rigid-body dynamics of fixed-base robots for learning and adaptive control: the Model
/// (built in code or loaded by ardl::io) with its Workspace, kinematics and Jacobians, inverse
/// and forward dynamics, M, C and g, the regressors, base parameters and identification. The
/// controllers are in ardl::control, the MuJoCo simulation in ardl::sim. Conventions (frames,
/// spatial vectors, parameter order, units) are in docs/conventions.md, the equations in
/// docs/algorithms.md; every entry point reports bad input with an ardl::Error subclass.

#include "ardl/algorithms/dynamics.hpp"
#include "ardl/algorithms/dynamics_derivatives.hpp"
#include "ardl/algorithms/jacobian.hpp"
#include "ardl/algorithms/kinematics.hpp"
#include "ardl/control/adaptive_controller.hpp"
#include "ardl/control/base_regressor_products.hpp"
#include "ardl/control/composite_adaptive_controller.hpp"
#include "ardl/control/computed_torque_controller.hpp"
#include "ardl/control/controller.hpp"
#include "ardl/control/direct_adaptive_controller.hpp"
#include "ardl/control/feedback_controller.hpp"
#include "ardl/control/gain_design.hpp"
#include "ardl/control/regressor_correction.hpp"
#include "ardl/control/semi_parametric_controller.hpp"
#include "ardl/core/errors.hpp"
#include "ardl/core/workspace.hpp"
#include "ardl/io/urdf.hpp"
#include "ardl/learning/incremental_gaussian_mixture.hpp"
#include "ardl/learning/residual_model.hpp"
#include "ardl/learning/rbf_network.hpp"
#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"
#include "ardl/learning/semi_parametric_rbf_network.hpp"
#include "ardl/learning/sobol_sequence.hpp"
#include "ardl/model/configuration.hpp"
#include "ardl/model/inertial_parameters.hpp"
#include "ardl/model/joint.hpp"
#include "ardl/model/model.hpp"
#include "ardl/model/model_builder.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/filtered_regressor.hpp"
#include "ardl/regressors/parameter_layout.hpp"
#include "ardl/regressors/regressor_derivatives.hpp"
#include "ardl/identification/excitation.hpp"
#include "ardl/identification/least_squares.hpp"
#include "ardl/identification/physical_identification.hpp"
#include "ardl/regressors/regressors.hpp"
#include "ardl/spatial/pose_exp.hpp"
#include "ardl/spatial/rotation.hpp"
#include "ardl/spatial/spatial.hpp"
#include "ardl/version.hpp"
