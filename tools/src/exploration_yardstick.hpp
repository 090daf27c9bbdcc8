// The yardstick of a mission's exploration path: the same explorer
// (stack::exploration::Explorer with the mission's options, on the same
// kind of costmap) given perfect mapping and motion. Its map is the true
// grid revealed by ideal LiDAR rays (the real field of view and range, no
// noise) from every point it has been; it moves along the true shortest
// paths at a constant speed and asks the explorer again every metre and on
// arrival. The real run's exploration path over this one is the price of
// real sensing, SLAM and driving. Evaluation code: it reads ground truth,
// and only the judge runs it.
#pragma once

#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"
#include "aimbot/stack/exploration/explorer.hpp"

namespace aimbot::tools {

struct YardstickSensor {
  double fov_rad = 270.0 * 3.14159265358979 / 180.0;
  double range_m = 18.0;
  double step_rad = 0.5 * 3.14159265358979 / 180.0;
};

struct YardstickResult {
  double path_m = 0.0;
  int goals = 0;
  stack::exploration::ExplorationStatus status = stack::exploration::ExplorationStatus::kExploring;
  std::string stop_reason;
  std::vector<stack::exploration::FrontierNote> left;  // when it stopped with frontiers left
};

// truth: the LiDAR-height grid (world frame); body: what the body can hit,
// for the paths; start: the true start pose.
YardstickResult oracle_exploration(const hal::OccupancyGrid& truth, const hal::OccupancyGrid& body, const hal::Pose2& start,
                                   double robot_radius_m, const stack::exploration::ExplorationOptions& options,
                                   const stack::costmap::CostmapOptions& costmap, const YardstickSensor& sensor,
                                   double speed_mps = 0.4);

}  // namespace aimbot::tools
