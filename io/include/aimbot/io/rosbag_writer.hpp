// Writes a robot's run to a ROS 1 bag (v2.0, uncompressed) in standard
// message types: topics, types and the stamp mapping are in robot_bag.hpp,
// whose read_robot_bag reads it back.
//
// Each write takes `received_s`, the HAL clock when the reading or command
// passed the seam (the bag time), and the value (whose own stamp, where it
// has one, is the header stamp). The bag is written to PATH.active and
// renamed to PATH by close(), as `rosbag record` does, so PATH is never a
// half-written bag.
// Errors: InputError "PATH: ..." naming the file (and the topic for a bad
// value): the file cannot be created (missing or read-only folder), a write
// fails (disk full), a stamp cannot be ROS time (not finite, <= -1 s, or
// >= 4294967294 s), a frame's sizes disagree with its intrinsics. After a
// failed write the writer is broken: later writes throw the same error.
#pragma once

#include <memory>
#include <string>

#include "aimbot/hal/types.hpp"
#include "aimbot/io/robot_bag.hpp"

namespace aimbot::io {

class RosbagWriter {
 public:
  explicit RosbagWriter(const std::string& path, const RobotBagTopics& topics = {});
  // Closes an open bag; errors are then only printed (call close() to get them).
  ~RosbagWriter();
  RosbagWriter(const RosbagWriter&) = delete;
  RosbagWriter& operator=(const RosbagWriter&) = delete;

  void scan(hal::Stamp received_s, const hal::LaserScan& scan);
  void imu(hal::Stamp received_s, const hal::ImuSample& sample);
  // Depth, colour, camera_info and tf, all with header stamp frame.stamp.
  void frame(hal::Stamp received_s, const hal::RgbdFrame& frame);
  void camera_info(hal::Stamp received_s, const hal::CameraIntrinsics& intrinsics);
  void wheel_ticks(hal::Stamp received_s, const hal::WheelTicks& ticks);
  void odometry(hal::Stamp received_s, const hal::Pose2& T_odom_base);
  void pan_tilt_state(hal::Stamp received_s, const hal::PanTiltState& state);
  void drive_command(hal::Stamp received_s, const hal::Twist2& twist);
  void pan_tilt_command(hal::Stamp received_s, double pan_rad, double tilt_rad);
  void capture_request(hal::Stamp received_s);

  // Writes the index and renames PATH.active to PATH. Idempotent.
  void close();
  bool is_open() const;
  const std::string& path() const { return path_; }
  std::size_t messages_written() const;

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aimbot::io
