// The navigator: drives the base to one goal at a time on the robot's own
// estimates. It plans on the global costmap (map frame), follows the path
// with the controller on the local costmap (odom frame), replans
// periodically and when blocked, and runs the bounded recovery chain when the
// base is blocked, makes no progress or cannot plan. Every goal ends in a
// typed result; the base is commanded to stop whenever it is not safe to move
// (localization lost, sensors silent, nothing admissible).
//
// Driven by the robot program at the control rate with a NavInput snapshot;
// it never reads sensors, ground truth or the clock itself.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"
#include "aimbot/stack/global_planner/global_planner.hpp"
#include "aimbot/stack/navigation/controller.hpp"
#include "aimbot/stack/navigation/recovery.hpp"
#include "aimbot/stack/navigation/teleop.hpp"

namespace aimbot::stack::navigation {

enum class NavStatus { kIdle, kActive, kSucceeded, kFailed, kCanceled };
enum class NavFailure {
  kNone,
  kNoMap,             // no global costmap yet
  kGoalOffMap,
  kGoalOccupied,      // the goal's cell is an obstacle (or within the robot's radius of one)
  kStartOccupied,     // no valid cell near the robot to plan from
  kNoPath,            // start and goal not connected
  kPlannerTimeout,
  kBlocked,           // recoveries exhausted while blocked or without progress
  kLocalizationLost,
  kSensorTimeout,     // the LiDAR stopped publishing
};
const char* to_string(NavStatus s);
const char* to_string(NavFailure f);

struct NavGoal {
  hal::Pose2 T_map_goal;
  bool use_yaw = true;
};

struct NavigatorOptions {
  ControllerOptions controller;
  global_planner::GlobalPlannerOptions planner;
  RecoveryOptions recovery;
  TeleopOptions teleop;              // remote velocity commands (the robot program's, not the navigator's)
  double replan_period_s = 5.0;      // periodic replanning (the map or the estimate moved)
  double path_check_period_s = 0.5;  // the rest of the path checked on the global costmap; replan when blocked
  double blocked_replan_s = 1.0;     // blocked this long: replan at once
  double blocked_recover_s = 10.0;   // still blocked (a person may be passing): start a recovery
  double progress_window_s = 12.0;   // must get progress_min_m (or 10 deg of the final turn) closer within this
  double progress_min_m = 0.15;
  double map_grace_s = 5.0;          // no global costmap yet (SLAM's first scans): wait this long
  double localization_grace_s = 3.0; // stopped, waiting for the estimate to come back
  double sensor_grace_s = 3.0;
  double start_search_radius_m = 0.4;  // plan from the nearest valid cell within this
  // A goal a sensor layer marks (a person walked over it, or stood there):
  // drive to the nearest free cell within goal_search_radius_m and look
  // again, for at most goal_occupied_wait_s. A goal on a mapped obstacle
  // (the static layer within inscribed_radius_m) fails at once.
  double goal_search_radius_m = 1.0;
  double goal_occupied_wait_s = 30.0;
  double inscribed_radius_m = 0.30;
};

struct NavInput {
  hal::Stamp now = 0.0;
  hal::Pose2 T_map_base;
  hal::Pose2 T_odom_base;
  hal::Twist2 current;            // the twist last commanded
  bool localized = true;
  bool sensors_fresh = true;
  const costmap::Costmap* global_inflated = nullptr;  // map frame
  const costmap::Costmap* local_inflated = nullptr;   // odom frame
  const costmap::Costmap* global_static = nullptr;    // the map alone (lethal / free / unknown), map frame; optional
};

struct NavEvent {
  hal::Stamp stamp = 0.0;
  std::string what;
};

class Navigator {
 public:
  explicit Navigator(const NavigatorOptions& options);
  ~Navigator();

  // Starts driving to the goal (replacing any current one).
  void start(const NavGoal& goal, hal::Stamp now);
  void cancel(hal::Stamp now);
  // One control period: returns the twist to command.
  hal::Twist2 step(const NavInput& in);

  NavStatus status() const { return status_; }
  NavFailure failure() const { return failure_; }
  const std::string& message() const { return message_; }
  const NavGoal& goal() const { return goal_; }
  const Path& path() const { return controller_.path(); }  // map frame
  int recoveries() const { return recoveries_; }           // since construction
  int plans() const { return plans_; }
  int planner_calls() const { return planner_calls_; }  // including those that found no path
  const std::vector<NavEvent>& events() const { return events_; }
  // Set when the navigator wants the costmaps' sensor layers cleared; the
  // owner clears them and calls costmaps_cleared().
  bool wants_costmaps_cleared() const { return clear_request_; }
  void costmaps_cleared() { clear_request_ = false; }
  // Wall time of the global plans (reported, never judged): the last, the
  // sum and the longest.
  double last_plan_wall_s() const { return last_plan_wall_s_; }
  double plan_wall_s_sum() const { return plan_wall_s_sum_; }
  double plan_wall_s_max() const { return plan_wall_s_max_; }

 private:
  enum class Phase { kPlan, kFollow, kRecover };
  void log(hal::Stamp t, std::string what);
  void finish(hal::Stamp t, NavStatus status, NavFailure failure, std::string message);
  bool plan(const NavInput& in);  // true when a path is set
  bool path_blocked(const costmap::Costmap& global) const;
  bool plan_to_occupied_goal(const NavInput& in, const Eigen::Vector2d& start, const std::string& why);
  hal::Twist2 follow(const NavInput& in);
  hal::Twist2 recover(const NavInput& in);
  void begin_recovery(const NavInput& in, NavFailure cause, const std::string& why);
  hal::Twist2 stop(const hal::Twist2& current) const;

  NavigatorOptions options_;
  std::unique_ptr<global_planner::GlobalPlanner> planner_;
  Controller controller_;
  NavStatus status_ = NavStatus::kIdle;
  NavFailure failure_ = NavFailure::kNone;
  std::string message_;
  NavGoal goal_;
  Phase phase_ = Phase::kPlan;
  std::optional<Recovery> recovery_;
  std::size_t chain_index_ = 0;
  int rounds_ = 0;
  NavFailure recovery_cause_ = NavFailure::kNone;
  std::string recovery_reason_;
  hal::Stamp last_path_check_s_ = -1e9;
  hal::Stamp last_plan_s_ = -1e9, blocked_since_s_ = -1.0, lost_since_s_ = -1.0, silent_since_s_ = -1.0;
  hal::Stamp progress_mark_s_ = 0.0, started_s_ = 0.0;
  double best_goal_distance_m_ = 1e18, best_yaw_error_rad_ = 1e18;
  Eigen::Vector2d progress_mark_position_ = Eigen::Vector2d::Zero();
  int recoveries_ = 0, plans_ = 0, goal_recoveries_ = 0;
  double last_plan_wall_s_ = 0.0, plan_wall_s_sum_ = 0.0, plan_wall_s_max_ = 0.0;
  int planner_calls_ = 0;
  bool clear_request_ = false;
  bool substitute_goal_ = false;         // driving to a free cell next to an occupied goal
  hal::Stamp goal_occupied_since_s_ = -1.0;
  std::vector<NavEvent> events_;
};

}  // namespace aimbot::stack::navigation
