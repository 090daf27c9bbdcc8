#include "aimbot/hal/real/openni2_camera.hpp"

#include <OpenNI.h>

#include <cmath>
#include <cstring>
#include <mutex>

#include "aimbot/hal/real/serial_port.hpp"  // DeviceError

namespace aimbot::hal::real {
namespace {

// OpenNI2 is initialised once per process and never shut down while a
// camera may still use it.
void initialise_openni() {
  static std::once_flag once;
  static openni::Status status = openni::STATUS_OK;
  std::call_once(once, [] { status = openni::OpenNI::initialize(); });
  if (status != openni::STATUS_OK) throw DeviceError(std::string("OpenNI2: ") + openni::OpenNI::getExtendedError());
}

}  // namespace

struct OpenNi2Camera::Device {
  openni::Device device;
  openni::VideoStream depth, colour;
  bool has_colour = false;
};

OpenNi2Camera::OpenNi2Camera(const OpenNi2Config& config, const RobotDescription& robot, const PanTilt* pan_tilt, const Clock& clock)
    : config_(config), robot_(robot), pan_tilt_(pan_tilt), clock_(clock), device_(std::make_unique<Device>()) {
  initialise_openni();
  const std::string name = config_.uri.empty() ? "(any)" : config_.uri;
  if (device_->device.open(config_.uri.empty() ? openni::ANY_DEVICE : config_.uri.c_str()) != openni::STATUS_OK)
    throw DeviceError("OpenNI2 device " + name + ": " + openni::OpenNI::getExtendedError());
  if (device_->depth.create(device_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK || device_->depth.start() != openni::STATUS_OK)
    throw DeviceError("OpenNI2 device " + name + ": no depth stream: " + openni::OpenNI::getExtendedError());
  device_->has_colour = device_->device.hasSensor(openni::SENSOR_COLOR) &&
                        device_->colour.create(device_->device, openni::SENSOR_COLOR) == openni::STATUS_OK &&
                        device_->colour.start() == openni::STATUS_OK;
  const bool registered = device_->has_colour && device_->device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) &&
                          device_->device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) == openni::STATUS_OK;
  const openni::VideoMode mode = device_->depth.getVideoMode();
  intrinsics_.width_px = mode.getResolutionX();
  intrinsics_.height_px = mode.getResolutionY();
  const double hfov = device_->depth.getHorizontalFieldOfView(), vfov = device_->depth.getVerticalFieldOfView();
  intrinsics_.fx_px = 0.5 * intrinsics_.width_px / std::tan(0.5 * hfov);
  intrinsics_.fy_px = 0.5 * intrinsics_.height_px / std::tan(0.5 * vfov);
  intrinsics_.cx_px = 0.5 * intrinsics_.width_px;
  intrinsics_.cy_px = 0.5 * intrinsics_.height_px;
  worker_.update([&](Status& s) {
    s.colour_missing = !device_->has_colour;
    s.registered = registered;
  });
  worker_.start([this] { run(); });
}

OpenNi2Camera::~OpenNi2Camera() {
  worker_.stop();
  device_->depth.stop();
  if (device_->has_colour) device_->colour.stop();
}

void OpenNi2Camera::run() {
  const int timeout_ms = static_cast<int>(config_.frame_timeout_s * 1000);
  while (!worker_.stopping()) {
    openni::VideoStream* streams[] = {&device_->depth};
    int ready = -1;
    openni::VideoFrameRef depth;
    if (openni::OpenNI::waitForAnyStream(streams, 1, &ready, timeout_ms) != openni::STATUS_OK ||
        device_->depth.readFrame(&depth) != openni::STATUS_OK || !depth.isValid() ||
        depth.getVideoMode().getPixelFormat() != openni::PIXEL_FORMAT_DEPTH_1_MM) {
      worker_.update([](Status& s) { ++s.timeouts; });
      continue;
    }
    RgbdFrame f;
    f.stamp = clock_.now();
    f.intrinsics = intrinsics_;
    f.intrinsics.width_px = depth.getWidth();
    f.intrinsics.height_px = depth.getHeight();
    const std::size_t n = static_cast<std::size_t>(depth.getWidth()) * static_cast<std::size_t>(depth.getHeight());
    if (static_cast<std::size_t>(depth.getDataSize()) < n * sizeof(openni::DepthPixel)) {
      worker_.update([](Status& s) { ++s.timeouts; });
      continue;
    }
    const auto* mm = static_cast<const openni::DepthPixel*>(depth.getData());
    f.depth_m.resize(n);
    for (std::size_t i = 0; i < n; ++i) f.depth_m[i] = static_cast<float>(mm[i]) * 0.001f;
    f.rgb.assign(3 * n, 128);
    openni::VideoFrameRef colour;
    if (device_->has_colour && device_->colour.readFrame(&colour) == openni::STATUS_OK && colour.isValid() &&
        colour.getWidth() == depth.getWidth() && colour.getHeight() == depth.getHeight() &&
        colour.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_RGB888 && static_cast<std::size_t>(colour.getDataSize()) >= 3 * n)
      std::memcpy(f.rgb.data(), colour.getData(), 3 * n);
    const PanTiltState ptu = pan_tilt_ ? pan_tilt_->state() : PanTiltState{};
    f.T_base_camera = robot_.T_base_camera(ptu.pan_rad, ptu.tilt_rad);
    worker_.publish(std::move(f));
    worker_.update([](Status& s) { ++s.frames; });
  }
}

}  // namespace aimbot::hal::real
