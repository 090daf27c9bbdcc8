// The simulated robot's readings in its devices' wire formats, the inverse
// of what the real drivers parse (hal/real): an LMS1xx measurement telegram
// and a 3DM-GX1 reply. Written from the devices' telegram listings, not from
// the parsers, so a shared misreading would show as a failed round trip.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "aimbot/hal/types.hpp"

namespace aimbot::sim::devices {

// "sSN LMDscandata ..." (the body, without STX/ETX) for `scan` in the laser
// frame: DIST1 in mm at scale 1, start angle and step in 1/10000 degree with
// the device's 90 degrees straight ahead; no return (+inf) and dropouts
// (NaN) are sent as 0, as the device does; longer than 65.535 m is clipped.
std::string lms_scan_telegram(const hal::LaserScan& scan, std::uint32_t counter, double scan_rate_hz);

// The 23-byte reply to command 0x31 for `s` (REP-103 axes, orientation
// against north-west-up), in the device's axes (x ahead, y right, z down)
// with its gains; values beyond an int16 are clamped.
std::array<std::uint8_t, 23> gx1_euler_accel_rate_reply(const hal::ImuSample& s, double accel_gain_scale, double gyro_gain_scale,
                                                        std::uint16_t timer_ticks);

}  // namespace aimbot::sim::devices
