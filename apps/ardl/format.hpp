// Number formatting for the command-line output: significant digits, never "-0.00000".
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace ardl::app {

/// x with `digits` significant digits (%g style: 1.2346e-05, 0.12346, 123.46); exact zeros print
/// as "0" and a negative zero as "0".
inline std::string sig(double x, int digits = 5) {
  if (x == 0.0) return "0";
  if (std::isnan(x)) return "nan";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

/// sig(x) right-aligned in `width` characters.
inline std::string column(double x, int width = 12, int digits = 5) {
  std::string s = sig(x, digits);
  return s.size() < static_cast<std::size_t>(width) ? std::string(width - s.size(), ' ') + s : " " + s;
}

}  // namespace ardl::app
