// The navigation task of a scenario: seeded random goals, reachable in the
// true map with clearance (eval::TruthPaths), handed to the robot program one
// at a time in its map frame, like a user clicking goals. Each goal ends when
// the robot says so (succeeded or a typed failure) or after its timeout (the
// harness then cancels it); the outcome is scored against the truth.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "aimbot/eval/navigation_metrics.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

class GoalHarness {
 public:
  // T_map_world: the robot's map frame from the world (identity for a saved
  // map in world coordinates; the start pose's inverse for SLAM).
  // Goals are never drawn within reach of a walking obstacle's route (a
  // person walking back and forth over a goal would hold it for ever).
  // `paths` draws the goals and measures the shortest path with the
  // robot's safety margin; `tight` measures it grazing obstacles.
  GoalHarness(const GoalsSpec& spec, const eval::TruthPaths& paths, const eval::TruthPaths& tight, const hal::Pose2& start,
              const hal::Pose2& T_map_world, std::uint64_t seed, const std::vector<sim::MovingObstacle>& walkers = {},
              double robot_radius_m = 0.3);
  // Before each backend advance.
  void step(stack::robot::RobotProgram& robot, const sim::Simulator& sim);
  bool done() const { return next_ >= goals_.size() && !active_; }
  std::size_t planned_goals() const { return goals_.size(); }
  const std::vector<eval::GoalOutcome>& outcomes() const { return outcomes_; }

 private:
  void finish_goal(const stack::robot::RobotProgram& robot, const sim::Simulator& sim, const std::string& result, bool reached);
  GoalsSpec spec_;
  const eval::TruthPaths& paths_;
  const eval::TruthPaths& tight_;
  hal::Pose2 T_map_world_;
  std::vector<hal::Pose2> goals_;
  std::size_t next_ = 0;
  bool active_ = false;
  double started_s_ = 0.0, started_distance_m_ = 0.0, shortest_m_ = 0.0, shortest_tight_m_ = 0.0;
  std::vector<eval::GoalOutcome> outcomes_;
};

}  // namespace aimbot::tools
