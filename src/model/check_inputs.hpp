// Argument checks shared by the public entry points (sizes always; finiteness on request).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "ardl/core/errors.hpp"
#include "ardl/model/model.hpp"

namespace ardl::detail {

[[noreturn]] void throw_size(const char* function, const char* argument, Eigen::Index actual,
                             Eigen::Index expected, const char* expected_name, const Model& model);

[[noreturn]] void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                                   double value, const Model& model);

inline void check_size(const char* function, const char* argument, Eigen::Index actual,
                       Eigen::Index expected, const char* expected_name, const Model& model) {
  if (actual != expected) throw_size(function, argument, actual, expected, expected_name, model);
}

template <class Derived>
void check_finite(const char* function, const char* argument,
                  const Eigen::DenseBase<Derived>& x, const Model& model) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double value = x.derived().data()[i];
    if (!std::isfinite(value)) throw_non_finite(function, argument, i, value, model);
  }
}

}  // namespace ardl::detail
