// The judge's timeline of a mission: every `period_s` of simulated time the
// robot's current map is compared with the reachable free area (the
// explored fraction over time); at the end, with the observer's logs, the
// plots of the report: exploration coverage and pose error over time.
// Evaluation code: the robot program is only read, never steered.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "observer.hpp"

namespace aimbot::tools {

// Where the body can be (table tops block it), swept by its radius, from
// the true start: the area a complete exploration knows. A door shut for
// good (a door_closed fault without duration_s) closes what lies behind it;
// one shut for a while does not (the robot can come back).
hal::OccupancyGrid reachable_free_area(const sim::Simulator& sim, const hal::RobotDescription& robot, const hal::Pose2& start);

// The building as the mission ends: every door shut for good painted into
// `grid` (world frame) as the post that shuts it, occupied (100).
void paint_doors_shut_for_good(const sim::Simulator& sim, hal::OccupancyGrid& grid);
// What the body can hit (sim::body_obstacles at 5 cm, table tops included)
// in the building as the mission ends.
hal::OccupancyGrid body_obstacles_at_end(const sim::Simulator& sim, const hal::RobotDescription& robot);

class MissionTimeline {
 public:
  // T_world_map: the robot's map frame in the world (its start pose).
  MissionTimeline(hal::OccupancyGrid reachable_area, const Eigen::Isometry3d& T_world_map, double period_s = 10.0);
  // After every robot tick; samples when period_s has passed.
  void observe(const stack::robot::RobotProgram& robot, double t_s);
  const hal::OccupancyGrid& reachable_area() const { return area_; }
  // (simulated time s, explored fraction) in time order.
  const std::vector<std::pair<double, double>>& coverage() const { return coverage_; }
  // A resumed run: the samples of the lives before go on.
  void restore(std::vector<std::pair<double, double>> coverage) {
    coverage_ = std::move(coverage);
    if (!coverage_.empty()) next_s_ = coverage_.back().first + period_s_;
  }
  // Writes coverage_over_time.png and pose_error_over_time.png into out_dir
  // and appends their names to `images`. `explore_ended_s` (< 0: not ended)
  // is marked as the end of exploration.
  void write_plots(const Observer& obs, double explore_ended_s, const std::string& out_dir, std::vector<std::string>& images) const;

 private:
  hal::OccupancyGrid area_;
  Eigen::Isometry3d T_world_map_;
  double period_s_, next_s_ = 0.0;
  std::vector<std::pair<double, double>> coverage_;
};

}  // namespace aimbot::tools
