// Scoring navigation against the truth: the shortest path a round robot's
// centre could take in the true map (the yardstick of path_length_ratio),
// seeded goals the robot can reach, and the per-goal outcomes summed up into
// the metrics. Nothing here is the stack's: the judge plans its own
// shortest paths (16-connected Dijkstra, within 3 % of the Euclidean
// shortest path; J. Mitchell, "An algorithmic approach to some problems in
// terrain navigation", AI 37, 1988, for the neighbourhood bound).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

class TruthPaths {
 public:
  // Cells whose centre is at least robot_radius_m from any occupied (>= 65)
  // or unknown cell of `truth` are where the robot's centre may be.
  TruthPaths(const hal::OccupancyGrid& truth, double robot_radius_m);
  bool free(const Eigen::Vector2d& p_m, double extra_clearance_m = 0.0) const;
  // Shortest path length from `from` to every free cell (cached per source
  // cell); infinity when unreachable or not free.
  double distance_m(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  // `count` goals (random yaw) reachable from `start`, each with
  // extra_clearance_m beyond the radius, at least min_leg_m of path from the
  // previous one, and none where `excluded` says so. Deterministic in seed.
  // Fewer when the map has no more room.
  std::vector<hal::Pose2> random_goals(const Eigen::Vector2d& start, int count, double extra_clearance_m, double min_leg_m,
                                       std::uint64_t seed,
                                       const std::function<bool(const Eigen::Vector2d&)>& excluded = nullptr) const;
  // The area a robot starting at `start` can explore: the grid's free
  // cells (its frame; 0 = in the area, -1 = not) within reach_m of a cell
  // its centre can reach (reach_m = the body's radius: what it could sweep;
  // a larger value adds what a sensor sees from there).
  hal::OccupancyGrid reachable_area(const Eigen::Vector2d& start, double reach_m) const;

 private:
  const std::vector<double>& field_from(int cell) const;
  hal::OccupancyGrid grid_;
  std::vector<float> clearance_m_;  // per cell, distance to the nearest blocked cell centre
  double radius_m_;
  mutable int cached_source_ = -1;
  mutable std::vector<double> cached_field_;
};

struct GoalOutcome {
  hal::Pose2 goal;                   // world frame
  bool reached = false;
  std::string result;                // "succeeded", or the robot's failure
  double position_error_m = 0.0;     // true position against the goal, at the end
  double yaw_error_rad = 0.0;
  double localization_error_m = 0.0; // the robot's estimate against the truth, at the end
  double driven_m = 0.0;             // true path length driven for this goal
  double shortest_m = 0.0;           // TruthPaths distance from where the leg began (with the safety margin)
  double shortest_tight_m = 0.0;     // the same grazing obstacles (no margin)
  double time_s = 0.0;
};

// Sets goal_reach_rate, goals, goals_reached, path_length_ratio (mean over
// reached goals of driven / shortest) and path_length_ratio_max,
// path_length_ratio_tight (against the path that grazes obstacles),
// goal_pose_error_m (mean, reached goals) and goal_pose_error_max_m,
// goal_yaw_error_max_deg, goal_localization_error_max_m, recoveries_per_km,
// nav_driven_m, nav_time_s, and one nav_failure_<kind> count per failure kind.
void report_navigation(const std::vector<GoalOutcome>& outcomes, int recoveries, double driven_total_m, MetricsReport& report);

}  // namespace aimbot::eval
