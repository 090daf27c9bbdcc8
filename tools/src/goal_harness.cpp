#include "goal_harness.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::tools {

namespace {

double distance_to_polyline(const std::vector<Eigen::Vector2d>& line, const Eigen::Vector2d& p) {
  if (line.size() == 1) return (p - line[0]).norm();
  double best = 1e18;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector2d a = line[i - 1], d = line[i] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - a - t * d).norm());
  }
  return best;
}

}  // namespace

GoalHarness::GoalHarness(const GoalsSpec& spec, const eval::TruthPaths& paths, const eval::TruthPaths& tight, const hal::Pose2& start,
                         const hal::Pose2& T_map_world, std::uint64_t seed, const std::vector<sim::MovingObstacle>& walkers,
                         double robot_radius_m)
    : spec_(spec), paths_(paths), tight_(tight), T_map_world_(T_map_world) {
  const auto on_a_route = [&](const Eigen::Vector2d& p) {
    for (const sim::MovingObstacle& w : walkers)
      if (!w.waypoints_m.empty() && distance_to_polyline(w.waypoints_m, p) < w.shape.radius_m + robot_radius_m + 0.1) return true;
    return false;
  };
  goals_ = spec.fixed.empty() ? paths.random_goals(Eigen::Vector2d(start.x_m, start.y_m), spec.count, spec.clearance_m, spec.min_leg_m,
                                                   spec.seed ? spec.seed : seed, on_a_route)
                              : spec.fixed;
}

void GoalHarness::finish_goal(const stack::robot::RobotProgram& robot, const sim::Simulator& sim, const std::string& result, bool reached) {
  const hal::Pose2& g = goals_[next_ - 1];
  const hal::Pose2 truth = sim.true_pose();
  const hal::Pose2 estimate_world = compose(inverse(T_map_world_), robot.T_map_base());
  eval::GoalOutcome o;
  o.goal = g;
  o.reached = reached;
  o.result = result;
  o.position_error_m = std::hypot(truth.x_m - g.x_m, truth.y_m - g.y_m);
  o.yaw_error_rad = spec_.use_yaw ? std::abs(std::remainder(truth.yaw_rad - g.yaw_rad, 2 * M_PI)) : 0.0;
  o.localization_error_m = std::hypot(truth.x_m - estimate_world.x_m, truth.y_m - estimate_world.y_m);
  o.driven_m = sim.true_distance_m() - started_distance_m_;
  o.shortest_m = shortest_m_;
  o.shortest_tight_m = shortest_tight_m_;
  o.time_s = sim.time() - started_s_;
  outcomes_.push_back(o);
  active_ = false;
}

void GoalHarness::step(stack::robot::RobotProgram& robot, const sim::Simulator& sim) {
  using stack::navigation::NavStatus;
  if (active_) {
    const NavStatus s = robot.navigation_status();
    if (s == NavStatus::kSucceeded) finish_goal(robot, sim, "succeeded", true);
    else if (s == NavStatus::kFailed) finish_goal(robot, sim, stack::navigation::to_string(robot.navigator().failure()), false);
    else if (sim.time() - started_s_ > spec_.timeout_per_goal_s) {
      robot.cancel_navigation();
      finish_goal(robot, sim, "timeout", false);
    }
    if (active_) return;
  }
  if (next_ >= goals_.size()) return;
  const hal::Pose2& g = goals_[next_++];
  const hal::Pose2 truth = sim.true_pose();
  shortest_m_ = paths_.distance_m(Eigen::Vector2d(truth.x_m, truth.y_m), Eigen::Vector2d(g.x_m, g.y_m));
  shortest_tight_m_ = tight_.distance_m(Eigen::Vector2d(truth.x_m, truth.y_m), Eigen::Vector2d(g.x_m, g.y_m));
  // From where the base stands it may be a hair inside the margin.
  if (!std::isfinite(shortest_m_)) shortest_m_ = shortest_tight_m_;
  started_s_ = sim.time();
  started_distance_m_ = sim.true_distance_m();
  robot.navigate_to({compose(T_map_world_, g), spec_.use_yaw});
  active_ = true;
}

}  // namespace aimbot::tools
