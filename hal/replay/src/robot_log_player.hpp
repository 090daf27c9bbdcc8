// Plays a robot bag (io::RobotBag, recorded by hal::Recorder) through the
// HAL: the part of ReplayBackend for such bags (replay_backend.hpp).
// Internal to aimbot_hal_replay.
//
// Time: the recorded moments are the distinct receive times of every
// reading stream (scans, IMU, frames, camera_info, wheel ticks, odometry,
// pan-tilt state); advance() steps to the next one, and then each device
// shows what it showed the recorded program at that moment: take_*() the
// newest reading received by then and not yet taken, ticks()/state()/pose()/
// intrinsics() the newest value received by then. A reading whose own stamp
// goes back in its stream is dropped and counted. Commands and capture
// requests are accepted and ignored (a log cannot be driven): the frames come
// at their recorded moments.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/io/robot_bag.hpp"

namespace aimbot::hal {

class RobotLogPlayer : public Clock,
                       public DriveBase,
                       public LaserScanner,
                       public RgbdCamera,
                       public Imu,
                       public PanTilt,
                       public Odometry {
 public:
  explicit RobotLogPlayer(io::RobotBag bag);

  bool advance();
  // Devices the bag has a stream for (the laser always: the program needs it).
  RobotInterfaces interfaces();
  std::size_t size() const { return bag_.scans.size(); }
  double span_s() const { return moments_.empty() ? 0.0 : moments_.back() - moments_.front(); }
  std::size_t dropped_out_of_order() const { return dropped_; }

  Stamp now() const override { return now_; }
  void command(const Twist2&) override {}
  WheelTicks ticks() const override;
  std::optional<LaserScan> take_scan() override;
  CameraIntrinsics intrinsics() const override;
  void request_capture() override {}
  std::optional<RgbdFrame> take_frame() override;
  std::optional<ImuSample> take_sample() override;
  void command(double, double) override {}
  PanTiltState state() const override;
  std::optional<Pose2> pose() const override;

 private:
  // One stream's position: the next reading to arrive; the newest arrived.
  struct Cursor {
    std::size_t next = 0;
    std::optional<std::size_t> newest;
    bool pending = false;  // newest not yet taken
    double last_stamp = -1e300;
  };
  template <class T, class StampOf>
  void arrive(const std::vector<io::Received<T>>& stream, Cursor& c, StampOf&& stamp_of);
  template <class T>
  std::optional<T> take(const std::vector<io::Received<T>>& stream, Cursor& c);

  io::RobotBag bag_;
  std::vector<Stamp> moments_;
  std::size_t next_moment_ = 0;
  Stamp now_ = 0.0;
  Cursor scans_, imu_, frames_, info_, ticks_, odometry_, pan_tilt_;
  std::size_t dropped_ = 0;
};

}  // namespace aimbot::hal
