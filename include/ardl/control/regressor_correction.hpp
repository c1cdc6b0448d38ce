// The parametric correction of a semi-parametric Gaussian mixture from the robot's regressor:
// h(x) = Y_b(x) dtheta and its Jacobian G = dh/dx (docs/algorithms.md §9.3).
#pragma once

#include <Eigen/Core>

#include "ardl/learning/semi_parametric_gaussian_mixture.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::control {

/// A function giving, for x = [q; qd; qdd] and a change dtheta of the base parameters,
/// h = Y_b(x) dtheta (size nv) and G = dh/dx = [dh/dq, dh/dqd, dh/dqdd] (nv x (nq + 2 nv)):
/// the learning::ParametricCorrection of a robot.
using RegressorCorrection = learning::ParametricCorrection;

/// The RegressorCorrection of a robot: h is inverse dynamics with the "parameters" E_b dtheta
/// (gravity and the layout's joint columns included) and G its analytical derivatives, both from
/// one pass of regressor_times_derivatives, O(n d) per call. The function owns copies of the model,
/// layout and base parameters and its workspace, which copies of the function share; a call
/// does not allocate, and calls must not overlap (one thread per function and its copies).
/// @throws InvalidArgumentError if the layout or the base parameters were made for another model;
///         ModelError for a model with spherical or floating joints (x holds q coordinate by
///         coordinate).
RegressorCorrection regressor_correction(const Model& model, const ParameterLayout& layout,
                                         const BaseParameters& base);

}  // namespace ardl::control
