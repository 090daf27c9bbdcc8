// The front and back every planner shares: the typed checks of a query
// (off map, occupied, provably hopeless), the result's figures, and the
// wrapper that times a query and keeps the per-map preparation.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/global_planner/global_planner.hpp"
#include "grid_model.hpp"
#include "map_prep.hpp"

namespace aimbot::stack::global_planner {

struct Query {
  Eigen::Vector2d start_m, goal_m;
  Eigen::Vector2i start_cell, goal_cell;
  std::int32_t component = MapPrep::kNoComponent;  // shared by start and goal
  std::chrono::steady_clock::time_point deadline;  // the wall-time safety cap
};

// kOk when the query is worth searching (then q is filled); otherwise the
// failure: off map, occupied (start first), or kNoPath when start and goal
// lie in different components (no valid path can exist).
PlanStatus check_query(const GridModel& grid, const MapPrep& prep, Query* q, std::string* message);

// Drops repeated points and inserts points so that consecutive ones are at
// most max_spacing_m apart (each segment split evenly).
std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& path_m, double max_spacing_m);

// Fills length, cost and clearance from r.path_m.
void fill_figures(const GridModel& grid, const MapPrep& prep, PlanResult& r);

// A search engine: `PlanStatus search(const GridModel&, const MapPrep&,
// const Query&, std::vector<Eigen::Vector2d>* path_m, std::string* message)`
// returning kOk with start ... goal, or kTimeout.
template <class Engine>
class CheckedPlanner final : public GlobalPlanner {
 public:
  CheckedPlanner(const GlobalPlannerOptions& options, Engine engine) : options_(options), engine_(std::move(engine)) {}

  PlanResult plan(const costmap::Costmap& inflated, const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m) override {
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult r;
    const GridModel grid(inflated, options_.cost);
    const MapPrep& prep = cache_.get(grid, options_.cost.allow_unknown);
    Query q;
    q.start_m = start_m;
    q.goal_m = goal_m;
    q.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(options_.wall_time_cap_s));
    r.status = check_query(grid, prep, &q, &r.message);
    if (r.status == PlanStatus::kOk) r.status = engine_.search(grid, prep, q, &r.path_m, &r.message);
    if (r.status == PlanStatus::kOk) {
      r.path_m = densify(r.path_m, 2.0 * grid.resolution_m());
      fill_figures(grid, prep, r);
    } else {
      r.path_m.clear();
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

 private:
  GlobalPlannerOptions options_;
  Engine engine_;
  PrepCache cache_;
};

}  // namespace aimbot::stack::global_planner
