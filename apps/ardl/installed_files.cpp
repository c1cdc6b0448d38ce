#include "installed_files.hpp"

#include <filesystem>
#include <system_error>

namespace ardl::app {

std::string installed_or_source(const std::string& relative, const std::string& source_tree_path) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed = self.parent_path().parent_path() / "share" / "ardl" / relative;
    if (std::filesystem::is_regular_file(installed, error)) return installed.string();
  }
  return source_tree_path;
}

std::string default_urdf() { return installed_or_source("models/kuka_lwr4.urdf", ARDL_DEFAULT_URDF); }
std::string default_mjcf() { return installed_or_source("models/kuka_lwr4.xml", ARDL_DEFAULT_MJCF); }
std::string plot_script() { return installed_or_source("plot.py", ARDL_PLOT_SCRIPT); }

}  // namespace ardl::app
