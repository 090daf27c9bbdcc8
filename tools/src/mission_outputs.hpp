// Scoring a mission run (issue 12) against the truth: how much of the
// reachable building the robot explored, its map, the exploration's path
// and why it stopped; exploration.txt lists the stop reason, blacklisted and
// unexplored frontiers, and mission_map.png (appended to `images`) the built
// map over the true map with the true and estimated paths, the exploration
// goals and the tour; the timeline's plots (coverage, pose error over time). Evaluation
// code: the robot program is only read.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/mission.hpp"
#include "mission_timeline.hpp"
#include "observer.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

// `tour` is the robot's scan tour (none when it never planned one);
// `slam_map` in the robot's map frame, which is T_world_map in the world;
// `truth_grid` the world's LiDAR-height grid; the scenario gives the true
// start, the LiDAR the map is judged seeable with, and the explorer's and
// costmap's options for the yardstick (exploration_yardstick.hpp).
void score_mission(const stack::robot::Mission& mission, const stack::robot::ScanTour* tour, const Observer& obs, const MissionTimeline& timeline, const sim::Simulator& sim,
                   const hal::RobotDescription& robot, const hal::OccupancyGrid& slam_map, const Eigen::Isometry3d& T_world_map,
                   const hal::OccupancyGrid& truth_grid, const Scenario& sc, const std::string& out_dir, eval::MetricsReport& r,
                   std::vector<std::string>& images);

}  // namespace aimbot::tools
