// `aimbot run` on a ROS 2 network: the robot program's readings and
// estimates out through hal/dds's Ros2Bridge, goals in. The runner ticks it
// once after every RobotProgram::tick() with the backend clock's now; it is
// an observer (const reads) except for the goals it hands on.
//
// Published (stamps: the robot's clock + stamp_offset_s; frames map, odom,
// base_footprint, laser):
//  - rt/scan: every new scan the program took (RobotProgram::last_scan);
//  - rt/odom and rt/tf (map -> odom, odom -> base_footprint) with each new
//    scan, at its stamp: T_odom_base and T_map_base from the localizer
//    (T_map_odom = T_map_base * T_odom_base^-1); the odometry's twist is the
//    change of T_odom_base since the previous scan, in base_footprint (zero
//    at the first scan or when the stamps do not advance);
//  - rt/tf_static base_footprint -> laser (RobotDescription::T_footprint_laser),
//    once at the start, latched;
//  - rt/map: the map the program navigates in (current_map(): saved or SLAM),
//    looked at no more than once every map_period_s of the robot's clock and
//    published when it differs from the last one sent.
// Taken:
//  - rt/goal_pose (map frame): with accept_goals (Scenario::ros2_goals(): no
//    task of the scenario's own) the program's navigation goal, yaw included,
//    replacing the previous one; otherwise counted and ignored, so a remote
//    tool never fights the scenario's task;
//  - rt/cmd_vel: with accept_goals, the robot program's teleop command
//    (RobotProgram::teleop: it holds 0.5 s over the navigator's command and
//    is refused where the body would reach an obstacle); otherwise counted
//    and ignored (the scenario's task, or a scripted harness, drives).
// Each goal and the first cmd_vel are one line on stderr; the destructor
// prints the counts. Not thread safe (the run loop's thread).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "aimbot/hal/dds/ros2_bridge.hpp"
#include "aimbot/hal/dds/ros2_bridge_yaml.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

class Ros2Link {
 public:
  static constexpr double kMapPeriodS = 2.0;

  // Null when sc.ros2 is not enabled. stamp_offset_s: added to every stamp
  // (0 for simulated time; wall_offset_s() for a monotonic robot clock).
  // Throws InputError ("ros2: ...") when the bridge cannot start.
  static std::unique_ptr<Ros2Link> start(const Scenario& sc, const hal::RobotDescription& robot, double stamp_offset_s = 0.0);
  // Unix time now minus clock_now_s: the offset that puts a monotonic clock's
  // stamps on ROS time.
  static double wall_offset_s(hal::Stamp clock_now_s);

  Ros2Link(const hal::dds::Ros2BridgeOptions& options, const hal::RobotDescription& robot, bool accept_goals);
  ~Ros2Link();
  Ros2Link(const Ros2Link&) = delete;
  Ros2Link& operator=(const Ros2Link&) = delete;

  // After program.tick(); now_s on the program's clock.
  void tick(stack::robot::RobotProgram& program, hal::Stamp now_s);

  struct Counts {
    std::uint64_t scans_published = 0, maps_published = 0;
    std::uint64_t goals_received = 0, goals_applied = 0, cmd_vel_received = 0, cmd_vel_applied = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  void take_commands(stack::robot::RobotProgram& program);
  void publish_scan_and_pose(const stack::robot::RobotProgram& program, const hal::LaserScan& scan);
  void maybe_publish_map(const stack::robot::RobotProgram& program, hal::Stamp now_s);

  std::unique_ptr<hal::dds::Ros2Bridge> bridge_;
  hal::dds::StaticTransform laser_;
  bool accept_goals_ = false;
  bool static_sent_ = false;
  std::optional<hal::Stamp> last_scan_s_;
  hal::Pose2 last_T_odom_base_;
  hal::Stamp next_map_check_s_ = -1e18;
  std::optional<hal::Stamp> map_refreshed_s_;
  std::optional<hal::OccupancyGrid> last_map_;
  Counts counts_;
};

}  // namespace aimbot::tools
