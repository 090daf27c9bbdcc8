// The ASUS Xtion through OpenNI2 (issue 13), a hal::RgbdCamera. OpenNI2's
// types stay in openni2_camera.cpp. It opens the device at `uri` (empty: the
// first one found; OpenNI2's test driver answers to "Dummy"), streams depth
// and, when the device has one, colour, registered depth to colour where
// the device supports it; a worker hands over the newest frame (it streams
// anyway, so a capture request is served by the next frame).
// Frames: depth in mm becomes metres (0 stays invalid); colour RGB888 of the
// same size is copied, else the frame's rgb is grey (colour_missing());
// intrinsics from the depth stream's fields of view; T_base_camera from the
// pan-tilt unit's state at arrival and the robot description; the stamp is
// the robot's clock at arrival.
// Failure: no such device, or no depth stream, is a DeviceError at
// construction; a stream that stops delivering is counted in timeouts().
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/real/device_worker.hpp"
#include "aimbot/hal/robot_description.hpp"

namespace aimbot::hal::real {

struct OpenNi2Config {
  std::string uri;  // empty: any device
  double frame_timeout_s = 0.5;
};

class OpenNi2Camera : public RgbdCamera {
 public:
  // `pan_tilt` (may be null: a fixed camera at zero angles) and `clock`
  // outlive this.
  OpenNi2Camera(const OpenNi2Config& config, const RobotDescription& robot, const PanTilt* pan_tilt, const Clock& clock);
  ~OpenNi2Camera() override;
  OpenNi2Camera(const OpenNi2Camera&) = delete;
  OpenNi2Camera& operator=(const OpenNi2Camera&) = delete;

  CameraIntrinsics intrinsics() const override { return intrinsics_; }
  void request_capture() override {}
  std::optional<RgbdFrame> take_frame() override { return worker_.take(); }

  struct Status {
    std::size_t frames = 0, timeouts = 0;
    bool colour_missing = false, registered = false;
  };
  Status status() const { return worker_.status(); }

 private:
  struct Device;
  void run();
  OpenNi2Config config_;
  RobotDescription robot_;
  const PanTilt* pan_tilt_;
  const Clock& clock_;
  std::unique_ptr<Device> device_;
  CameraIntrinsics intrinsics_;
  DeviceWorker<RgbdFrame, Status> worker_;  // last: stopped first
};

}  // namespace aimbot::hal::real
