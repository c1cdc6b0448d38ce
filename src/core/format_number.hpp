// Numbers in messages: the shortest decimal text that reads back as the same double, so a figure
// that decides a check is never rounded onto the threshold ("norm 1" for 1 - 2.5e-7).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ardl::detail {

inline std::string format_number(double x) {
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

}  // namespace ardl::detail
