// Where the `ardl` program finds its data files: beside an installed program in
// <prefix>/share/ardl (the bundled models, the plot script), else in the source tree it was
// built from.
#pragma once

#include <string>

namespace ardl::app {

/// <directory of this program>/../share/ardl/<relative> when that file exists, else
/// `source_tree_path`.
std::string installed_or_source(const std::string& relative, const std::string& source_tree_path);

/// The bundled models and the plot script (python/ardl/plot.py, run as a script).
std::string default_urdf();
std::string default_mjcf();
std::string plot_script();

}  // namespace ardl::app
