#include "aimbot/io/checked_yaml.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/input_file.hpp"
#include "aimbot/hal/printable.hpp"

namespace aimbot::io {

std::string yaml_number(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char e[8];
      std::snprintf(e, sizeof e, "\\x%02x", c);
      out += e;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

struct CheckedYaml::Node {
  YAML::Node n;
};

namespace {

std::shared_ptr<const CheckedYaml::Node> hold(YAML::Node n) { return std::make_shared<const CheckedYaml::Node>(CheckedYaml::Node{std::move(n)}); }

std::string line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? " (line " + std::to_string(m.line + 1) + ")" : "";
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CheckedYaml CheckedYaml::load_file(const std::string& path) {
  // Configuration and checkpoints are small; a larger file is not one of them.
  constexpr std::uintmax_t kMaxYamlBytes = 64u << 20;
  const std::string text = read_regular_file(path, kMaxYamlBytes, "YAML file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw input_error(path, "line " + std::to_string(e.mark.line + 1), e.msg);
  }
  if (!root.IsMap()) throw input_error(path, "", "top level must be a mapping of keys");
  return CheckedYaml(path, hold(root), "");
}

// Names and paths end up in JSON, which cannot hold invalid UTF-8: found only
// when metrics.json is written, it would lose a whole run's results, so it
// is refused at reading.
std::string CheckedYaml::utf8_text(const std::string& value, const std::string& at) const {
  if (!is_valid_utf8(value)) throw input_error(file_, at, "must be UTF-8 text");
  return value;
}

CheckedYaml::CheckedYaml(std::string file, std::shared_ptr<const Node> node, std::string path)
    : file_(std::move(file)), node_(std::move(node)), path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()), children_(std::make_shared<std::vector<CheckedYaml>>()) {
  // A list or mapping as a key (`[a, b]: 1`) is not a name; yaml-cpp would
  // throw a bad conversion at the first lookup that meets it.
  if (node_->n.IsMap())
    for (const auto& kv : node_->n)
      if (!kv.first.IsScalar()) throw input_error(file_, (path_.empty() ? "key" : path_) + line_of(kv.first), "a key must be a plain name");
}

std::string CheckedYaml::where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool CheckedYaml::has(const std::string& key) const {
  const YAML::Node n = node_->n[key];
  return n.IsDefined() && !n.IsNull();
}

std::shared_ptr<const CheckedYaml::Node> CheckedYaml::get(const std::string& key) const {
  used_->insert(key);
  return hold(node_->n[key]);
}

void CheckedYaml::throw_bad_choice(const std::string& key, const std::string& value, const std::string& names) const {
  throw input_error(file_, where(key) + line_of(node_->n[key]), "'" + value + "' is not one of: " + names);
}

CheckedYaml CheckedYaml::child(const std::string& key) const {
  const YAML::Node found = get(key)->n;
  // A missing key reads as an empty mapping (all defaults). yaml-cpp's
  // "zombie" node for a missing key must not be assigned to, so make a new one.
  const bool missing = !found.IsDefined() || found.IsNull();
  if (!missing && !found.IsMap()) throw input_error(file_, where(key) + line_of(found), "must be a mapping");
  CheckedYaml c(file_, hold(missing ? YAML::Node(YAML::NodeType::Map) : found), where(key));
  children_->push_back(c);
  return c;
}

std::vector<CheckedYaml> CheckedYaml::child_list(const std::string& key) const {
  std::vector<CheckedYaml> out;
  const YAML::Node n = get(key)->n;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) throw input_error(file_, where(key) + line_of(n), "must be a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) throw input_error(file_, where(key) + "[" + std::to_string(i) + "]" + line_of(n[i]), "must be a mapping");
    CheckedYaml c(file_, hold(n[i]), where(key) + "[" + std::to_string(i) + "]");
    children_->push_back(c);
    out.push_back(c);
  }
  return out;
}

std::uint64_t CheckedYaml::count(const std::string& key, std::uint64_t max) const {
  const double v = number(key, 0.0, static_cast<double>(max));
  if (v != std::floor(v)) throw input_error(file_, where(key), "must be a whole number");
  return static_cast<std::uint64_t>(v);
}

double CheckedYaml::number(const std::string& key, double fallback, double min, double max) const {
  if (!has(key)) {
    used_->insert(key);
    return fallback;
  }
  return number(key, min, max);
}

double CheckedYaml::number(const std::string& key, double min, double max) const {
  const YAML::Node n = get(key)->n;
  if (!n.IsDefined() || n.IsNull()) throw input_error(file_, where(key), "missing required number");
  double v = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw input_error(file_, where(key) + line_of(n), "must be a number");
  }
  if (!std::isfinite(v) || v < min || v > max)
    throw input_error(file_, where(key) + line_of(n), "value " + fmt(v) + " out of range [" + fmt(min) + ", " + fmt(max) + "]");
  return v;
}

int CheckedYaml::integer(const std::string& key, int fallback, int min, int max) const {
  const double v = number(key, fallback, min, max);
  if (v != std::floor(v)) throw input_error(file_, where(key), "must be a whole number");
  return static_cast<int>(v);
}

bool CheckedYaml::boolean(const std::string& key, bool fallback) const {
  const YAML::Node n = get(key)->n;
  if (!n.IsDefined() || n.IsNull()) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw input_error(file_, where(key) + line_of(n), "must be true or false");
  }
}

std::string CheckedYaml::string(const std::string& key, const std::string& fallback) const {
  const YAML::Node n = get(key)->n;
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) throw input_error(file_, where(key) + line_of(n), "must be a string");
  return utf8_text(n.as<std::string>(), where(key) + line_of(n));
}

std::string CheckedYaml::string(const std::string& key) const {
  if (!has(key)) throw input_error(file_, where(key), "missing required key");
  return string(key, "");
}

std::vector<std::pair<double, double>> CheckedYaml::points(const std::string& key) const {
  const YAML::Node n = get(key)->n;
  std::vector<std::pair<double, double>> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) throw input_error(file_, where(key) + line_of(n), "must be a list of [x, y]");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    const std::string at = where(key) + "[" + std::to_string(i) + "]" + line_of(p);
    if (!p.IsSequence() || p.size() != 2) throw input_error(file_, at, "must be [x, y]");
    try {
      const double x = p[0].as<double>(), y = p[1].as<double>();
      if (!std::isfinite(x) || !std::isfinite(y)) throw input_error(file_, at, "must be finite");
      out.emplace_back(x, y);
    } catch (const YAML::Exception&) {
      throw input_error(file_, at, "must be two numbers");
    }
  }
  return out;
}

std::vector<std::string> CheckedYaml::strings(const std::string& key) const {
  const YAML::Node n = get(key)->n;
  std::vector<std::string> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) throw input_error(file_, where(key) + line_of(n), "must be a list of strings");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) throw input_error(file_, where(key) + "[" + std::to_string(i) + "]" + line_of(n[i]), "must be a string");
    out.push_back(utf8_text(n[i].as<std::string>(), where(key) + "[" + std::to_string(i) + "]" + line_of(n[i])));
  }
  return out;
}

void CheckedYaml::reject_unknown_keys() const {
  for (const auto& kv : node_->n) {
    const std::string key = kv.first.as<std::string>();
    if (!used_->count(key)) throw input_error(file_, where(key) + line_of(kv.first), "unknown key");
  }
  for (const CheckedYaml& c : *children_) c.reject_unknown_keys();
}

}  // namespace aimbot::io
