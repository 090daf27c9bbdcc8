// A scenario's metrics and pass/fail criteria, and their JSON form.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aimbot::eval {

// "metric op threshold", e.g. {"ate_se2_rmse_m", "<", 0.10}. value and passed
// are filled by evaluate_criteria.
struct Criterion {
  std::string metric;
  std::string op;  // one of < <= > >= == != ("==" compares exactly)
  double threshold = 0;
  double value = 0;
  bool passed = false;
};

struct MetricsReport {
  std::string scenario;
  std::vector<std::pair<std::string, double>> metrics;  // insertion order
  std::vector<Criterion> criteria;

  // True iff every criterion passed (vacuously true without criteria).
  // Criteria that were never evaluated count as failed.
  bool passed() const;
  // Replaces the value of an existing metric in place, else appends.
  void set(const std::string& name, double value);
  std::optional<double> get(const std::string& name) const;
};

// Wall-clock figures (seconds of the machine's time, or ratios of simulated
// to wall time) depend on the machine and its load, not on the code under
// test: they are reported, never judged. By convention their names end in
// "_wall_s", begin with "wall_", or are "real_time_factor"; scenario loaders refuse criteria on
// them (speed is measured as a ratio in one run, in the benchmark label).
bool is_wall_clock_metric(std::string_view name);

// True for the six supported operators; lets scenario loaders reject a bad
// op when parsing instead of when evaluating.
bool is_valid_op(std::string_view op);

// value op threshold; false whenever value or threshold is NaN (so "!="
// cannot pass on a missing metric). LogicError on an unknown op.
bool compare(double value, std::string_view op, double threshold);

// Fills value and passed of each criterion. A criterion naming a metric that
// does not exist gets value NaN and fails (it is never dropped).
// Throws InputError "SOURCE: criteria[i] (METRIC): unknown op 'X' ..." where
// SOURCE is source_file, or the scenario name when source_file is empty.
void evaluate_criteria(MetricsReport& report, const std::string& source_file = "");

// Writes {"scenario", "passed", "metrics": {name: value, ...} (insertion
// order), "criteria": [{"metric", "op", "threshold", "value", "passed"}]}.
// NaN/inf values are written as null. Temporary file + rename.
// Throws InputError if the file cannot be written.
// `images` (the report's images, relative to the file's folder) are listed
// under "images" so that the report can be rendered again from the folder.
void write_metrics_json(const MetricsReport& report, const std::string& path, const std::vector<std::string>& images = {});

// What write_metrics_json wrote, criteria evaluated again on the metrics
// (null values read as NaN). Throws InputError naming the file and the key
// (or the JSON parser's position) on anything else.
struct SavedMetrics {
  MetricsReport report;
  std::vector<std::string> images;
};
SavedMetrics read_metrics_json(const std::string& path);

}  // namespace aimbot::eval
