#include "mujoco_capture.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

#include "ardl/sim/simulation.hpp"

namespace ardl::sim::detail {
namespace {

thread_local std::string* warning_sink = nullptr;
/// Warnings kept per sink at most: a run that warns every step must not grow without bound.
constexpr std::size_t kMaxWarningText = 64 * 1024;

// MuJoCo is C, but built with unwind tables, so an exception passes through its frames. Its
// stack pointer in mjData is left where the error struck: mj_resetData (Simulation::reset)
// restores it.
void on_error(const char* message) { throw SimulationError(std::string("MuJoCo: ") + message); }

void on_warning(const char* message) {
  if (!warning_sink) {
    std::fprintf(stderr, "MuJoCo warning: %s\n", message);
  } else if (warning_sink->size() < kMaxWarningText) {
    warning_sink->append(message);
    warning_sink->push_back('\n');
  }
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!mju_user_error) mju_user_error = on_error;
    if (!mju_user_warning) mju_user_warning = on_warning;
  });
}

WarningCapture::WarningCapture(std::string& sink) : previous_(warning_sink) { warning_sink = &sink; }
WarningCapture::~WarningCapture() { warning_sink = previous_; }

}  // namespace ardl::sim::detail
