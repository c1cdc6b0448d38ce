#include "adaptation_options.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "../model/check_inputs.hpp"
#include "ardl/core/errors.hpp"
#include "../regressors/check_fits.hpp"

namespace ardl::detail {

namespace {

[[noreturn]] void throw_invalid(const char* who, const std::string& what, const Model& model) {
  throw InvalidArgumentError(std::string(who) + "(): " + what + " (model \"" + model.name() + "\")");
}

std::string entry(const char* name, Eigen::Index i, double value) {
  std::ostringstream s;
  s << name << "[" << i << "] is " << value;
  return s.str();
}

}  // namespace

const ParameterLayout& fitting_layout(const char* who, const Model& model,
                                      const ParameterLayout& layout, const BaseParameters& base) {
  ardl::detail::check_layout_and_base_fit(who, model, layout, base);
  return layout;
}

void check_positive(const char* who, const char* name, double value, const Model& model) {
  if (!(value > 0.0 && std::isfinite(value))) {
    std::ostringstream s;
    s << name << " is " << value << ", expected positive and finite";
    throw_invalid(who, s.str(), model);
  }
}

Eigen::VectorXd positive_diagonal(const char* who, const char* scalar_name, double scalar,
                                  const char* diagonal_name, const Eigen::VectorXd& diagonal,
                                  Eigen::Index size, const char* size_name, const Model& model) {
  if (diagonal.size() == 0) {
    check_positive(who, scalar_name, scalar, model);
    return Eigen::VectorXd::Constant(size, scalar);
  }
  check_size(who, diagonal_name, diagonal.size(), size, size_name, model);
  for (Eigen::Index i = 0; i < size; ++i)
    if (!(diagonal[i] > 0.0 && std::isfinite(diagonal[i])))
      throw_invalid(who, entry(diagonal_name, i, diagonal[i]) + ", expected positive and finite", model);
  return diagonal;
}

ParameterBox parameter_box(const char* who, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           Eigen::Index b, const Model& model) {
  const double inf = std::numeric_limits<double>::infinity();
  ParameterBox box;
  box.lower = Eigen::VectorXd::Constant(b, -inf);
  box.upper = Eigen::VectorXd::Constant(b, inf);
  if (lower.size() != 0) {
    check_size(who, "options.lower_bound", lower.size(), b, "base.size()", model);
    box.lower = lower;
  }
  if (upper.size() != 0) {
    check_size(who, "options.upper_bound", upper.size(), b, "base.size()", model);
    box.upper = upper;
  }
  for (Eigen::Index i = 0; i < b; ++i) {
    if (std::isnan(box.lower[i]) || std::isnan(box.upper[i]) || box.lower[i] > box.upper[i]) {
      std::ostringstream s;
      s << "the box of parameter " << i << " is [" << box.lower[i] << ", " << box.upper[i]
        << "] = [options.lower_bound[" << i << "], options.upper_bound[" << i
        << "]], expected lower <= upper and no NaN";
      throw_invalid(who, s.str(), model);
    }
    box.active = box.active || std::isfinite(box.lower[i]) || std::isfinite(box.upper[i]);
  }
  return box;
}

Eigen::VectorXd initial_estimate(const char* who, const Eigen::VectorXd& initial, const ParameterBox& box,
                                 Eigen::Index b, const Model& model) {
  if (initial.size() == 0) {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(b);
    box.clip(zero);  // zero may lie outside a one-sided box
    return zero;
  }
  check_size(who, "options.initial_estimate", initial.size(), b, "base.size()", model);
  check_finite(who, "options.initial_estimate", initial, model);
  for (Eigen::Index i = 0; i < b; ++i)
    if (initial[i] < box.lower[i] || initial[i] > box.upper[i])
      throw_invalid(who, entry("options.initial_estimate", i, initial[i]) + ", outside its box", model);
  return initial;
}

}  // namespace ardl::detail
