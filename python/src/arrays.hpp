// numpy arguments of the bindings as Eigen views. A float64 array in the expected memory order
// is read in place; any other numeric array (int, float32, a list) is converted once by pybind11.
// A wrong number of dimensions is a DimensionError naming the argument, as a wrong length is in
// the library itself.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"

namespace ardl::python {

namespace py = pybind11;

using VectorArg = py::array_t<double, py::array::c_style | py::array::forcecast>;
using MatrixArg = py::array_t<double, py::array::f_style | py::array::forcecast>;

inline std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// The 1-D array `a` (argument `name` of `fn`) as an Eigen vector view.
inline Eigen::Map<const Eigen::VectorXd> vector_view(const VectorArg& a, const char* fn, const char* name) {
  if (a.ndim() != 1)
    throw DimensionError(std::string(fn) + "(): " + name + " must be a 1-D array, got shape " + shape_text(a));
  return {a.data(), static_cast<Eigen::Index>(a.shape(0))};
}

/// The 2-D array `a` as a column-major Eigen matrix view.
inline Eigen::Map<const Eigen::MatrixXd> matrix_view(const MatrixArg& a, const char* fn, const char* name) {
  if (a.ndim() != 2)
    throw DimensionError(std::string(fn) + "(): " + name + " must be a 2-D array, got shape " + shape_text(a));
  return {a.data(), static_cast<Eigen::Index>(a.shape(0)), static_cast<Eigen::Index>(a.shape(1))};
}

/// A 1-D array of exactly `size` entries (a fixed-size argument such as a body's 10 parameters).
inline Eigen::Map<const Eigen::VectorXd> sized_vector(const VectorArg& a, Eigen::Index size, const char* fn,
                                                      const char* name) {
  const auto v = vector_view(a, fn, name);
  if (v.size() != size)
    throw DimensionError(std::string(fn) + "(): " + name + " has shape " + shape_text(a) + ", expected (" +
                         std::to_string(size) + ",)");
  return v;
}

/// A 2-D array of exactly rows x cols entries.
inline Eigen::Map<const Eigen::MatrixXd> sized_matrix(const MatrixArg& a, Eigen::Index rows, Eigen::Index cols,
                                                      const char* fn, const char* name) {
  const auto m = matrix_view(a, fn, name);
  if (m.rows() != rows || m.cols() != cols)
    throw DimensionError(std::string(fn) + "(): " + name + " has shape " + shape_text(a) + ", expected (" +
                         std::to_string(rows) + ", " + std::to_string(cols) + ")");
  return m;
}

}  // namespace ardl::python
