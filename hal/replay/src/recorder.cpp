// The recording HAL decorators (recorder.hpp).
#include "aimbot/hal/recorder.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/rosbag_writer.hpp"

namespace aimbot::hal {
namespace {

bool same(const WheelTicks& a, const WheelTicks& b) { return a.stamp == b.stamp && a.left == b.left && a.right == b.right; }
bool same(const PanTiltState& a, const PanTiltState& b) {
  return a.stamp == b.stamp && a.pan_rad == b.pan_rad && a.tilt_rad == b.tilt_rad && a.moving == b.moving;
}
bool same(const Pose2& a, const Pose2& b) { return a.x_m == b.x_m && a.y_m == b.y_m && a.yaw_rad == b.yaw_rad; }
bool same(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px && a.fx_px == b.fx_px && a.fy_px == b.fy_px &&
         a.cx_px == b.cx_px && a.cy_px == b.cy_px;
}

struct Devices;

}  // namespace

struct Recorder::Core {
  Core(const std::string& path, const RobotInterfaces& in, const io::RobotBagTopics& topics);
  ~Core();

  RobotInterfaces inner;
  io::RosbagWriter writer;
  bool recording = true;
  std::string error;
  std::optional<WheelTicks> last_ticks;
  std::optional<PanTiltState> last_pan_tilt;
  std::optional<Pose2> last_odometry;
  std::optional<CameraIntrinsics> last_intrinsics;
  std::unique_ptr<Devices> devices;  // the decorators, pointing here

  // Runs one write unless recording stopped; a failure stops it.
  template <class F>
  void record(F&& write) {
    if (!recording) return;
    try {
      write(inner.clock->now());
    } catch (const std::exception& e) {
      error = e.what();
      recording = false;
    }
  }

  // Writes `value` when it differs from the last one written.
  template <class T, class F>
  void record_changed(std::optional<T>& last, const T& value, F&& write) {
    if (last && same(*last, value)) return;
    last = value;
    record([&](Stamp now) { write(now, value); });
  }
};

namespace {

using Core = Recorder::Core;

struct Drive : DriveBase {
  Core* c;
  explicit Drive(Core* core) : c(core) {}
  void command(const Twist2& twist) override {
    c->inner.drive->command(twist);
    c->record([&](Stamp now) { c->writer.drive_command(now, twist); });
  }
  WheelTicks ticks() const override {
    const WheelTicks t = c->inner.drive->ticks();
    c->record_changed(c->last_ticks, t, [&](Stamp now, const WheelTicks& v) { c->writer.wheel_ticks(now, v); });
    return t;
  }
};

struct Laser : LaserScanner {
  Core* c;
  explicit Laser(Core* core) : c(core) {}
  std::optional<LaserScan> take_scan() override {
    std::optional<LaserScan> s = c->inner.laser->take_scan();
    if (s) c->record([&](Stamp now) { c->writer.scan(now, *s); });
    return s;
  }
};

struct Camera : RgbdCamera {
  Core* c;
  explicit Camera(Core* core) : c(core) {}
  CameraIntrinsics intrinsics() const override {
    const CameraIntrinsics i = c->inner.camera->intrinsics();
    c->record_changed(c->last_intrinsics, i, [&](Stamp now, const CameraIntrinsics& v) { c->writer.camera_info(now, v); });
    return i;
  }
  void request_capture() override {
    c->inner.camera->request_capture();
    c->record([&](Stamp now) { c->writer.capture_request(now); });
  }
  std::optional<RgbdFrame> take_frame() override {
    std::optional<RgbdFrame> f = c->inner.camera->take_frame();
    if (f) c->record([&](Stamp now) { c->writer.frame(now, *f); });
    return f;
  }
};

struct ImuView : Imu {
  Core* c;
  explicit ImuView(Core* core) : c(core) {}
  std::optional<ImuSample> take_sample() override {
    std::optional<ImuSample> s = c->inner.imu->take_sample();
    if (s) c->record([&](Stamp now) { c->writer.imu(now, *s); });
    return s;
  }
};

struct Ptu : PanTilt {
  Core* c;
  explicit Ptu(Core* core) : c(core) {}
  void command(double pan_rad, double tilt_rad) override {
    c->inner.pan_tilt->command(pan_rad, tilt_rad);
    c->record([&](Stamp now) { c->writer.pan_tilt_command(now, pan_rad, tilt_rad); });
  }
  PanTiltState state() const override {
    const PanTiltState s = c->inner.pan_tilt->state();
    c->record_changed(c->last_pan_tilt, s, [&](Stamp now, const PanTiltState& v) { c->writer.pan_tilt_state(now, v); });
    return s;
  }
};

struct OdometryView : Odometry {
  Core* c;
  explicit OdometryView(Core* core) : c(core) {}
  std::optional<Pose2> pose() const override {
    const std::optional<Pose2> p = c->inner.odometry->pose();
    if (p) c->record_changed(c->last_odometry, *p, [&](Stamp now, const Pose2& v) { c->writer.odometry(now, v); });
    return p;
  }
};

// The decorators, owned by the core.
struct Devices {
  Drive drive;
  Laser laser;
  Camera camera;
  ImuView imu;
  Ptu pan_tilt;
  OdometryView odometry;
};

}  // namespace

Recorder::Core::Core(const std::string& path, const RobotInterfaces& in, const io::RobotBagTopics& topics)
    : inner(in), writer(path, topics),
      devices(new Devices{Drive(this), Laser(this), Camera(this), ImuView(this), Ptu(this), OdometryView(this)}) {}

Recorder::Core::~Core() = default;

Recorder::Recorder(const std::string& bag_path, const RobotInterfaces& inner, const io::RobotBagTopics& topics) {
  if (!inner.clock) throw InputError(bag_path + ": recording needs the backend's clock (it has none)");
  auto core = std::make_unique<Core>(bag_path, inner, topics);
  Devices& d = *core->devices;
  decorated_.clock = inner.clock;
  decorated_.drive = inner.drive ? &d.drive : nullptr;
  decorated_.laser = inner.laser ? &d.laser : nullptr;
  decorated_.camera = inner.camera ? &d.camera : nullptr;
  decorated_.imu = inner.imu ? &d.imu : nullptr;
  decorated_.pan_tilt = inner.pan_tilt ? &d.pan_tilt : nullptr;
  decorated_.odometry = inner.odometry ? &d.odometry : nullptr;
  core_ = std::move(core);
}

Recorder::~Recorder() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
}

void Recorder::close() {
  core_->recording = false;
  try {
    core_->writer.close();
  } catch (const std::exception& e) {
    if (core_->error.empty()) core_->error = e.what();
  }
  if (!core_->error.empty()) throw InputError(core_->error);
}

bool Recorder::failed() const { return !core_->error.empty(); }
const std::string& Recorder::error() const { return core_->error; }
const std::string& Recorder::path() const { return core_->writer.path(); }
std::size_t Recorder::messages_written() const { return core_->writer.messages_written(); }

}  // namespace aimbot::hal
