// The replay HAL backend: plays a recorded laser log (ROS 1 bag or CARMEN
// log, read by io::read_laser_log) through the HAL, so the stack runs on
// recorded data exactly as on the simulator or the robot. Time is the log's
// (hal::Stamp: the log's own stamps, never going back: a record stamped
// before its predecessor is dropped and counted): advance() steps to the
// next scan; the clock, the scanner and the odometry then show that moment.
// Owns its log; the interfaces it hands out live as long as it does.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "aimbot/hal/backend.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/io/laser_log.hpp"

namespace aimbot::hal {

class ReplayBackend : public Backend, public Clock, public LaserScanner, public Odometry {
 public:
  explicit ReplayBackend(io::LaserLog log);
  // Reads a log file; throws InputError naming it.
  static ReplayBackend open(const std::string& path);

  // Moves to the next recorded scan; false at the end of the log.
  bool advance() override;
  // Records dropped because their stamp went back in time.
  std::size_t dropped_out_of_order() const { return dropped_; }
  std::size_t size() const { return log_.records.size(); }
  double span_s() const;

  Stamp now() const override { return now_; }
  std::optional<LaserScan> take_scan() override;
  std::optional<Pose2> pose() const override;
  RobotInterfaces interfaces() override;

 private:
  io::LaserLog log_;
  std::size_t next_ = 0;
  Stamp now_ = 0.0;
  bool scan_pending_ = false;
  std::size_t dropped_ = 0;
};

}  // namespace aimbot::hal
