#include "progress.hpp"

#include <unistd.h>

#include <cmath>

#include "aimbot/stack/robot/robot_program.hpp"
#include "goal_harness.hpp"

namespace aimbot::tools {

ProgressState describe_progress(const stack::robot::RobotProgram& robot, const GoalHarness* goals) {
  ProgressState s;
  if (const auto* m = robot.mission()) {
    s.phase = stack::robot::to_string(m->phase());
    if (m->phase() == stack::robot::MissionPhase::kExplore) {
      // Exploration has no known total: goals issued, frontiers still seen.
      s.done = static_cast<int>(m->explorer().goals_issued().size());
      s.unit = "frontier goals, " + std::to_string(m->explorer().frontiers_last_seen()) + " frontiers seen";
      return s;
    }
  } else if (goals) {
    s.phase = "goals";
    s.done = static_cast<int>(goals->outcomes().size());
    s.total = static_cast<int>(goals->planned_goals());
    s.unit = "goals";
    return s;
  } else {
    s.phase = robot.scan_tour() ? "tour" : "drive";
  }
  if (const auto* tour = robot.scan_tour()) {
    const auto& st = tour->stats();
    s.done = st.stops_reached + st.stops_skipped;
    s.total = st.stops;
    s.unit = "stops, " + std::to_string(st.shots_taken) + " shots";
  }
  return s;
}

ProgressDisplay::Style ProgressDisplay::detect(std::FILE* out, bool quiet) {
  if (quiet) return Style::kQuiet;
  return isatty(fileno(out)) ? Style::kTerminal : Style::kPlain;
}

ProgressDisplay::ProgressDisplay(std::FILE* out, Style style, double plain_every_sim_s)
    : out_(out), style_(style), plain_every_sim_s_(plain_every_sim_s) {}

namespace {
std::string clock_text(double s) {
  const long total = std::lround(std::max(0.0, s));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", total / 60, total % 60);
  return buf;
}
}  // namespace

std::string ProgressDisplay::format(const ProgressState& s) {
  std::string line = "[" + s.phase + "]";
  if (s.total > 0)
    line += " " + std::to_string(s.done) + "/" + std::to_string(s.total) + " " + s.unit;
  else if (!s.unit.empty())
    line += " " + std::to_string(s.done) + " " + s.unit;
  line += "  sim " + clock_text(s.sim_s) + "  wall " + clock_text(s.wall_s);
  return line;
}

void ProgressDisplay::update(const ProgressState& s) {
  if (style_ == Style::kQuiet) return;
  if (style_ == Style::kTerminal) {
    const bool changed = s.phase != last_phase_ || s.done != last_done_;
    if (!changed && s.wall_s - last_shown_wall_s_ < 0.25) return;
    // \r and "erase to end of line": the line shrinks as well as grows.
    std::fprintf(out_, "\r%s\033[K", format(s).c_str());
    line_open_ = true;
  } else {
    // A log gets a line per phase and then one per period, not one per goal.
    if (s.phase == last_phase_ && s.sim_s - last_shown_sim_s_ < plain_every_sim_s_) return;
    std::fprintf(out_, "%s\n", format(s).c_str());
  }
  std::fflush(out_);
  last_phase_ = s.phase;
  last_done_ = s.done;
  last_shown_sim_s_ = s.sim_s;
  last_shown_wall_s_ = s.wall_s;
}

void ProgressDisplay::finish() {
  if (line_open_) std::fprintf(out_, "\n");
  line_open_ = false;
  std::fflush(out_);
}

}  // namespace aimbot::tools
