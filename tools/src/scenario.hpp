// A scenario: a backend (a simulated world with its settings, or a recorded
// log), the robot program's configuration (the `stack:` block, read by
// stack/robot), what is asked of the robot (a test harness or a task), the
// evaluation to run, and the pass criteria. Read from YAML with every key
// checked (unknown keys and out-of-range values are InputErrors naming the
// file and key).
//
// What is asked, at most one of:
//  - scripted_drive: waypoints driven by a harness that steers on ground
//    truth (the older test scenarios: the robot program only senses);
//  - scripted_stops: the same harness drives to stops and takes shots;
//  - goals: seeded random reachable goals the robot program navigates to on
//    its own estimates (navigation scenarios);
//  - scan_tour: the robot plans its scans on its map and drives the tour;
//  - mission: the robot explores with SLAM, then plans and drives its scans.
// With none of these and `ros2:` enabled (ros2_goals()), the robot program
// drives to the goals a ROS 2 tool sends on goal_pose until duration_s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/dds/ros2_bridge_yaml.hpp"
#include "aimbot/hal/real/real_devices.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/physics.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/mission.hpp"
#include "aimbot/stack/robot/robot_config.hpp"
#include "plan_scenario.hpp"
#include "scan_session.hpp"
#include "scripted_harness.hpp"

namespace aimbot::tools {

struct CriterionSpec {
  std::string metric;
  std::string op;
  double threshold = 0.0;
};

// Navigation scenarios: goals drawn from the true map (reachable, with
// clearance), handed to the robot one at a time.
struct GoalsSpec {
  bool enabled = false;
  int count = 20;
  std::uint64_t seed = 0;          // 0: the run's seed
  double clearance_m = 0.15;       // beyond the robot's radius
  double min_leg_m = 2.0;          // shortest path from the previous goal
  double timeout_per_goal_s = 120.0;
  bool use_yaw = true;
  std::vector<hal::Pose2> fixed;   // `at: [[x, y, yaw_deg], ...]`: these goals instead of random ones
};

// The robot plans scans on its map (saved or SLAM) and tours them.
struct ScanTourSpec {
  bool enabled = false;
  double settle_s = 0.3;
  stack::planning::ScanPlanConfig config;  // the planner's keys (`aimbot plan --config`)
};

// The whole mission (stack/robot/mission.hpp): explore, plan, tour, scan.
struct MissionSpec {
  bool enabled = false;
  stack::robot::MissionOptions options;
};

// The first kidnapping of the scenario's faults (sim/faults.hpp), which the
// judge and a scripted drive must know of.
struct KidnapFault {
  double at_s = -1.0;  // <0: none
  int resume_waypoint = 0;
};

struct Scenario {
  std::string path;
  std::string name;
  std::string description;
  hal::BackendKind backend = hal::BackendKind::kSim;
  std::string log_path;  // replay
  // real: the devices (`devices:` inline or `devices_file:`, or --devices).
  std::optional<hal::real::RealDevices> devices;
  std::string world_path;
  std::string robot_path;
  double duration_s = 600.0;
  hal::Pose2 start;
  sim::SimConfig sim;
  std::vector<sim::MovingObstacle> obstacles;
  stack::robot::RobotConfig robot;
  bool robot_initial_pose_given = false;
  ScriptedDrive drive;
  CameraCapture capture;
  std::vector<ScanStop> scripted_stops;
  double scan_settle_s = 0.3;
  GoalsSpec goals;
  ScanTourSpec tour;
  MissionSpec mission;
  KidnapFault kidnap;
  ReconstructionRun reconstruction;
  PlanScenarioSpec plan;
  std::vector<CriterionSpec> criteria;
  // `ros2: {enabled, domain_id, namespace}` or --ros2-domain: the run on a
  // ROS 2 network (ros2_link.hpp).
  hal::dds::Ros2Config ros2;

  // Whether the robot program drives (else a harness or a log does).
  bool robot_drives() const { return goals.enabled || tour.enabled || mission.enabled || ros2_goals(); }
  bool scripted() const { return !drive.waypoints_m.empty() || !scripted_stops.empty(); }
  // ROS 2 on, no task of the scenario's own, no harness (scripted drive or
  // captures), a backend that can drive: the robot navigates to goal_pose.
  bool ros2_goals() const {
    return ros2.enabled && !goals.enabled && !tour.enabled && !mission.enabled && !scripted() && capture.every_m <= 0.0 &&
           backend != hal::BackendKind::kReplay;
  }
};

// Paths in the file are relative to the file. Throws InputError.
Scenario load_scenario(const std::string& path);

// Checks what the scenario asks of its backend (a log cannot be driven, the
// real robot has no scripted harness or goal harness, faults need the
// simulator). Throws InputError naming the file; called again after the
// command line changed the backend.
void check_backend_fits(const Scenario& s);

// --ros2-domain: ROS 2 on, in that DDS domain (InputError outside [0, 232]);
// the robot program then drives when ros2_goals().
void enable_ros2(Scenario& s, int domain_id);

// The robot description used when a scenario names none.
std::string default_robot_path();

}  // namespace aimbot::tools
