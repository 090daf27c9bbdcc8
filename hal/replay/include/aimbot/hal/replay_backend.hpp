// The replay HAL backend: plays a recorded log through the HAL, so the stack
// runs on recorded data exactly as on the simulator or the robot. Two kinds:
//  - a laser log (CARMEN log or a ROS 1 bag of /scan and /odom, read by
//    io::read_laser_log): the clock, the scanner and integrated odometry;
//  - a robot bag (io/robot_bag.hpp, written by hal::Recorder; a .bag for
//    which io::is_robot_bag holds): every recorded stream on the HAL clock of
//    the recording, at each recorded moment what the recorded program saw
//    (the drive base's ticks, the camera's frames with intrinsics and
//    T_base_camera, IMU, pan-tilt state, odometry when recorded); commands and
//    capture requests are accepted and ignored (src/robot_log_player.hpp).
// Laser logs: time is the log's
// (hal::Stamp: the log's own stamps, never going back: a record stamped
// before its predecessor is dropped and counted): advance() steps to the
// next scan; the clock, the scanner and the odometry then show that moment.
// Owns its log; the interfaces it hands out live as long as it does.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "aimbot/hal/backend.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/io/laser_log.hpp"
#include "aimbot/io/robot_bag.hpp"

namespace aimbot::hal {

class RobotLogPlayer;

class ReplayBackend : public Backend, public Clock, public LaserScanner, public Odometry {
 public:
  explicit ReplayBackend(io::LaserLog log);
  explicit ReplayBackend(io::RobotBag bag);
  ReplayBackend(ReplayBackend&&) noexcept;
  ReplayBackend& operator=(ReplayBackend&&) noexcept;
  ~ReplayBackend() override;
  // Reads a log file (a robot bag when it is one); throws InputError naming it.
  static ReplayBackend open(const std::string& path);
  bool is_robot_bag() const { return player_ != nullptr; }

  // Moves to the next recorded scan (robot bag: moment); false at the end.
  bool advance() override;
  // Records dropped because their stamp went back in time.
  std::size_t dropped_out_of_order() const;
  std::size_t size() const;  // scans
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
  std::unique_ptr<RobotLogPlayer> player_;  // set for a robot bag
};

}  // namespace aimbot::hal
