// Small helpers of the navigator's two source files.
#pragma once

#include <cstdio>
#include <string>

namespace aimbot::stack::navigation::detail {

inline std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace aimbot::stack::navigation::detail
