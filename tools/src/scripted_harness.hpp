// The scripted test harness of the older scenarios. It is NOT the robot: it
// steers the simulated base on ground truth (waypoints, or stops where it
// points the pan-tilt unit and asks for camera frames), while the robot
// program only senses (it maps, localizes and saves the frames it gets).
// Navigation by the robot itself is the goals and scan_tour tasks.
#pragma once

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/sim/simulator.hpp"

namespace aimbot::tools {

struct ScriptedDrive {
  std::vector<Eigen::Vector2d> waypoints_m;
  int loops = 1;
  double speed_mps = 0.3;
  double yaw_rate_dps = 45.0;
  double reach_radius_m = 0.10;
};

struct CameraCapture {
  double every_m = 0.0;  // 0: no distance-triggered frames
  int max_frames = 0;    // 0: unlimited
  double pan_deg = 0.0;
  double tilt_deg = 0.0;
  bool save_frames = false;
};

struct ScanStop {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  std::optional<double> yaw_rad;
  std::vector<std::pair<double, double>> shots_deg;  // (pan, tilt)
};

// Turn toward the waypoint, then drive with a heading correction, slowing
// near it so the reach radius is not overshot. Steers on the given pose.
hal::Twist2 follow_waypoint(const hal::Pose2& pose, const Eigen::Vector2d& goal, double speed_mps, double yaw_rate_radps);

class ScriptedHarness {
 public:
  ScriptedHarness(const ScriptedDrive& drive, const CameraCapture& capture, std::vector<ScanStop> stops, double settle_s,
                  sim::Simulator& sim);
  // Before each backend step: commands the base and the PTU and asks for
  // frames, on the simulator's true pose.
  void step();
  bool done() const { return done_; }
  // After a kidnapping, continue from this waypoint.
  void resume_at(std::size_t waypoint);

 private:
  void step_waypoints(const hal::Pose2& pose);
  void step_stops(const hal::Pose2& pose);
  ScriptedDrive drive_;
  CameraCapture capture_;
  std::vector<ScanStop> stops_;
  double settle_s_;
  sim::Simulator& sim_;
  std::size_t waypoint_ = 0, stop_ = 0, shot_ = 0;
  int loop_ = 0;
  bool done_ = false;
  double next_capture_m_ = 0.0;
  int captured_ = 0;
  enum class Phase { kDrive, kTurn, kAim, kSettle } phase_ = Phase::kDrive;
  double settle_until_s_ = 0.0;
};

}  // namespace aimbot::tools
