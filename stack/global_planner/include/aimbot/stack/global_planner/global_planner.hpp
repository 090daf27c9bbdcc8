// Global path planning for the round base over an inflated costmap
// (costmap.hpp): OMPL (sampling-based, any-angle, anytime) and a grid A*
// baseline, scored by one path cost so they compare like for like.
//
// State: the base's centre in the costmap's frame (R^2; the footprint is a
// circle, so heading does not matter). A state is valid iff its cell's cost
// is below kInscribedObstacle (unknown cells only when allow_unknown).
// Path cost: the integral over the path of (1 + clearance_weight * c / 252)
// per metre, c the cell cost (unknown: unknown_cost in the same units): a
// trade of length against clearance. path_cost() evaluates it for any path.
// Determinism: OMPL stops on an iteration budget (the same path on any
// machine for the same inputs and seed); wall_time_cap_s only guards a real
// robot against a pathological query.
// Failure: typed statuses, never an exception on data.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::global_planner {

enum class PlanStatus { kOk, kStartOffMap, kGoalOffMap, kStartOccupied, kGoalOccupied, kNoPath, kTimeout };
const char* to_string(PlanStatus status);

enum class PlannerKind { kOmpl, kGridAStar };
const char* to_string(PlannerKind kind);
// "ompl" or "grid_astar"; false for anything else.
bool parse_planner_kind(const std::string& name, PlannerKind* out);

struct PathCostModel {
  double clearance_weight = 2.0;
  bool allow_unknown = false;  // plan through unknown cells (exploration with a growing map)
  double unknown_cost = 100.0; // cost value (0..252 scale) of an unknown cell when allowed
};

struct GlobalPlannerOptions {
  PlannerKind kind = PlannerKind::kOmpl;
  PathCostModel cost;
  std::uint64_t seed = 1;
  int iteration_budget = 0;       // OMPL planner iterations; 0: the implementation's default
  double wall_time_cap_s = 1.0;   // safety cap on one query
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Eigen::Vector2d> path_m;  // start ... goal, spaced <= 2 cells apart; empty unless kOk
  double length_m = 0.0;
  double cost = 0.0;             // path_cost() of path_m
  double min_clearance_m = 0.0;  // smallest distance of the path to a lethal cell (from the costs)
  double wall_s = 0.0;           // time spent (reported, never a pass criterion)
  std::string message;           // why, for failures
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  // start_m / goal_m in the costmap's frame.
  virtual PlanResult plan(const costmap::Costmap& inflated, const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m) = 0;
};

std::unique_ptr<GlobalPlanner> make_global_planner(const GlobalPlannerOptions& options);

// The cost of a polyline by the model (infinite when it crosses an invalid cell).
double path_cost(const costmap::Costmap& inflated, const std::vector<Eigen::Vector2d>& path_m, const PathCostModel& model);

}  // namespace aimbot::stack::global_planner
