// Role interfaces the stack talks to. Each backend (sim, replay, real)
// implements them; the stack never knows which one it has.
//
// Contract shared by all: calls are made from one thread; `take_*()` reads
// return the newest reading not yet taken (nullopt when none arrived since
// the last call), so a consumer running slower than a sensor drops readings
// instead of queueing them. Readers never block. Every stamp is on the
// backend's Clock (see hal::Stamp). Time moves only when the backend
// advances (hal::Backend); nothing the robot program calls advances it.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"

namespace aimbot::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // The backend's time (hal::Stamp): simulated, a log's, or the robot's.
  virtual Stamp now() const = 0;
};

class DriveBase {
 public:
  virtual ~DriveBase() = default;
  // Body twist command; the backend clamps it to the robot's limits and
  // holds it until the next command.
  virtual void command(const Twist2& twist) = 0;
  virtual WheelTicks ticks() const = 0;
};

class LaserScanner {
 public:
  virtual ~LaserScanner() = default;
  // The newest scan, or nullopt when none arrived since the last call.
  virtual std::optional<LaserScan> take_scan() = 0;
};

class RgbdCamera {
 public:
  virtual ~RgbdCamera() = default;
  virtual CameraIntrinsics intrinsics() const = 0;
  // Asks for one frame of the scene as it is from now on (after the PTU and
  // the base settled: the caller waits for that). It arrives through
  // take_frame() with a stamp >= now(), after the backend advanced; a camera
  // that streams anyway delivers its next frame. Requests do not queue: a
  // second request before the frame arrived is the same request.
  virtual void request_capture() = 0;
  // The newest frame, or nullopt when none arrived since the last call.
  virtual std::optional<RgbdFrame> take_frame() = 0;
};

class Imu {
 public:
  virtual ~Imu() = default;
  virtual std::optional<ImuSample> take_sample() = 0;
};

// Odometry that a backend delivers already integrated (ROS /odom, CARMEN
// ODOM): the base pose in the odom frame at the newest reading. Backends with
// raw encoders (DriveBase::ticks) may leave it out.
class Odometry {
 public:
  virtual ~Odometry() = default;
  virtual std::optional<Pose2> pose() const = 0;
};

class PanTilt {
 public:
  virtual ~PanTilt() = default;
  // Angles are clamped to the joint limits of the robot description.
  virtual void command(double pan_rad, double tilt_rad) = 0;
  virtual PanTiltState state() const = 0;
};

}  // namespace aimbot::hal
