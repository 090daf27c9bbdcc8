#include "aimbot/sim/faults.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::sim {

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::kLidarSilent: return "lidar_silent";
    case FaultKind::kCameraDrop: return "camera_drop";
    case FaultKind::kExposureJump: return "exposure_jump";
    case FaultKind::kImuBiasStep: return "imu_bias_step";
    case FaultKind::kWheelSlip: return "wheel_slip";
    case FaultKind::kPerson: return "person";
    case FaultKind::kDoorClosed: return "door_closed";
    case FaultKind::kKidnap: return "kidnap";
  }
  return "?";
}

namespace {

bool any_active(const std::vector<Fault>& faults, FaultKind kind, double t_s) {
  return std::any_of(faults.begin(), faults.end(), [&](const Fault& f) { return f.kind == kind && f.active(t_s); });
}

}  // namespace

bool FaultSchedule::lidar_silent(double t_s) const { return any_active(faults, FaultKind::kLidarSilent, t_s); }
bool FaultSchedule::camera_dropped(double t_s) const { return any_active(faults, FaultKind::kCameraDrop, t_s); }

double FaultSchedule::exposure_gain(double t_s) const {
  double g = 1.0;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kExposureJump && f.active(t_s)) g *= f.gain;
  return g;
}

double FaultSchedule::extra_gyro_bias_radps(double t_s) const {
  double b = 0.0;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kImuBiasStep && f.active(t_s)) b += f.gyro_bias_radps;
  return b;
}

double FaultSchedule::slip(double t_s) const {
  double s = 0.0;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kWheelSlip && f.active(t_s)) s = std::max(s, f.slip);
  return s;
}

std::vector<const Fault*> FaultSchedule::kidnaps_between(double t0_s, double t1_s) const {
  std::vector<const Fault*> out;
  for (const Fault& f : faults)
    if (f.kind == FaultKind::kKidnap && f.at_s > t0_s && f.at_s <= t1_s) out.push_back(&f);
  return out;
}

std::vector<MovingObstacle> FaultSchedule::obstacles() const {
  std::vector<MovingObstacle> out;
  for (const Fault& f : faults) {
    if (f.kind != FaultKind::kPerson && f.kind != FaultKind::kDoorClosed) continue;
    MovingObstacle o;
    o.waypoints_m = {f.at_m};
    o.speed_mps = 0.0;
    o.yields = false;
    if (f.kind == FaultKind::kPerson) {
      o.shape.radius_m = 0.25;
      o.shape.height_m = 1.7;
    } else {  // a shut door: a post as wide as the doorway, as tall as a door
      o.shape.radius_m = 0.5 * f.width_m;
      o.shape.height_m = 2.0;
      o.shape.diffuse_rgb = Eigen::Vector3f(0.55f, 0.35f, 0.2f);
    }
    o.appear_s = f.at_s;
    o.leave_s = f.end_s();
    out.push_back(o);
  }
  return out;
}

FaultSchedule read_faults(const io::CheckedYaml& scenario) {
  using io::CheckedYaml;
  FaultSchedule s;
  for (const CheckedYaml& y : scenario.child_list("faults")) {
    Fault f;
    f.kind = y.choice<FaultKind>("kind", FaultKind::kLidarSilent,
                                 {{"lidar_silent", FaultKind::kLidarSilent}, {"camera_drop", FaultKind::kCameraDrop},
                                  {"exposure_jump", FaultKind::kExposureJump}, {"imu_bias_step", FaultKind::kImuBiasStep},
                                  {"wheel_slip", FaultKind::kWheelSlip}, {"person", FaultKind::kPerson},
                                  {"door_closed", FaultKind::kDoorClosed}, {"kidnap", FaultKind::kKidnap}});
    if (!y.has("kind")) throw input_error(y.file(), y.where("kind"), "missing required key");
    f.at_s = y.number("at_s", 0.0, 1e6);
    const bool timed = f.kind == FaultKind::kLidarSilent || f.kind == FaultKind::kCameraDrop || f.kind == FaultKind::kWheelSlip;
    if (timed) f.duration_s = y.number("duration_s", 0.001, 1e6);  // required: a window
    else if (f.kind != FaultKind::kKidnap && f.kind != FaultKind::kDoorClosed) f.duration_s = y.number("duration_s", 0.0, 0.0, 1e6);
    switch (f.kind) {
      case FaultKind::kExposureJump: f.gain = y.number("gain", 0.05, 20.0); break;
      case FaultKind::kImuBiasStep: f.gyro_bias_radps = y.number("gyro_bias_radps", -1.0, 1.0); break;
      case FaultKind::kWheelSlip: f.slip = y.number("slip", 0.0, 1.0); break;
      case FaultKind::kDoorClosed: f.width_m = y.number("width_m", f.width_m, 0.3, 3.0); [[fallthrough]];
      case FaultKind::kPerson: f.at_m = Eigen::Vector2d(y.number("x_m", -1e4, 1e4), y.number("y_m", -1e4, 1e4)); break;
      case FaultKind::kKidnap:
        f.to = Eigen::Vector3d(y.number("x_m", -1e4, 1e4), y.number("y_m", -1e4, 1e4),
                               y.number("yaw_deg", 0.0, -360.0, 360.0) * M_PI / 180.0);
        f.resume_waypoint = y.integer("resume_waypoint", 0, 0, 100000);
        break;
      default: break;
    }
    s.faults.push_back(f);
  }
  return s;
}

}  // namespace aimbot::sim
