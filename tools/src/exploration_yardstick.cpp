#include "exploration_yardstick.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "aimbot/eval/navigation_metrics.hpp"

namespace aimbot::tools {
namespace {

using stack::exploration::DriveOutcome;

// Ideal rays through the true grid from p (heading yaw): cells passed are
// free, the first occupied one is marked and stops the ray.
void reveal(const hal::OccupancyGrid& truth, hal::OccupancyGrid& known, const Eigen::Vector2d& p, double yaw, const YardstickSensor& s) {
  const double step = 0.5 * truth.resolution_m;
  // Rays no farther apart at full range than half a cell: one scan of a
  // real LiDAR leaves gaps there that the next scans fill; the oracle's map
  // is the limit of many scans.
  const double step_rad = std::min(s.step_rad, step / s.range_m);
  const int rays = static_cast<int>(std::floor(s.fov_rad / step_rad)) + 1;
  for (int k = 0; k < rays; ++k) {
    const double a = yaw - 0.5 * s.fov_rad + k * step_rad;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    for (double r = 0.0; r <= s.range_m; r += step) {
      const Eigen::Vector2d q = p + r * d;
      const int c = static_cast<int>(std::floor((q.x() - truth.origin.x_m) / truth.resolution_m));
      const int row = static_cast<int>(std::floor((q.y() - truth.origin.y_m) / truth.resolution_m));
      if (c < 0 || row < 0 || c >= truth.width || row >= truth.height) break;
      const int v = truth.at(c, row);
      if (v < 0) break;  // outside what the world defines
      known.at(c, row) = static_cast<std::int8_t>(v >= 65 ? 100 : 0);
      if (v >= 65) break;
    }
  }
}

// The next 5 cm cell towards `goal` down the true distance field from it.
bool step_towards(const eval::TruthPaths& paths, const Eigen::Vector2d& goal, Eigen::Vector2d& at, double res) {
  double best = paths.distance_m(goal, at);
  Eigen::Vector2d next = at;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (!dx && !dy) continue;
      const Eigen::Vector2d q = at + res * Eigen::Vector2d(dx, dy);
      const double d = paths.distance_m(goal, q);
      if (d < best - 1e-9) best = d, next = q;
    }
  if (next == at) return false;
  at = next;
  return true;
}

}  // namespace

YardstickResult oracle_exploration(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& body, const hal::Pose2& start,
                                   double robot_radius_m, const stack::exploration::ExplorationOptions& options,
                                   const stack::costmap::CostmapOptions& costmap_options, const YardstickSensor& sensor,
                                   double speed_mps) {
  YardstickResult out;
  const eval::TruthPaths paths(body, robot_radius_m);
  hal::OccupancyGrid known = truth;
  known.cells.assign(truth.cells.size(), -1);
  stack::costmap::GlobalCostmap costmap(costmap_options);
  stack::exploration::Explorer explorer(options);
  // On cell centres, so a step of one cell is always into the next cell.
  const auto centre_of = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d o(truth.origin.x_m, truth.origin.y_m);
    return Eigen::Vector2d(o + truth.resolution_m * (((p - o) / truth.resolution_m).array().floor() + 0.5).matrix());
  };
  Eigen::Vector2d at = centre_of(Eigen::Vector2d(start.x_m, start.y_m));
  double yaw = start.yaw_rad, now = 0.0;
  // The survey turn: a full circle of rays at the start.
  for (int k = 0; k < 4; ++k) reveal(truth, known, at, yaw + k * M_PI / 2.0, sensor);
  std::optional<hal::Pose2> goal;
  DriveOutcome drive = DriveOutcome::kNone;
  for (int iteration = 0; iteration < 100000; ++iteration) {
    costmap.set_static_map(known);
    costmap.update();
    stack::exploration::ExplorerInput in;
    in.now = now;
    in.robot_m = at;
    in.known = &costmap.static_layer();
    in.inflated = &costmap.inflated();
    in.map_stamp = now;
    in.drive = drive;
    if (drive == DriveOutcome::kFailed) in.drive_message = "no true path";
    const stack::exploration::ExplorerStep step = explorer.step(in);
    if (drive == DriveOutcome::kSucceeded || drive == DriveOutcome::kFailed) drive = DriveOutcome::kNone;
    if (step.stop) break;
    if (step.go_to) {
      goal = step.go_to;
      ++out.goals;
      drive = DriveOutcome::kActive;
    }
    if (!goal) {
      now += options.retarget_period_s;  // nothing to do until the explorer decides
      if (now > options.time_budget_s + 1.0) break;
      continue;
    }
    // Drive a metre (or to the goal), revealing every 25 cm.
    const Eigen::Vector2d target = centre_of(Eigen::Vector2d(goal->x_m, goal->y_m));
    if (!std::isfinite(paths.distance_m(target, at))) {
      drive = DriveOutcome::kFailed;
      goal.reset();
      continue;
    }
    double since_ask_m = 0.0, since_reveal_m = 0.0;
    bool stuck = false;
    while (since_ask_m < 1.0) {
      const Eigen::Vector2d before = at;
      if (!step_towards(paths, target, at, truth.resolution_m)) {
        stuck = true;
        break;
      }
      const double d = (at - before).norm();
      yaw = std::atan2(at.y() - before.y(), at.x() - before.x());
      out.path_m += d, since_ask_m += d, since_reveal_m += d, now += d / speed_mps;
      if (since_reveal_m >= 0.25) reveal(truth, known, at, yaw, sensor), since_reveal_m = 0.0;
    }
    if ((at - target).norm() < 0.5 * truth.resolution_m) {
      yaw = goal->yaw_rad;
      reveal(truth, known, at, yaw, sensor);
      drive = DriveOutcome::kSucceeded;
      goal.reset();
    } else if (stuck) {
      drive = DriveOutcome::kFailed;  // the true field has no way on from here
      goal.reset();
    }
  }
  out.status = explorer.status();
  out.stop_reason = explorer.stop_reason();
  out.left = explorer.left_unexplored();
  return out;
}

}  // namespace aimbot::tools
