// Argument checks shared by the learning models (internal).
#pragma once

#include <string>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"

namespace ardl::learning::detail {

/// DimensionError unless x has `rows` rows and `cols` columns.
template <class Derived>
void check_size(const char* who, const char* argument, const Eigen::DenseBase<Derived>& x,
                Eigen::Index rows, Eigen::Index cols = 1) {
  if (x.rows() != rows || x.cols() != cols)
    throw DimensionError(std::string(who) + "(): " + argument + " is " + std::to_string(x.rows()) +
                         " x " + std::to_string(x.cols()) + ", expected " + std::to_string(rows) +
                         " x " + std::to_string(cols));
}

/// NonFiniteError if x has a NaN or infinite entry.
template <class Derived>
void check_finite(const char* who, const char* argument, const Eigen::DenseBase<Derived>& x) {
  if (!x.allFinite())
    throw NonFiniteError(std::string(who) + "(): " + argument + " has a NaN or infinite entry");
}

/// InvalidArgumentError with the message "who(): what".
[[noreturn]] inline void throw_invalid(const char* who, const std::string& what) {
  throw InvalidArgumentError(std::string(who) + "(): " + what);
}

}  // namespace ardl::learning::detail
