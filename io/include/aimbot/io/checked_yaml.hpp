// A YAML mapping reader that knows which keys were read, so unknown keys (a
// typo like `sped_mps`) are reported instead of silently ignored, and every
// error names the file and the full key path. Cartographer's config does the
// same with its "unused parameter" check.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace aimbot::tools {

class CheckedYaml {
 public:
  // Parses a file; throws InputError("FILE: line N: ...") on syntax errors.
  static CheckedYaml load_file(const std::string& path);

  // A mapping node; `path` is its key path for messages ("sensors.lidar").
  CheckedYaml(std::string file, YAML::Node node, std::string path);

  bool has(const std::string& key) const;
  CheckedYaml child(const std::string& key) const;  // must be a mapping
  std::vector<CheckedYaml> child_list(const std::string& key) const;  // list of mappings
  double number(const std::string& key, double fallback, double min, double max) const;
  double number(const std::string& key, double min, double max) const;  // required
  int integer(const std::string& key, int fallback, int min, int max) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string string(const std::string& key) const;  // required
  // A list of [x, y] pairs.
  std::vector<std::pair<double, double>> points(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;  // a list of scalars

  // Throws if any key of this mapping or of a child obtained from it was not read.
  void reject_unknown_keys() const;
  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;

 private:
  YAML::Node get(const std::string& key) const;
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;        // keys read at this level
  std::shared_ptr<std::vector<CheckedYaml>> children_;  // children handed out
};

}  // namespace aimbot::tools
