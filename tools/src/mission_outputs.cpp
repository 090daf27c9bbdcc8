#include "mission_outputs.hpp"

#include <cmath>
#include <cstdio>

#include "aimbot/eval/map_metrics.hpp"
#include "aimbot/eval/navigation_metrics.hpp"
#include "aimbot/eval/report.hpp"
#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "exploration_yardstick.hpp"

namespace aimbot::tools {
namespace {

std::string note_lines(const char* title, const std::vector<stack::exploration::FrontierNote>& notes, const Eigen::Isometry3d& T_world_map) {
  std::string text = std::string(title) + ": " + std::to_string(notes.size()) + "\n";
  char line[96];
  for (const auto& n : notes) {
    const Eigen::Vector3d w = T_world_map * Eigen::Vector3d(n.at_m.x(), n.at_m.y(), 0.0);
    std::snprintf(line, sizeof line, "  at (%.2f, %.2f) m in the world: ", w.x(), w.y());
    text += line + n.reason + "\n";
  }
  return text;
}

}  // namespace

void score_mission(const stack::robot::Mission& mission, const stack::robot::ScanTour* tour, const Observer& obs, const MissionTimeline& timeline, const sim::Simulator& sim,
                   const hal::RobotDescription& robot, const hal::OccupancyGrid& slam_map, const Eigen::Isometry3d& T_world_map,
                   const hal::OccupancyGrid& truth_grid_at_start, const Scenario& sc, const std::string& out_dir, eval::MetricsReport& r,
                   std::vector<std::string>& images) {
  // Judged against the building as it ends: a door shut for good is a wall
  // (the room behind it is neither to be mapped nor to be explored, and the
  // yardstick explorer meets the same door).
  hal::OccupancyGrid truth_grid = truth_grid_at_start;
  paint_doors_shut_for_good(sim, truth_grid);
  const hal::Pose2& start = sc.start;
  const double lidar_range_m = sc.sim.lidar.range_max_m;
  using stack::exploration::ExplorationStatus;
  const stack::robot::ExplorationRecord ex = mission.exploration();
  const hal::OccupancyGrid& area = timeline.reachable_area();
  r.set("mission_completed", mission.phase() == stack::robot::MissionPhase::kDone ? 1.0 : 0.0);
  r.set("explored_fraction", eval::explored_fraction(area, slam_map, T_world_map));
  // The map judged on what a LiDAR could see from anywhere the robot can
  // go (a solid cabinet's inside is no mapping error; a room never entered is).
  const hal::OccupancyGrid body = body_obstacles_at_end(sim, robot);
  const eval::TruthPaths paths(body, robot.body_radius_m);
  const hal::OccupancyGrid centres = paths.reachable_area(Eigen::Vector2d(start.x_m, start.y_m), 0.0);
  std::vector<hal::StampedPose> vantage;
  const int every = std::max(1, static_cast<int>(std::lround(0.5 / centres.resolution_m)));
  for (int row = 0; row < centres.height; row += every)
    for (int col = 0; col < centres.width; col += every)
      if (centres.at(col, row) == 0) {
        hal::StampedPose p;
        p.T.translation() = Eigen::Vector3d(centres.origin.x_m + (col + 0.5) * centres.resolution_m,
                                            centres.origin.y_m + (row + 0.5) * centres.resolution_m, 0.0);
        vantage.push_back(p);
      }
  const std::vector<std::uint8_t> seeable = eval::observable_cells(truth_grid, vantage, robot.T_footprint_laser(), lidar_range_m, 2.0 * M_PI,
                                                                   M_PI / 360.0);
  r.set("map_iou", eval::map_iou(truth_grid, slam_map, T_world_map, 1, &seeable));
  r.set("exploration_path_m", obs.exploration_path_m());
  // The same explorer with perfect mapping and motion (the yardstick).
  YardstickSensor lidar;
  lidar.fov_rad = sc.sim.lidar.fov_deg * M_PI / 180.0;
  lidar.range_m = lidar_range_m;
  lidar.step_rad = sc.sim.lidar.resolution_deg * M_PI / 180.0;
  const YardstickResult oracle = oracle_exploration(truth_grid, body, start, robot.body_radius_m, sc.mission.options.exploration,
                                                    sc.robot.costmap, lidar);
  r.set("exploration_path_oracle_m", oracle.path_m);
  r.set("exploration_path_ratio", oracle.path_m > 0.0 ? obs.exploration_path_m() / oracle.path_m : std::nan(""));
  r.set("exploration_oracle_complete", oracle.status == stack::exploration::ExplorationStatus::kComplete ? 1.0 : 0.0);
  const double ended = mission.explore_ended_s() >= 0.0 ? mission.explore_ended_s() : sim.time();
  r.set("exploration_time_s", ended - std::max(0.0, mission.explore_started_s()));
  r.set("exploration_complete", ex.status == ExplorationStatus::kComplete ? 1.0 : 0.0);
  r.set("exploration_stopped_by_budget", ex.status == ExplorationStatus::kTimeBudget ? 1.0 : 0.0);
  r.set("exploration_goals", static_cast<double>(ex.goals_issued.size()));
  r.set("exploration_blacklisted", static_cast<double>(ex.blacklist.size()));
  r.set("exploration_frontiers_left", static_cast<double>(ex.left_unexplored.size()));
  r.set("mission_time_s", sim.time());

  // The built map with what the robot did on it, in its own frame: the
  // true path (mapped into that frame by the judge), the exploration goals in
  // the order given, and the scan tour.
  const auto points = [](const auto& xy) {
    std::vector<hal::StampedPose> out;
    for (const Eigen::Vector2d& p : xy) {
      hal::StampedPose s;
      s.T.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
      out.push_back(s);
    }
    return out;
  };
  std::vector<Eigen::Vector2d> tour_xy;
  if (tour)
    for (const auto& stop : tour->stops()) tour_xy.push_back(stop.position_m);
  using C = eval::MapComparisonColours;
  const std::vector<std::array<std::uint8_t, 3>> cells = eval::map_comparison_rgb(truth_grid, slam_map, T_world_map);
  eval::render_map_png(slam_map,
                       {{"true path", eval::transform(T_world_map.inverse(), obs.truth()), {20, 140, 40}},
                        {"robot's estimate of its path", obs.robot_map_poses(), {150, 60, 170}},
                        {"exploration goals (frontiers), in order", points(ex.goals_issued), {230, 120, 0}},
                        {"scan tour", points(tour_xy), {40, 60, 220}},
                        {"built wall, true wall (black)", {}, C::kWall},
                        {"built wall the truth lacks", {}, C::kFalseWall},
                        {"true wall the map calls free", {}, C::kMissedWall},
                        {"true free space left unknown", {}, C::kUnexplored}},
                       out_dir + "/mission_map.png", 1200, &cells);
  images.push_back("mission_map.png");
  timeline.write_plots(obs, mission.explore_ended_s(), out_dir, images);

  std::string text = std::string("mission: ") + stack::robot::to_string(mission.phase()) +
                     (mission.failure().empty() ? "" : " (" + mission.failure() + ")") + "\n";
  text += std::string("exploration: ") + stack::exploration::to_string(ex.status) + (ex.stop_reason.empty() ? "" : ": " + ex.stop_reason) + "\n";
  text += note_lines("blacklisted", ex.blacklist, T_world_map);
  text += note_lines("left unexplored", ex.left_unexplored, T_world_map);
  char yard[160];
  std::snprintf(yard, sizeof yard, "yardstick (the same explorer, perfect mapping and motion): %.1f m, %d goals, ", oracle.path_m, oracle.goals);
  text += yard + std::string(stack::exploration::to_string(oracle.status)) + (oracle.stop_reason.empty() ? "" : ": " + oracle.stop_reason) + "\n";
  io::write_file_atomic(out_dir + "/exploration.txt", text);
}

}  // namespace aimbot::tools
