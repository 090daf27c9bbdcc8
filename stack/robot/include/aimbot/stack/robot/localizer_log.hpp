// The localizer's inputs, logged as they are given (a mission's checkpoint,
// checkpoint.hpp): wheel odometry, IMU samples and LiDAR scans, in call
// order, as exact binary values. Replaying a log's first `bytes` into a fresh
// Localizer with the same options rebuilds exactly the state it had (SLAM is
// deterministic and single-threaded), so a resumed mission keeps its SLAM map
// and graph instead of starting a new one.
//
// Format: "AIMBOTLL1\n", then records: kind byte ('O', 'I' or 'S'), then
// little-endian doubles, floats and counts (see localizer_log.cpp). Reading
// checks every length against the bytes left: a truncated or corrupt log is
// an InputError naming the file and the byte offset, never a crash.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/robot/localizer.hpp"

namespace aimbot::stack::robot {

class LocalizerLogWriter {
 public:
  // Truncates `path` (its folder must exist). InputError when it cannot.
  explicit LocalizerLogWriter(const std::string& path);
  // Appends to a log whose first `keep_bytes` are kept (a resumed run).
  LocalizerLogWriter(const std::string& path, std::uint64_t keep_bytes);
  void odometry(const hal::Pose2& T_wheel_base, hal::Stamp stamp);
  void imu(const hal::ImuSample& s);
  void scan(const hal::LaserScan& s);
  // Flushes to the file; returns the log's length in bytes.
  std::uint64_t flush();

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t bytes_ = 0;
};

// What a replay ended with: the last odometry pose fed (the wheel
// odometry's pose to go on from) and how many records it replayed.
struct LocalizerReplay {
  hal::Pose2 last_odometry;
  std::size_t records = 0;
};

// Feeds the first `bytes` of the log at `path` into `localizer`.
LocalizerReplay replay_localizer_log(const std::string& path, std::uint64_t bytes, Localizer& localizer);

}  // namespace aimbot::stack::robot
