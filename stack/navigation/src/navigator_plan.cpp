// The navigator's planning: the global plan from where the base is (or the
// nearest valid cell), the check that the rest of a path is still free, and
// the approach to a goal a sensor layer marks.
#include <cmath>

#include "aimbot/stack/navigation/navigator.hpp"
#include "navigator_util.hpp"

namespace aimbot::stack::navigation {
namespace {

// The nearest cell centre within radius_m whose cost lets the base's centre
// stand there (the robot may sit inside an inflated band after a person
// stepped close or the estimate moved).
std::optional<Eigen::Vector2d> nearest_valid(const costmap::Costmap& map, const Eigen::Vector2d& p, double radius_m) {
  const costmap::GridFrame& f = map.frame();
  const Eigen::Vector2i c = f.cell_of(p);
  const int r = static_cast<int>(std::ceil(radius_m / f.resolution_m));
  std::optional<Eigen::Vector2d> best;
  double best_d = 1e18;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int col = c.x() + dx, row = c.y() + dy;
      if (!f.contains(col, row) || map.at(col, row) >= costmap::kInscribedObstacle) continue;
      const Eigen::Vector2d q = f.center_of(col, row);
      const double d = (q - p).squaredNorm();
      if (d < best_d && d <= radius_m * radius_m) {
        best_d = d;
        best = q;
      }
    }
  return best;
}

}  // namespace

bool Navigator::plan(const NavInput& in) {
  const costmap::Costmap& map = *in.global_inflated;
  Eigen::Vector2d start(in.T_map_base.x_m, in.T_map_base.y_m);
  const Eigen::Vector2d goal(goal_.T_map_goal.x_m, goal_.T_map_goal.y_m);
  if (map.cost_at(start) >= costmap::kInscribedObstacle && map.cost_at(start) != costmap::kNoInformation) {
    if (const auto q = nearest_valid(map, start, options_.start_search_radius_m)) start = *q;
  }
  last_plan_s_ = in.now;
  const global_planner::PlanResult r = planner_->plan(map, start, goal);
  last_plan_wall_s_ = r.wall_s;
  plan_wall_s_sum_ += r.wall_s;
  plan_wall_s_max_ = std::max(plan_wall_s_max_, r.wall_s);
  ++planner_calls_;
  using global_planner::PlanStatus;
  switch (r.status) {
    case PlanStatus::kOk: {
      substitute_goal_ = false;
      goal_occupied_since_s_ = -1.0;
      Path path = r.path_m;
      if ((start - Eigen::Vector2d(in.T_map_base.x_m, in.T_map_base.y_m)).norm() > 1e-9)
        path.insert(path.begin(), Eigen::Vector2d(in.T_map_base.x_m, in.T_map_base.y_m));
      controller_.set_path(std::move(path), goal_.use_yaw ? std::optional<double>(goal_.T_map_goal.yaw_rad) : std::nullopt);
      ++plans_;
      if (plans_ == 1 || phase_ != Phase::kFollow) log(in.now, detail::format("plan %.2f m", r.length_m));
      return true;
    }
    case PlanStatus::kGoalOffMap: finish(in.now, NavStatus::kFailed, NavFailure::kGoalOffMap, r.message); return false;
    case PlanStatus::kStartOffMap: finish(in.now, NavStatus::kFailed, NavFailure::kStartOccupied, "robot off the map: " + r.message); return false;
    case PlanStatus::kGoalOccupied: return plan_to_occupied_goal(in, start, r.message);
    case PlanStatus::kStartOccupied: begin_recovery(in, NavFailure::kStartOccupied, "start occupied: " + r.message); return false;
    case PlanStatus::kNoPath: begin_recovery(in, NavFailure::kNoPath, "no path: " + r.message); return false;
    case PlanStatus::kTimeout: begin_recovery(in, NavFailure::kPlannerTimeout, "planner timeout: " + r.message); return false;
  }
  return false;
}

bool Navigator::path_blocked(const costmap::Costmap& global) const {
  // The rest of the path, from the segment the base is on; unknown cells
  // only block when the planner may not cross them.
  const Path& path = controller_.path();
  for (std::size_t i = controller_.progress_segment() + 1; i < path.size(); ++i) {
    const std::uint8_t c = global.cost_at(path[i]);
    if (c == costmap::kNoInformation ? !options_.planner.cost.allow_unknown : c >= costmap::kInscribedObstacle) return true;
  }
  return false;
}

bool Navigator::plan_to_occupied_goal(const NavInput& in, const Eigen::Vector2d& start, const std::string& why) {
  const Eigen::Vector2d goal(goal_.T_map_goal.x_m, goal_.T_map_goal.y_m);
  if (in.global_static && !in.global_static->empty()) {
    const costmap::Costmap& s = *in.global_static;
    const Eigen::Vector2i c = s.frame().cell_of(goal);
    const int r = static_cast<int>(std::ceil(options_.inscribed_radius_m / s.frame().resolution_m));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (s.frame().contains(c.x() + dx, c.y() + dy) && s.at(c.x() + dx, c.y() + dy) == costmap::kLethalObstacle &&
            (s.frame().center_of(c.x() + dx, c.y() + dy) - goal).norm() <= options_.inscribed_radius_m) {
          finish(in.now, NavStatus::kFailed, NavFailure::kGoalOccupied, "the goal is on a mapped obstacle");
          return false;
        }
  }
  if (goal_occupied_since_s_ < 0) {
    goal_occupied_since_s_ = in.now;
    log(in.now, "goal occupied (" + why + "): approaching it");
  }
  if (in.now - goal_occupied_since_s_ > options_.goal_occupied_wait_s) {
    finish(in.now, NavStatus::kFailed, NavFailure::kGoalOccupied, detail::format("still occupied after %.0f s", in.now - goal_occupied_since_s_));
    return false;
  }
  const auto near = nearest_valid(*in.global_inflated, goal, options_.goal_search_radius_m);
  if (!near) {
    finish(in.now, NavStatus::kFailed, NavFailure::kGoalOccupied, "no free cell near the goal");
    return false;
  }
  const global_planner::PlanResult r = planner_->plan(*in.global_inflated, start, *near);
  if (r.status != global_planner::PlanStatus::kOk) return false;  // tried again at the next replan
  Path path = r.path_m;
  if ((start - Eigen::Vector2d(in.T_map_base.x_m, in.T_map_base.y_m)).norm() > 1e-9)
    path.insert(path.begin(), Eigen::Vector2d(in.T_map_base.x_m, in.T_map_base.y_m));
  controller_.set_path(std::move(path), std::nullopt);
  substitute_goal_ = true;
  ++plans_;
  return true;
}

}  // namespace aimbot::stack::navigation
