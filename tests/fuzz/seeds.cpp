#include "seeds.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace aimbot::fuzz {
namespace {

namespace fs = std::filesystem;

const std::string kSource = AIMBOT_SOURCE_DIR;

// The shipped files each target parses: (folder under the source tree, extension).
const std::map<std::string, std::vector<std::pair<std::string, std::string>>>& shipped() {
  static const std::map<std::string, std::vector<std::pair<std::string, std::string>>> m = {
      {"scenario", {{"scenarios", ".yaml"}, {"scenarios/bench", ".yaml"}}},
      {"sdf", {{"worlds", ".sdf"}}},
      {"urdf", {{"robot", ".urdf"}}},
      {"obj", {{"worlds/meshes", ".obj"}}},
      {"texture", {{"worlds/textures", ".png"}}},
  };
  return m;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<NamedInput> files_in(const std::string& dir, const std::string& extension) {
  std::vector<fs::path> paths;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && (extension.empty() || it->path().extension() == extension)) paths.push_back(it->path());
  std::sort(paths.begin(), paths.end());
  std::vector<NamedInput> out;
  for (const fs::path& p : paths) out.push_back({p.string(), read_bytes(p)});
  return out;
}

std::vector<NamedInput> seed_corpus(const std::string& target) {
  std::vector<NamedInput> out;
  const auto it = shipped().find(target);
  if (it != shipped().end())
    for (const auto& [dir, ext] : it->second)
      for (NamedInput& f : files_in(kSource + "/" + dir, ext)) out.push_back(std::move(f));
  for (NamedInput& f : files_in(kSource + "/tests/fuzz/corpus/" + target)) out.push_back(std::move(f));
  const std::vector<std::string> generated = generated_seeds(target);
  for (std::size_t i = 0; i < generated.size(); ++i) out.push_back({"generated:" + std::to_string(i), generated[i]});
  return out;
}

std::vector<NamedInput> regression_inputs(const std::string& target) {
  return files_in(kSource + "/tests/fuzz/regressions/" + target);
}

}  // namespace aimbot::fuzz
