// The host's steady clock as a hal::Clock, for the drivers' tests (their
// devices and emulators run in real time).
#pragma once

#include <chrono>

#include "aimbot/hal/interfaces.hpp"

namespace aimbot::test {

class WallClock : public hal::Clock {
 public:
  hal::Stamp now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};

}  // namespace aimbot::test
