// What a run shows while it runs, on standard error so the summary on
// standard output stays clean for scripts:
//   on a terminal, one line rewritten in place (phase, goals done / total,
//   simulated and wall time), at most four times a wall second;
//   otherwise (CI, a pipe, a file) a plain line when the phase changes and
//   then every `plain_every_sim_s` simulated seconds.
// Quiet shows nothing. The display never reads the clock it reports: the
// caller passes both times in.
#pragma once

#include <cstdio>
#include <string>

namespace aimbot::stack::robot {
class RobotProgram;
}

namespace aimbot::tools {

class GoalHarness;

struct ProgressState {
  std::string phase;      // "explore", "tour", "goals", "drive", ...
  int done = 0, total = 0;  // goals done of total (total 0: not counted)
  std::string unit;         // what `done` counts: "frontier goals", "stops"
  double sim_s = 0.0, wall_s = 0.0;
};

// The progress of whatever the run is doing: the mission's phase, the
// navigation goals of a goal scenario, or the scan tour's stops.
ProgressState describe_progress(const stack::robot::RobotProgram& robot, const GoalHarness* goals);

class ProgressDisplay {
 public:
  enum class Style { kQuiet, kTerminal, kPlain };
  // kTerminal when `out` is a terminal, else kPlain; kQuiet when `quiet`.
  static Style detect(std::FILE* out, bool quiet);
  ProgressDisplay(std::FILE* out, Style style, double plain_every_sim_s = 30.0);
  // False when quiet: the caller need not describe the progress at all.
  bool shown() const { return style_ != Style::kQuiet; }
  void update(const ProgressState& s);
  // Ends the in-place line (a terminal) so what follows starts on its own.
  void finish();
  // The line shown for a state (without line ending).
  static std::string format(const ProgressState& s);

 private:
  std::FILE* out_;
  Style style_;
  double plain_every_sim_s_;
  std::string last_phase_;
  int last_done_ = -1;
  double last_shown_sim_s_ = -1e9, last_shown_wall_s_ = -1e9;
  bool line_open_ = false;
};

}  // namespace aimbot::tools
