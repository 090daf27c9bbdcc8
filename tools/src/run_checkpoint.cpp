#include "run_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/io/tum.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;
using io::yaml_number;
using io::yaml_quoted;

std::string folder_of(const std::string& dir, int sequence) {
  char name[32];
  std::snprintf(name, sizeof name, "judge_%06d", sequence);
  return (fs::path(dir) / name).string();
}

std::vector<hal::StampedPose> indexed(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<hal::StampedPose> out;
  for (std::size_t i = 0; i < poses.size(); ++i) out.push_back({static_cast<double>(i), poses[i]});
  return out;
}

std::string state_yaml(const JudgeCheckpoint& c) {
  const auto n = yaml_number;
  const sim::SimResume& s = c.sim;
  std::string y = "# AIMBot judge checkpoint (evaluation only)\n";
  y += "sequence: " + std::to_string(c.sequence) + "\nscenario: " + yaml_quoted(c.scenario) + "\nworld_path: " + yaml_quoted(c.world_path) +
       "\nseed: " + yaml_quoted(std::to_string(c.seed)) + "\nwall_s: " + n(c.wall_s) + "\n";
  y += "true_pose: {x_m: " + n(c.true_pose.x_m) + ", y_m: " + n(c.true_pose.y_m) + ", yaw_rad: " + n(c.true_pose.yaw_rad) + "}\n";
  y += "sim: {step_index: " + std::to_string(s.step_index) + ", distance_m: " + n(s.distance_m) + ", collisions: " + std::to_string(s.collisions) +
       ", overhang_collisions: " + std::to_string(s.overhang_collisions) + ", contact_time_s: " + n(s.contact_time_s) +
       ", scans_taken: " + std::to_string(s.scans_taken) + ", frames_taken: " + std::to_string(s.frames_taken) + ", pan_rad: " + n(s.pan_rad) +
       ", tilt_rad: " + n(s.tilt_rad) + "}\n";
  y += "exploration_path_m: " + n(c.observer.exploration_path_m) + "\ncontacts: [";
  for (std::size_t i = 0; i < c.observer.contacts.size(); ++i) {
    const Observer::Contact& k = c.observer.contacts[i];
    y += (i ? ", " : "") + std::string("{time_s: ") + n(k.time_s) + ", x_m: " + n(k.pose.x_m) + ", y_m: " + n(k.pose.y_m) +
         ", yaw_rad: " + n(k.pose.yaw_rad) + ", table_top: " + (k.table_top ? "true" : "false") + "}";
  }
  y += "]\ncoverage: [";
  for (std::size_t i = 0; i < c.coverage.size(); ++i) y += (i ? ", [" : "[") + n(c.coverage[i].first) + ", " + n(c.coverage[i].second) + "]";
  y += "]\n";
  return y;
}

constexpr double kBig = 1e15;

double whole(const io::CheckedYaml& y, const std::string& key) { return static_cast<double>(y.count(key, std::uint64_t{1} << 50)); }

void parse_state(const io::CheckedYaml& y, JudgeCheckpoint& c) {
  c.sequence = static_cast<int>(std::min(whole(y, "sequence"), 1e9));
  c.scenario = y.string("scenario");
  c.world_path = y.string("world_path");
  const std::string seed = y.string("seed");
  if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos || seed.size() > 20)
    throw input_error(y.file(), y.where("seed"), "must be a whole number");
  c.seed = std::stoull(seed);
  c.wall_s = y.number("wall_s", 0.0, kBig);
  const io::CheckedYaml p = y.child("true_pose");
  c.true_pose = {p.number("x_m", -1e6, 1e6), p.number("y_m", -1e6, 1e6), p.number("yaw_rad", -10.0, 10.0)};
  const io::CheckedYaml s = y.child("sim");
  c.sim.step_index = static_cast<std::int64_t>(whole(s, "step_index"));
  c.sim.distance_m = s.number("distance_m", 0.0, kBig);
  c.sim.collisions = static_cast<int>(std::min(whole(s, "collisions"), 1e9));
  c.sim.overhang_collisions = static_cast<int>(std::min(whole(s, "overhang_collisions"), 1e9));
  c.sim.contact_time_s = s.number("contact_time_s", 0.0, kBig);
  c.sim.scans_taken = static_cast<std::size_t>(whole(s, "scans_taken"));
  c.sim.frames_taken = static_cast<std::size_t>(whole(s, "frames_taken"));
  c.sim.pan_rad = s.number("pan_rad", -10.0, 10.0);
  c.sim.tilt_rad = s.number("tilt_rad", -10.0, 10.0);
  c.observer.exploration_path_m = y.number("exploration_path_m", -1.0, kBig);
  for (const io::CheckedYaml& k : y.child_list("contacts"))
    c.observer.contacts.push_back({k.number("time_s", 0.0, kBig), {k.number("x_m", -1e6, 1e6), k.number("y_m", -1e6, 1e6), k.number("yaw_rad", -10.0, 10.0)},
                                   k.boolean("table_top", false)});
  c.coverage = y.points("coverage");
  y.reject_unknown_keys();
}

