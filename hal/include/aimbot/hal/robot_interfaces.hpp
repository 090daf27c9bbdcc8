// The HAL seam: what one backend (hal::Backend) hands the stack: `sim` (the
// simulator), `replay` (recorded logs), later `real` (drivers). The stack,
// given a RobotInterfaces, cannot tell which it has.
// Pointers are non-owning; the backend outlives every user. A backend
// without a sensor leaves its pointer null.
#pragma once

#include <string>

#include "aimbot/hal/interfaces.hpp"

namespace aimbot::hal {

struct RobotInterfaces {
  Clock* clock = nullptr;
  DriveBase* drive = nullptr;
  LaserScanner* laser = nullptr;
  RgbdCamera* camera = nullptr;
  Imu* imu = nullptr;
  PanTilt* pan_tilt = nullptr;
  Odometry* odometry = nullptr;  // integrated odometry (replay of recorded logs)
};

enum class BackendKind { kSim, kReplay, kReal };

// Names as written in config files: "sim", "replay", "real".
inline bool parse_backend(const std::string& name, BackendKind* out) {
  if (name == "sim") *out = BackendKind::kSim;
  else if (name == "replay") *out = BackendKind::kReplay;
  else if (name == "real") *out = BackendKind::kReal;
  else return false;
  return true;
}

}  // namespace aimbot::hal
