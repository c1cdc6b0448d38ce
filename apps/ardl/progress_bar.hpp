// A one-line progress bar on a terminal; silent when stderr is not one (logs, CI, pipes).
#pragma once

#include <cstdio>
#include <string>

#include <unistd.h>

namespace ardl::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = isatty(fileno(stderr)) != 0)
      : label_(std::move(label)), enabled_(enabled) {}
  ~ProgressBar() { finish(); }

  void update(double fraction) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100.0 * fraction + 0.5);
    if (percent == shown_) return;
    shown_ = percent;
    const int width = 30, filled = width * percent / 100;
    std::fprintf(stderr, "\r  %-20s [%s%s] %3d%%", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), percent);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && shown_ >= 0) std::fprintf(stderr, "\n");
    enabled_ = false;
  }

 private:
  std::string label_;
  bool enabled_;
  int shown_ = -1;
};

}  // namespace ardl::app
