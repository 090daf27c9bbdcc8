// Records a robot's run to a ROS 1 bag (io/robot_bag.hpp: topics, types,
// stamps) by standing in the HAL seam: the robot program gets interfaces()
// instead of the backend's, every call goes to the backend's device
// unchanged and returns its answer unchanged, and what passed is written,
// with the backend's clock at that moment as the bag time:
//  - each scan, IMU sample and camera frame the program took (take_*
//    returning a value; a frame with its camera_info and T_base_camera on /tf);
//  - each command: DriveBase::command, PanTilt::command, request_capture;
//  - wheel ticks, pan-tilt state, integrated odometry and the camera
//    intrinsics whenever read with a new value (a reading equal to the last
//    one written, stamp included, is not written again).
// The replay backend (replay_backend.hpp) plays such a bag back into the same
// program: at every recorded moment the clock and each device show what they
// showed then, so a deterministic program computes the same output.
//
// Errors. The constructor throws InputError naming the bag when it cannot be
// created. A failed write (disk full, a stamp ROS time cannot hold) does not
// throw into the robot program: recording stops, the robot goes on, failed()
// turns true with error() naming the bag and topic, and close() throws it as
// InputError. The caller (the runner) polls failed() or, at the latest,
// calls close(). The inner devices must outlive the recorder, the recorder
// every user of its interfaces. One thread, as every HAL interface.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/io/robot_bag.hpp"

namespace aimbot::hal {

class Recorder {
 public:
  // Needs inner.clock (the bag time); the other devices may be null.
  Recorder(const std::string& bag_path, const RobotInterfaces& inner, const io::RobotBagTopics& topics = {});
  // Closes the bag when close() was not called; a failure is then printed to stderr.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // The recording interfaces: the inner clock itself, every other device
  // decorated (null where the inner one is null).
  RobotInterfaces interfaces() const { return decorated_; }

  // Finishes the bag (index, rename from PATH.active to PATH); InputError
  // with the first failure when anything could not be written. Idempotent;
  // after it the interfaces still forward but record nothing.
  void close();
  bool failed() const;
  const std::string& error() const;
  const std::string& path() const;
  std::size_t messages_written() const;

  struct Core;  // the writer and the last values written (recorder.cpp)

 private:
  std::unique_ptr<Core> core_;
  RobotInterfaces decorated_;
};

}  // namespace aimbot::hal
