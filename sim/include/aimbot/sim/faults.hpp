// Faults injected into a simulated run: typed events at fixed simulated
// times (a scenario's `faults:` list). Each one is what breaks on a real
// robot: a LiDAR that goes silent, dropped camera frames, an exposure jump,
// a gyro bias step, wheels slipping, a person stopping in a doorway, a door
// shut, the robot carried away (kidnapped). The stack is told nothing; it
// sees only what its sensors then give.
//
// Effects are pure functions of the time (so a resumed run sees the same
// world), except a kidnapping, an event applied when time crosses at_s.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/sim/physics.hpp"

namespace aimbot::sim {

enum class FaultKind {
  kLidarSilent,   // no scans for duration_s
  kCameraDrop,    // requested frames are lost for duration_s
  kExposureJump,  // colour gain times `gain` from at_s on (for duration_s if > 0)
  kImuBiasStep,   // gyro z bias grows by gyro_bias_radps from at_s on
  kWheelSlip,     // the base moves (1 - slip) of what its wheels turn, for duration_s
  kPerson,        // a person stands at at_m for duration_s (0: stays)
  kDoorClosed,    // a door of width_m shuts at at_m (stays shut)
  kKidnap,        // the robot is carried to `to` at at_s (odometry does not see it)
};
const char* to_string(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kLidarSilent;
  double at_s = 0.0;
  double duration_s = 0.0;  // 0: until the end of the run
  double gain = 1.0;              // kExposureJump
  double gyro_bias_radps = 0.0;   // kImuBiasStep
  double slip = 0.0;              // kWheelSlip, 0..1
  Eigen::Vector2d at_m = Eigen::Vector2d::Zero();  // kPerson, kDoorClosed
  double width_m = 0.9;           // kDoorClosed: the doorway's width
  Eigen::Vector3d to = Eigen::Vector3d::Zero();    // kKidnap: x_m, y_m, yaw_rad
  int resume_waypoint = 0;  // kKidnap, for a scripted drive: the waypoint it goes on from

  double end_s() const { return duration_s > 0.0 ? at_s + duration_s : std::numeric_limits<double>::infinity(); }
  bool active(double t_s) const { return t_s >= at_s && t_s < end_s(); }
};

// The faults in force at a time.
struct FaultSchedule {
  std::vector<Fault> faults;

  bool lidar_silent(double t_s) const;
  bool camera_dropped(double t_s) const;
  double exposure_gain(double t_s) const;    // product of the active jumps
  double extra_gyro_bias_radps(double t_s) const;
  double slip(double t_s) const;             // the largest active slip
  // Kidnappings whose time lies in (t0_s, t1_s].
  std::vector<const Fault*> kidnaps_between(double t0_s, double t1_s) const;
  // People and doors as obstacles standing still, present over their
  // faults' time windows.
  std::vector<MovingObstacle> obstacles() const;
};

// Reads a `faults:` list (each entry a mapping with `kind` and its keys;
// unknown keys are errors naming the entry).
FaultSchedule read_faults(const io::CheckedYaml& scenario);

}  // namespace aimbot::sim
