// The whole scan planning pipeline: map -> goals -> path distances -> tour ->
// shots, and the result value saying what failed.
//
// Contract: positions map frame, metres; angles radians. Never throws on a
// bad map: the result's status names the failure (empty map, no free cell,
// no reachable goal) and `unreachable_islands` counts walls or goals that
// exist but cannot be reached (the plan for the reachable part is kept).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/planning/camera_model.hpp"
#include "aimbot/stack/planning/coverage_goals.hpp"
#include "aimbot/stack/planning/goal_generation.hpp"
#include "aimbot/stack/planning/prepared_map.hpp"
#include "aimbot/stack/planning/scan_angles.hpp"
#include "aimbot/stack/planning/tour.hpp"

namespace aimbot::stack::planning {

enum class GoalMethod { kBand, kCoverage };

struct ScanPlanConfig {
  MapFilterConfig filter;
  GoalMethod goal_method = GoalMethod::kCoverage;
  BandGoalConfig band;
  CoverageGoalConfig coverage;
  ScanAngleConfig angles;
  CameraModel camera;
  double robot_radius_m = 0.30;
  double inflation_margin_m = 0.05;     // added to the radius for the path grid
  // The visibility / path grid. 5 cm, not 10: in 10 cm cells a ray that
  // grazes a cabinet's side or a post's flank hits the cell, so the plan
  // counts as seen faces the camera only skims, and leaves them unplanned.
  double coverage_resolution_m = 0.05;
  std::optional<Eigen::Vector2d> start_m;  // the robot's position; nullopt: free start
};

enum class PlanStatus { kOk, kEmptyMap, kNoFreeCell, kNoReachableGoal };
const char* to_string(PlanStatus s);

struct PlannedGoal {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double base_yaw_rad = 0.0;  // on arrival (the first shot's base yaw)
  std::vector<Shot> shots;
};

struct OrderingLength {
  std::string name;
  double length_m = 0.0;
};

struct ScanPlan {
  PlanStatus status = PlanStatus::kOk;
  std::string message;          // one line, for the failure or a warning
  std::vector<PlannedGoal> goals;  // in tour order
  double tour_length_m = 0.0;
  std::vector<OrderingLength> orderings;  // every ordering's length, same goals
  double exact_optimum_m = -1.0;          // when the exact DP ran, else -1
  int unreachable_goals = 0;              // generated goals dropped (other components)
  int unreachable_islands = 0;            // free components with walls the robot cannot reach
  int total_walls = 0, coverable_walls = 0, covered_walls = 0;  // 2D wall cells
  double predicted_coverage_2d = 0.0;     // covered / coverable
  // Centres of the wall cells the shots will miss: coverable but left
  // uncovered, and seen from no candidate place at all.
  std::vector<Eigen::Vector2d> uncovered_walls_m, uncoverable_walls_m;
  RangeWindow range_window;
  std::vector<std::vector<Eigen::Vector2d>> tour_paths;  // grid paths between consecutive goals
  double goal_generation_s = 0.0, distances_s = 0.0, tour_s = 0.0, angles_s = 0.0;
};

ScanPlan plan_scan(const hal::OccupancyGrid& grid, const ScanPlanConfig& config);

}  // namespace aimbot::stack::planning
