// A YAML mapping reader that knows which keys were read, so unknown keys (a
// typo like `sped_mps`) are reported instead of silently ignored, and every
// error names the file and the full key path. Cartographer's config does the
// same with its "unused parameter" check.
#pragma once

// The YAML library stays in checked_yaml.cpp: callers see only this class.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace aimbot::io {

// For files this program writes and CheckedYaml reads back: a double that
// round-trips exactly, and any text as a double-quoted scalar.
std::string yaml_number(double v);
std::string yaml_quoted(const std::string& text);

class CheckedYaml {
 public:
  // Parses a file; throws InputError("FILE: line N: ...") on syntax errors.
  static CheckedYaml load_file(const std::string& path);

  bool has(const std::string& key) const;
  CheckedYaml child(const std::string& key) const;  // must be a mapping
  std::vector<CheckedYaml> child_list(const std::string& key) const;  // list of mappings
  double number(const std::string& key, double fallback, double min, double max) const;
  double number(const std::string& key, double min, double max) const;  // required
  int integer(const std::string& key, int fallback, int min, int max) const;
  // A required whole number in [0, max] (counts, byte offsets, steps).
  std::uint64_t count(const std::string& key, std::uint64_t max) const;
  bool boolean(const std::string& key, bool fallback) const;
  // Strings must be valid UTF-8 (InputError naming the key otherwise).
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string string(const std::string& key) const;  // required
  // A list of [x, y] pairs.
  std::vector<std::pair<double, double>> points(const std::string& key) const;
  std::vector<std::string> strings(const std::string& key) const;  // a list of scalars
  // One of the named values (a mode given as a word): InputError listing
  // the names otherwise.
  template <typename E>
  E choice(const std::string& key, E fallback, std::initializer_list<std::pair<const char*, E>> names) const {
    if (!has(key)) {
      string(key, "");
      return fallback;
    }
    const std::string v = string(key);
    std::string all;
    for (const auto& [name, value] : names) {
      if (v == name) return value;
      all += (all.empty() ? "" : ", ") + std::string(name);
    }
    throw_bad_choice(key, v, all);
  }

  // Throws if any key of this mapping or of a child obtained from it was not read.
  void reject_unknown_keys() const;
  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;

 public:
  struct Node;  // holds the yaml-cpp node (opaque outside checked_yaml.cpp)

 private:
  CheckedYaml(std::string file, std::shared_ptr<const Node> node, std::string path);
  std::shared_ptr<const Node> get(const std::string& key) const;
  std::string utf8_text(const std::string& value, const std::string& at) const;
  [[noreturn]] void throw_bad_choice(const std::string& key, const std::string& value, const std::string& names) const;
  std::string file_;
  std::shared_ptr<const Node> node_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;        // keys read at this level
  std::shared_ptr<std::vector<CheckedYaml>> children_;  // children handed out
};

}  // namespace aimbot::io
