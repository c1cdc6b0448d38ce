// One function per part of the library that the Python module exposes.
#pragma once

#include <pybind11/pybind11.h>

namespace ardl::python {

void bind_model(pybind11::module_& m);     ///< Model, loading, Workspace
void bind_dynamics(pybind11::module_& m);  ///< kinematics, Jacobians, M, C, g, inverse and forward dynamics
void bind_regressors(pybind11::module_& m);  ///< layouts, regressors, products, base parameters
void bind_identification(pybind11::module_& m);  ///< least squares, physical consistency, filtered regressor
void bind_control(pybind11::module_& m);   ///< controllers, gains, gain design
void bind_learning(pybind11::module_& m);  ///< RBF network, Gaussian mixture, semi-parametric controller
void bind_sim(pybind11::module_& m);       ///< MuJoCo simulation, reference trajectory (ARDL_PYTHON_SIM)

}  // namespace ardl::python
