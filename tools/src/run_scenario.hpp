// `aimbot run`: drives the simulated robot through a scenario's scripted
// route and scores the run. The scripted controller steers on ground truth:
// it is the test harness, not the stack (the stack only ever sees the HAL).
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
};

// Writes groundtruth.tum, odometry.tum, metrics.json, report.html (+ PNG)
// into out_dir and returns the scored report. Throws InputError on bad input.
eval::MetricsReport run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace aimbot::tools