std::vector<std::uint8_t> read_bytes(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": missing (an incomplete checkpoint)");
  if (fs::file_size(path, ec) > max_bytes) throw InputError(path + ": larger than any world's surface sampling");
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw InputError(path + ": cannot be read");
  return out;
}

}  // namespace

void write_judge_checkpoint(const std::string& dir, const JudgeCheckpoint& c) {
  const std::string f = folder_of(dir, c.sequence);
  std::error_code ec;
  fs::create_directories(f, ec);
  if (ec) throw InputError(f + ": cannot create the checkpoint folder: " + ec.message());
  const auto at = [&](const char* name) { return (fs::path(f) / name).string(); };
  io::write_tum(at("truth.tum"), c.observer.truth);
  io::write_tum(at("wheel.tum"), c.observer.wheel);
  io::write_tum(at("estimate.tum"), c.observer.estimate);
  io::write_tum(at("camera_truth.tum"), c.observer.camera_truth);
  io::write_tum(at("scan_truth.tum"), indexed(c.scan_truth));
  io::write_file_atomic(at("surface_seen.bin"), std::string(c.surface_seen.begin(), c.surface_seen.end()));
  io::write_file_atomic(at("state.yaml"), state_yaml(c));
  // Only now does this sequence count.
  io::write_file_atomic((fs::path(dir) / "judge_current.yaml").string(), "sequence: " + std::to_string(c.sequence) + "\n");
  if (c.sequence > 2) fs::remove_all(folder_of(dir, c.sequence - 2), ec);
}

std::optional<JudgeCheckpoint> read_judge_checkpoint(const std::string& dir) {
  const std::string current = (fs::path(dir) / "judge_current.yaml").string();
  std::error_code ec;
  if (!fs::is_regular_file(current, ec)) return std::nullopt;
  const io::CheckedYaml top = io::CheckedYaml::load_file(current);
  const int sequence = top.integer("sequence", 0, 1, std::numeric_limits<int>::max());
  if (sequence < 1) throw input_error(current, "sequence", "missing");
  top.reject_unknown_keys();
  const std::string f = folder_of(dir, sequence);
  const auto at = [&](const char* name) { return (fs::path(f) / name).string(); };
  JudgeCheckpoint c;
  parse_state(io::CheckedYaml::load_file(at("state.yaml")), c);
  if (c.sequence != sequence) throw input_error(at("state.yaml"), "sequence", "is not the " + std::to_string(sequence) + " " + current + " names");
  c.observer.truth = io::read_tum(at("truth.tum"));
  c.observer.wheel = io::read_tum(at("wheel.tum"));
  c.observer.estimate = io::read_tum(at("estimate.tum"));
  c.observer.camera_truth = io::read_tum(at("camera_truth.tum"));
  for (const hal::StampedPose& p : io::read_tum(at("scan_truth.tum"))) c.scan_truth.push_back(p.T);
  c.surface_seen = read_bytes(at("surface_seen.bin"), std::size_t{1} << 30);
  if (c.observer.truth.empty() || c.observer.truth.size() != c.observer.estimate.size() || c.observer.truth.size() != c.observer.wheel.size())
    throw InputError(at("truth.tum") + ": the judge's logs are empty or of different lengths");
  return c;
}

}  // namespace aimbot::tools
