// A scenario: a world, a robot, simulator settings, a scripted drive and the
// pass criteria. Read from YAML with every key checked (unknown keys and
// out-of-range values are InputErrors naming the file and key).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/sim/physics.hpp"
#include "aimbot/sim/simulator.hpp"
#include "scan_session.hpp"
#include "scan_stops.hpp"
#include "plan_scenario.hpp"

namespace aimbot::tools {

struct DriveScript {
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

struct CriterionSpec {
  std::string metric;
  std::string op;
  double threshold = 0.0;
};

// Runs the graph SLAM stack on the simulated scans and wheel odometry.
struct SlamRun {
  bool enabled = false;
  bool use_odometry = true;
  bool loop_closure = true;
};

// Runs AMCL in the world's ground-truth map (the saved map), fed by the
// EKF or wheel odometry, from a known or unknown start, optionally with a
// kidnapping (the robot is carried elsewhere without odometry noticing).
struct LocalizationRun {
  bool enabled = false;
  bool global_start = false;
  std::string feed = "ekf";  // "ekf" or "odometry"
  double kidnap_at_s = -1.0;
  hal::Pose2 kidnap_to;
  double kidnap_resume_waypoint = 0;  // index of the waypoint to drive to after the kidnapping
};

struct Scenario {
  std::string path;
  std::string name;
  std::string description;
  std::string world_path;
  std::string robot_path;
  double duration_s = 600.0;
  hal::Pose2 start;
  sim::SimConfig sim;
  DriveScript drive;
  CameraCapture capture;
  SlamRun slam;
  LocalizationRun localization;
  ReconstructionRun reconstruction;
  std::vector<ScanStop> scan_stops;  // when given, the drive visits these instead of waypoints
  bool scan_stops_from_plan = false; // the stops come from a scan plan on the world's grid (the saved map)
  double scan_settle_s = 0.3;
  PlanScenarioSpec plan;  // scan planning on the run's map (plan_scenario.hpp)
  std::vector<sim::MovingObstacle> obstacles;
  std::vector<CriterionSpec> criteria;
};

// Paths in the file are relative to the file. Throws InputError.
Scenario load_scenario(const std::string& path);

// The robot description used when a scenario names none.
std::string default_robot_path();

}  // namespace aimbot::tools
