// `aimbot sweep SCENARIO.yaml --seeds 1-20 [--worlds 1-5] --out DIR`:
// the same scenario over many seeds (and over generated worlds), each run a
// child `aimbot run` (a crash or a hang-up of one run is that run's failure,
// not the sweep's), `jobs` at a time. Prints, for every criterion, the mean
// and the worst value with its run, then every failure with its seed and
// log; writes DIR/sweep.csv (one row a run) and DIR/sweep.txt (the summary).
// Exit status 0 when every run passed, 1 otherwise, 2 on bad input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aimbot/eval/metrics_report.hpp"

namespace aimbot::tools {

// "1-20", "3", "1,4,9-12" -> the numbers in order; InputError otherwise.
std::vector<std::uint64_t> parse_number_list(const std::string& text, const std::string& flag);

struct SweepOptions {
  std::string scenario_path;
  std::string out_dir;
  std::vector<std::uint64_t> seeds;   // empty: the scenario's own seed
  std::vector<std::uint64_t> worlds;  // generator seeds; empty: the scenario's world
  int jobs = 1;
  std::string exe;  // the aimbot binary (this one)
};

struct SweepRun {
  std::string label;  // "seed 3" or "world 2 seed 1"
  std::string dir, log;
  int exit_status = 0;  // of the child; 128+N: killed by signal N
  bool has_metrics = false;
  eval::MetricsReport report;
  bool passed() const { return exit_status == 0 && has_metrics && report.passed(); }
};

// The summary text (criteria: mean, worst and where; failures). Pure, for tests.
std::string summarize_sweep(const std::string& scenario, const std::vector<SweepRun>& runs);

int sweep_command(const SweepOptions& options);

}  // namespace aimbot::tools
