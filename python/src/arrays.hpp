// numpy arguments of the bindings as Eigen views. A float64 array in the expected memory order
// is read in place; any other numeric array (int, float32, a list) is converted once by pybind11.
// A wrong number of dimensions is a DimensionError naming the argument, as a wrong length is in
// the library itself.
#pragma once

#include <algorithm>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"

namespace ardl::python {

namespace py = pybind11;

/// A numpy argument: the array itself when it is float64 in memory order Flags (read in place),
/// else a converted copy. Its caster (below) checks first and converts only when it must:
/// pybind11's own array_t caster converts every time (a new array object per argument and call,
/// about 0.1 us each).
template <int Flags>
class ArrayArg {
 public:
  using Array = py::array_t<double, Flags | py::array::forcecast>;
  ArrayArg() = default;
  explicit ArrayArg(Array a) : array_(std::move(a)) {}
  py::ssize_t ndim() const { return array_.ndim(); }
  py::ssize_t shape(py::ssize_t k) const { return array_.shape(k); }
  const double* data() const { return array_.data(); }
  const Array& array() const { return array_; }

 private:
  Array array_;
};

using VectorArg = ArrayArg<py::array::c_style>;
using MatrixArg = ArrayArg<py::array::f_style>;

inline std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

template <int Flags>
std::string shape_text(const ArrayArg<Flags>& a) {
  return shape_text(a.array());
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

/// A new 1-D numpy array holding v (one allocation, numpy's).
inline py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

/// A new column-major 2-D numpy array holding m.
inline py::array_t<double, py::array::f_style> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double, py::array::f_style> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  std::copy(m.data(), m.data() + m.size(), a.mutable_data());
  return a;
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

namespace pybind11::detail {

/// The fast path of ArrayArg: an array already of the right dtype and order is taken as it is.
template <int Flags>
struct type_caster<ardl::python::ArrayArg<Flags>> {
  using Arg = ardl::python::ArrayArg<Flags>;
  PYBIND11_TYPE_CASTER(Arg, const_name("numpy.ndarray[numpy.float64]"));
  bool load(handle src, bool convert) {
    using Exact = array_t<double, Flags>;
    if (Exact::check_(src)) {
      value = Arg(reinterpret_borrow<typename Arg::Array>(src));
      return true;
    }
    if (!convert) return false;
    auto converted = Arg::Array::ensure(src);
    if (!converted) return false;
    value = Arg(std::move(converted));
    return true;
  }
};

}  // namespace pybind11::detail
