// Scoring and writing a scenario run's results: the figures of each part
// (odometry, SLAM, AMCL, navigation, scans, plans) against the truth, the
// TUM files and maps, metrics.json and report.html. Evaluation code: the
// robot program is read, never changed. `resumed`: the judge's checkpoint a
// resumed mission went on from (its logs are already in the observer).
#pragma once

#include <string>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "goal_harness.hpp"
#include "observer.hpp"
#include "run_checkpoint.hpp"
#include "scan_session.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

class MissionTimeline;

struct RunRecord {
  std::string name, out_dir;
  double wall_s = 0.0, sim_time_s = 0.0;
  bool task_completed = false;
  std::vector<std::string> images;  // report images, relative to out_dir
};

eval::MetricsReport score_sim(const Scenario& sc, RunRecord& rec, const sim::Simulator& sim, const hal::RobotDescription& robot,
                              const hal::OccupancyGrid& truth_grid, const stack::robot::RobotProgram& program,
                              const Observer& observer, const GoalHarness* goals, const ScanScoring* scoring,
                              const stack::planning::ScanPlan* tour_plan, const MissionTimeline* timeline = nullptr,
                              const JudgeCheckpoint* resumed = nullptr);

eval::MetricsReport score_replay(RunRecord& rec, const stack::robot::RobotProgram& program, std::size_t dropped_records);

// What the robot's own SLAM made, without truth: slam_trajectory.tum,
// slam_map.* and its counts (replay and real runs).
void score_own_slam(RunRecord& rec, const stack::robot::RobotProgram& program, eval::MetricsReport& r);

// Criteria, metrics.json and report.html.
eval::MetricsReport finish_report(const Scenario& sc, const RunRecord& rec, eval::MetricsReport report);

}  // namespace aimbot::tools
