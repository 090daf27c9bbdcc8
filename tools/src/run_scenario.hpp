// `aimbot run`: the composition root of a scenario. It builds the backend
// (the simulator, or a log for replay), hands its interfaces to the robot
// program (stack/robot), adds what the scenario asks of the robot (the
// scripted harness of the older scenarios, navigation goals, or the robot's
// own scan tour) and an observer with ground truth that the robot never
// reads, steps them in simulated time, and scores the run.
#pragma once

#include <optional>
#include <string>

#include "aimbot/eval/metrics_report.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

struct RunOptions {
  std::string out_dir;
  std::optional<std::uint64_t> seed;  // overrides the scenario's
  bool quiet = false;
  // A mission killed on its tour goes on from out_dir's checkpoint
  // (mission_resume.hpp); without one it starts again.
  bool resume = false;
  // Everything the robot program took and sent, to out_dir/robot.bag
  // (hal/recorder.hpp); the run fails when the bag could not be written.
  bool record = false;
};

// Writes groundtruth.tum, odometry.tum, metrics.json, report.html (+ PNG)
// and what the scenario's parts produce into out_dir, after clearing what a
// previous run there left of those. Returns the scored report. Throws
// InputError on bad input.
eval::MetricsReport run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace aimbot::tools
