// The sweep's summary: what a reader of many runs wants first: how many
// passed, for each criterion its mean and its worst run, the headline
// figures, and every failure with the seed that reproduces it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "sweep_command.hpp"

namespace aimbot::tools {
namespace {

// Figures shown for every sweep when the runs report them (criteria or not).
const char* const kHeadline[] = {"explored_fraction", "exploration_path_m", "map_iou", "ate_rmse_m", "recon_accuracy_rms_m",
                                 "recon_completeness", "collisions", "goal_reach_rate", "path_length_ratio",
                                 "mission_time_s", "wall_time_s"};

// How far a value is on the wrong side of its criterion (larger is worse).
double badness(const eval::Criterion& c, double v) {
  if (c.op == ">=" || c.op == ">") return c.threshold - v;
  if (c.op == "<=" || c.op == "<") return v - c.threshold;
  return std::abs(v - c.threshold) * (c.op == "!=" ? -1.0 : 1.0);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5g", v);
  return buf;
}

struct Column {
  double sum = 0.0;
  int n = 0;
  std::optional<double> worst, low, high;
  std::string worst_run, low_run, high_run;
  void add(double v, const std::string& run) {
    if (!std::isfinite(v)) return;
    sum += v;
    ++n;
    if (!low || v < *low) low = v, low_run = run;
    if (!high || v > *high) high = v, high_run = run;
  }
};

std::string criteria_table(const std::vector<SweepRun>& runs) {
  std::vector<eval::Criterion> keys;  // first-seen order
  for (const auto& r : runs)
    for (const auto& c : r.report.criteria)
      if (std::none_of(keys.begin(), keys.end(), [&](const auto& k) { return k.metric == c.metric && k.op == c.op && k.threshold == c.threshold; }))
        keys.push_back(c);
  std::string out = keys.empty() ? "" : "criteria (mean, worst run):\n";
  for (const auto& k : keys) {
    Column col;
    int passed = 0;
    for (const auto& r : runs)
      for (const auto& c : r.report.criteria)
        if (c.metric == k.metric && c.op == k.op && c.threshold == k.threshold) {
          col.add(c.value, r.label);
          passed += c.passed ? 1 : 0;
          if (std::isfinite(c.value) && (!col.worst || badness(k, c.value) > badness(k, *col.worst))) col.worst = c.value, col.worst_run = r.label;
        }
    char line[256];
    std::snprintf(line, sizeof line, "  %-34s %-8s mean %-10s worst %-10s (%s)  passed %d/%d\n", k.metric.c_str(),
                  (k.op + " " + number(k.threshold)).c_str(), col.n ? number(col.sum / col.n).c_str() : "-",
                  col.worst ? number(*col.worst).c_str() : "-", col.worst_run.c_str(), passed, col.n);
    out += line;
  }
  return out;
}

std::string headline_table(const std::vector<SweepRun>& runs) {
  std::string out;
  for (const char* name : kHeadline) {
    Column col;
    for (const auto& r : runs)
      if (const auto v = r.report.get(name)) col.add(*v, r.label);
    if (!col.n) continue;
    char line[256];
    std::snprintf(line, sizeof line, "  %-34s mean %-10s min %-10s (%s)  max %-10s (%s)\n", name, number(col.sum / col.n).c_str(),
                  number(*col.low).c_str(), col.low_run.c_str(), number(*col.high).c_str(), col.high_run.c_str());
    out += line;
  }
  return out.empty() ? out : "figures (mean, min, max):\n" + out;
}

}  // namespace

std::string summarize_sweep(const std::string& scenario, const std::vector<SweepRun>& runs) {
  const auto passed = std::count_if(runs.begin(), runs.end(), [](const SweepRun& r) { return r.passed(); });
  std::string out = "sweep " + scenario + ": " + std::to_string(passed) + "/" + std::to_string(runs.size()) + " runs passed\n";
  out += criteria_table(runs);
  out += headline_table(runs);
  std::string failures;
  for (const auto& r : runs) {
    if (r.passed()) continue;
    std::string why;
    if (!r.has_metrics) why = "no metrics (exit " + std::to_string(r.exit_status) + ")";
    for (const auto& c : r.report.criteria)
      if (!c.passed) why += (why.empty() ? "" : "; ") + c.metric + " " + c.op + " " + number(c.threshold) + " (value " + number(c.value) + ")";
    if (why.empty()) why = "exit " + std::to_string(r.exit_status);
    failures += "  " + r.label + ": " + why + "  [log " + r.log + "]\n";
  }
  if (!failures.empty()) out += "failures:\n" + failures;
  return out;
}

}  // namespace aimbot::tools
