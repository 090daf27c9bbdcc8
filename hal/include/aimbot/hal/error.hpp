// The three error tiers (Drake style):
//  - AIMBOT_DEBUG_ASSERT: cheap invariants, compiled out in release builds;
//  - AIMBOT_CHECK: always-on checks for programming errors; throws LogicError;
//  - InputError: bad user input (files, config, command line). Its message is
//    one line naming the file and the key or line; the `aimbot` command prints
//    it and exits with status 2.
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace aimbot {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds "FILE: WHERE: WHAT" (WHERE may be empty).
inline InputError input_error(const std::string& file, const std::string& where, const std::string& what) {
  return InputError(where.empty() ? file + ": " + what : file + ": " + where + ": " + what);
}

class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace aimbot

#define AIMBOT_CHECK(cond, msg)                                                                  \
  do {                                                                                           \
    if (!(cond)) throw ::aimbot::LogicError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                            ": check failed: " #cond ": " + (msg));              \
  } while (0)

#define AIMBOT_DEBUG_ASSERT(cond) assert(cond)
