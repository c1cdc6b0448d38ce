// The check every function taking a model, a layout and base parameters starts with.
#pragma once

#include <string>

#include "ardl/core/errors.hpp"
#include "ardl/model/model.hpp"
#include "ardl/regressors/base_parameters.hpp"
#include "ardl/regressors/parameter_layout.hpp"

namespace ardl::detail {

/// @throws DimensionError naming `fn` if the layout was made for another model or the base
///         parameters for another layout.
inline void check_layout_and_base_fit(const char* fn, const Model& model, const ParameterLayout& layout,
                                      const BaseParameters& base) {
  if (!layout.fits(model))
    throw DimensionError(std::string(fn) + "(): the parameter layout was made for another model "
                         "than \"" + model.name() + "\"");
  if (base.full_size() != layout.size())
    throw DimensionError(std::string(fn) + "(): the base parameters were computed for a layout "
                         "with " + std::to_string(base.full_size()) + " columns, this one has " +
                         std::to_string(layout.size()) + " (model \"" + model.name() + "\")");
}

}  // namespace ardl::detail
