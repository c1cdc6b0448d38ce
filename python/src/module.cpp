// The Python module ardl._ardl (imported by the package ardl): exceptions, then each part of the
// library in its own file.
#include <pybind11/pybind11.h>

#include "ardl/core/errors.hpp"
#include "ardl/version.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace {

/// The message without the C++ class prefix ("ardl::DimensionError: "): Python shows the class.
const char* without_prefix(const char* what) {
  const std::string_view text(what);
  if (text.rfind("ardl::", 0) == 0)
    if (const auto colon = text.find(": "); colon != std::string_view::npos) return what + colon + 2;
  return what;
}

}  // namespace

PYBIND11_MODULE(_ardl, m) {
  m.doc() = "ARDL: adaptive robot dynamics learning (C++ library bindings)";
  m.attr("__version__") = ARDL_VERSION_STRING;
  // ardl.Error (a RuntimeError) and its subclasses, mirroring ardl/core/errors.hpp.
  static py::object error = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("ardl.Error", "Base of every error ARDL raises.", PyExc_RuntimeError, nullptr));
  const auto subclass = [&](const char* name, const char* doc, const py::object& base) {
    py::object type = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc((std::string("ardl.") + name).c_str(), doc, base.ptr(), nullptr));
    m.attr(name) = type;
    return type;
  };
  m.attr("Error") = error;
  static py::object dimension = subclass("DimensionError", "An array has the wrong size or shape.", error);
  static py::object non_finite = subclass("NonFiniteError", "An input contains NaN or infinity.", error);
  static py::object invalid = subclass(
      "InvalidArgumentError", "A name the model does not contain, or an argument out of range.", error);
  static py::object model_error = subclass("ModelError", "A malformed or inconsistent model or file.", error);
  static py::object physical = subclass(
      "PhysicalConsistencyError", "Inertial data no body can have, or a singular mass matrix.", model_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ardl::PhysicalConsistencyError& e) {
      PyErr_SetString(physical.ptr(), without_prefix(e.what()));
    } catch (const ardl::ModelError& e) {
      PyErr_SetString(model_error.ptr(), without_prefix(e.what()));
    } catch (const ardl::DimensionError& e) {
      PyErr_SetString(dimension.ptr(), without_prefix(e.what()));
    } catch (const ardl::NonFiniteError& e) {
      PyErr_SetString(non_finite.ptr(), without_prefix(e.what()));
    } catch (const ardl::InvalidArgumentError& e) {
      PyErr_SetString(invalid.ptr(), without_prefix(e.what()));
    } catch (const ardl::Error& e) {
      PyErr_SetString(error.ptr(), without_prefix(e.what()));
    }
  });

  ardl::python::bind_model(m);
  ardl::python::bind_dynamics(m);
  ardl::python::bind_regressors(m);
  ardl::python::bind_identification(m);
  ardl::python::bind_control(m);
  ardl::python::bind_learning(m);
#ifdef ARDL_PYTHON_SIM
  ardl::python::bind_sim(m);
#endif
}
