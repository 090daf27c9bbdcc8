#include "mission_timeline.hpp"

#include <cmath>

#include "aimbot/eval/map_metrics.hpp"
#include "aimbot/eval/navigation_metrics.hpp"
#include "aimbot/eval/plot.hpp"
#include "aimbot/sim/groundtruth.hpp"

namespace aimbot::tools {

void paint_doors_shut_for_good(const sim::Simulator& sim, hal::OccupancyGrid& grid) {
  for (const sim::Fault& f : sim.faults().faults) {
    if (f.kind != sim::FaultKind::kDoorClosed || std::isfinite(f.end_s())) continue;
    // The door's post (faults.hpp: as wide as the doorway), into the grid.
    const double r = 0.5 * f.width_m;
    for (int row = 0; row < grid.height; ++row)
      for (int col = 0; col < grid.width; ++col) {
        const Eigen::Vector2d c(grid.origin.x_m + (col + 0.5) * grid.resolution_m, grid.origin.y_m + (row + 0.5) * grid.resolution_m);
        if ((c - f.at_m).norm() <= r) grid.at(col, row) = 100;
      }
  }
}

hal::OccupancyGrid body_obstacles_at_end(const sim::Simulator& sim, const hal::RobotDescription& robot) {
  hal::OccupancyGrid body = sim::body_obstacles(sim.scene(), 0.05, robot.body_height_m, 0.05);
  paint_doors_shut_for_good(sim, body);
  return body;
}

hal::OccupancyGrid reachable_free_area(const sim::Simulator& sim, const hal::RobotDescription& robot, const hal::Pose2& start) {
  const eval::TruthPaths paths(body_obstacles_at_end(sim, robot), robot.body_radius_m);
  return paths.reachable_area(Eigen::Vector2d(start.x_m, start.y_m), robot.body_radius_m);
}

MissionTimeline::MissionTimeline(hal::OccupancyGrid reachable_area, const Eigen::Isometry3d& T_world_map, double period_s)
    : area_(std::move(reachable_area)), T_world_map_(T_world_map), period_s_(period_s) {}

void MissionTimeline::observe(const stack::robot::RobotProgram& robot, double t_s) {
  if (t_s < next_s_) return;
  next_s_ = t_s + period_s_;
  const std::optional<hal::OccupancyGrid> map = robot.current_map();
  coverage_.emplace_back(t_s, map ? eval::explored_fraction(area_, *map, T_world_map_) : 0.0);
}

namespace {

// The robot's map pose against the truth at the same log step (both at
// 10 Hz), in the world, thinned to about 2000 points for the plot.
eval::PlotSeries pose_error_series(const Observer& obs, const Eigen::Isometry3d& T_world_map) {
  eval::PlotSeries s{"position error", {}, {}, {200, 40, 40}};
  const auto& truth = obs.truth();
  const auto& est = obs.robot_map_poses();
  const std::size_t n = std::min(truth.size(), est.size());
  const std::size_t every = std::max<std::size_t>(1, n / 2000);
  for (std::size_t i = 0; i < n; i += every) {
    const Eigen::Vector3d d = (T_world_map * est[i].T).translation() - truth[i].T.translation();
    s.x.push_back(truth[i].stamp);
    s.y.push_back(d.head<2>().norm());
  }
  return s;
}

}  // namespace

void MissionTimeline::write_plots(const Observer& obs, double explore_ended_s, const std::string& out_dir,
                                  std::vector<std::string>& images) const {
  eval::LinePlot cov;
  cov.title = "exploration coverage over time (of the reachable free area)";
  cov.x_label = "simulated time [s]";
  cov.y_label = "explored fraction";
  eval::PlotSeries c{"explored", {}, {}, {30, 110, 200}};
  for (const auto& [t, f] : coverage_) c.x.push_back(t), c.y.push_back(f);
  cov.series.push_back(c);
  if (explore_ended_s >= 0.0) {
    // The end of exploration as a vertical pair of points.
    cov.series.push_back({"exploration ended", {explore_ended_s, explore_ended_s}, {0.0, 1.0}, {120, 120, 120}});
  }
  cov.y_limit = 0.99;
  cov.y_limit_label = "goal 99 %";
  eval::write_line_plot_png(cov, out_dir + "/coverage_over_time.png");
  images.push_back("coverage_over_time.png");

  eval::LinePlot err;
  err.title = "pose error over time (robot's map pose vs truth)";
  err.x_label = "simulated time [s]";
  err.y_label = "position error [m]";
  err.series.push_back(pose_error_series(obs, T_world_map_));
  err.y_limit = 0.03;
  err.y_limit_label = "ATE goal 3 cm";
  eval::write_line_plot_png(err, out_dir + "/pose_error_over_time.png");
  images.push_back("pose_error_over_time.png");
}

}  // namespace aimbot::tools
