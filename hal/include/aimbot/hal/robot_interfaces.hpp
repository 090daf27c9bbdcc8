// The HAL seam: what one backend hands the stack. `sim` (the simulator) is
// built now; `replay` (recorded logs) and `real` (drivers) plug in here later,
// and the stack, given a RobotInterfaces, cannot tell which it has.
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

enum class Backend { kSim, kReplay, kReal };

// Names as written in config files: "sim", "replay", "real".
inline bool parse_backend(const std::string& name, Backend* out) {
  if (name == "sim") *out = Backend::kSim;
  else if (name == "replay") *out = Backend::kReplay;
  else if (name == "real") *out = Backend::kReal;
  else return false;
  return true;
}

}  // namespace aimbot::hal
