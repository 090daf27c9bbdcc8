// Metrics, criteria and metrics.json (see metrics_report.hpp).
#include "aimbot/eval/metrics_report.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"

namespace aimbot::eval {
namespace {

// JSON has no NaN/inf; null says "no value" unambiguously.
nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}


}  // namespace

bool MetricsReport::passed() const {
  return std::all_of(criteria.begin(), criteria.end(), [](const Criterion& c) { return c.passed; });
}

void MetricsReport::set(const std::string& name, double value) {
  for (auto& [n, v] : metrics) {
    if (n == name) {
      v = value;
      return;
    }
  }
  metrics.emplace_back(name, value);
}

std::optional<double> MetricsReport::get(const std::string& name) const {
  for (const auto& [n, v] : metrics)
    if (n == name) return v;
  return std::nullopt;
}

bool is_wall_clock_metric(std::string_view name) {
  constexpr std::string_view suffix = "_wall_s";
  return name == "real_time_factor" || name.substr(0, 5) == "wall_" ||
         (name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix);
}

bool is_valid_op(std::string_view op) {
  return op == "<" || op == "<=" || op == ">" || op == ">=" || op == "==" || op == "!=";
}

bool compare(double value, std::string_view op, double threshold) {
  AIMBOT_CHECK(is_valid_op(op), "unknown comparison op '" + std::string(op) + "'");
  // IEEE "NaN != x" is true; a missing or undefined metric must never pass.
  if (std::isnan(value) || std::isnan(threshold)) return false;
  if (op == "<") return value < threshold;
  if (op == "<=") return value <= threshold;
  if (op == ">") return value > threshold;
  if (op == ">=") return value >= threshold;
  if (op == "==") return value == threshold;
  return value != threshold;
}

void evaluate_criteria(MetricsReport& report, const std::string& source_file) {
  const std::string& source = source_file.empty() ? report.scenario : source_file;
  for (std::size_t i = 0; i < report.criteria.size(); ++i) {
    Criterion& c = report.criteria[i];
    if (!is_valid_op(c.op))
      throw input_error(source, "criteria[" + std::to_string(i) + "] (" + c.metric + ")",
                        "unknown op '" + c.op + "' (expected < <= > >= == !=)");
    c.value = report.get(c.metric).value_or(std::numeric_limits<double>::quiet_NaN());
    c.passed = compare(c.value, c.op, c.threshold);
  }
}

void write_metrics_json(const MetricsReport& report, const std::string& path, const std::vector<std::string>& images) {
  nlohmann::ordered_json j;
  j["scenario"] = report.scenario;
  j["passed"] = report.passed();
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [name, value] : report.metrics) metrics[name] = number_or_null(value);
  j["metrics"] = std::move(metrics);
  nlohmann::ordered_json criteria = nlohmann::ordered_json::array();
  for (const Criterion& c : report.criteria) {
    criteria.push_back({{"metric", c.metric},
                        {"op", c.op},
                        {"threshold", number_or_null(c.threshold)},
                        {"value", number_or_null(c.value)},
                        {"passed", c.passed}});
  }
  j["criteria"] = std::move(criteria);
  j["images"] = images;
  io::write_file_atomic(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

SavedMetrics read_metrics_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read file");
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  const auto number = [&](const nlohmann::ordered_json& v, const std::string& key) {
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) throw input_error(path, key, "must be a number or null");
    return v.get<double>();
  };
  const auto text = [&](const nlohmann::ordered_json& v, const std::string& key) {
    if (!v.is_string()) throw input_error(path, key, "must be a string");
    return v.get<std::string>();
  };
  if (!j.is_object()) throw input_error(path, "(top level)", "must be an object");
  SavedMetrics out;
  out.report.scenario = j.contains("scenario") ? text(j["scenario"], "scenario") : "";
  if (!j.contains("metrics") || !j["metrics"].is_object()) throw input_error(path, "metrics", "must be an object");
  for (const auto& [name, value] : j["metrics"].items()) out.report.set(name, number(value, "metrics." + name));
  if (j.contains("criteria")) {
    if (!j["criteria"].is_array()) throw input_error(path, "criteria", "must be a list");
    for (std::size_t i = 0; i < j["criteria"].size(); ++i) {
      const auto& c = j["criteria"][i];
      const std::string key = "criteria[" + std::to_string(i) + "]";
      if (!c.is_object() || !c.contains("metric") || !c.contains("op") || !c.contains("threshold"))
        throw input_error(path, key, "needs metric, op and threshold");
      out.report.criteria.push_back({text(c["metric"], key + ".metric"), text(c["op"], key + ".op"), number(c["threshold"], key + ".threshold")});
    }
  }
  if (j.contains("images")) {
    if (!j["images"].is_array()) throw input_error(path, "images", "must be a list");
    for (std::size_t i = 0; i < j["images"].size(); ++i) out.images.push_back(text(j["images"][i], "images[" + std::to_string(i) + "]"));
  }
  evaluate_criteria(out.report, path);
  return out;
}

}  // namespace aimbot::eval
