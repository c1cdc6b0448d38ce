// MuJoCo's process-wide error and warning callbacks, routed into ARDL (internal).
#pragma once

#include <string>

namespace ardl::sim::detail {

/// Installs, once per process, MuJoCo error and warning handlers where none is installed: an
/// error throws SimulationError (MuJoCo's default prints and exits the process), a warning is
/// appended to the sink of the calling thread (see WarningCapture) or else printed to stderr.
void install_mujoco_handlers();

/// While alive, MuJoCo warnings raised on this thread are appended to `sink`, one per line.
class WarningCapture {
 public:
  explicit WarningCapture(std::string& sink);
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;

 private:
  std::string* previous_;
};

}  // namespace ardl::sim::detail
