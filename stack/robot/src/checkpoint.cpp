#include "aimbot/stack/robot/checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/checked_yaml.hpp"

namespace aimbot::stack::robot {
namespace {

namespace fs = std::filesystem;
using exploration::ExplorationStatus;

std::string file_of(const std::string& dir, int sequence) {
  char name[32];
  std::snprintf(name, sizeof name, "robot_%06d.yaml", sequence);
  return (fs::path(dir) / name).string();
}

const auto num = io::yaml_number;
const auto quoted = io::yaml_quoted;

std::string notes(const std::vector<exploration::FrontierNote>& list) {
  std::string s = "[";
  for (std::size_t i = 0; i < list.size(); ++i)
    s += (i ? ", " : "") + std::string("{x_m: ") + num(list[i].at_m.x()) + ", y_m: " + num(list[i].at_m.y()) +
         ", reason: " + quoted(list[i].reason) + "}";
  return s + "]";
}

std::string points(const std::vector<Eigen::Vector2d>& list) {
  std::string s = "[";
  for (std::size_t i = 0; i < list.size(); ++i) s += (i ? ", [" : "[") + num(list[i].x()) + ", " + num(list[i].y()) + "]";
  return s + "]";
}

std::string yaml_of(const RobotCheckpoint& c) {
  const ExplorationRecord& e = c.exploration;
  std::string s = "# AIMBot robot checkpoint (aimbot run --resume)\n";
  s += "sequence: " + std::to_string(c.sequence) + "\nstamp_s: " + num(c.stamp_s) + "\nresumes: " + std::to_string(c.resumes) +
       "\nscans_saved: " + std::to_string(c.scans_saved) + "\nlog_bytes: " + std::to_string(c.log_bytes) + "\n";
  s += std::string("exploring: ") + (c.exploring ? "true" : "false") + "\n";
  s += "T_map_base: {x_m: " + num(c.T_map_base.x_m) + ", y_m: " + num(c.T_map_base.y_m) + ", yaw_rad: " + num(c.T_map_base.yaw_rad) + "}\n";
  s += "exploration:\n  status: " + std::string(exploration::to_string(e.status)) + "\n  stop_reason: " + quoted(e.stop_reason) +
       "\n  started_s: " + num(e.started_s) + "\n  ended_s: " + num(e.ended_s) + "\n  goals_issued: " + points(e.goals_issued) +
       "\n  failed_at: " + points(e.failed_at) + "\n  blacklist: " + notes(e.blacklist) + "\n  left_unexplored: " + notes(e.left_unexplored) + "\n";
  const ScanTourStats& t = c.tour.stats;
  s += "tour:\n  stop: " + std::to_string(c.tour.stop) + "\n  shot: " + std::to_string(c.tour.shot) +
       "\n  stops_reached: " + std::to_string(t.stops_reached) + "\n  stops_skipped: " + std::to_string(t.stops_skipped) + "\n  stops_moved: " + std::to_string(t.stops_moved) +
       "\n  shots_taken: " + std::to_string(t.shots_taken) + "\n  shots_failed: " + std::to_string(t.shots_failed) +
       "\n  shots_retried: " + std::to_string(t.shots_retried) + "\n  skipped: [";
  for (std::size_t i = 0; i < t.skipped.size(); ++i) s += (i ? ", " : "") + quoted(t.skipped[i]);
  s += "]\n  stops:\n";
  for (const ScanStop& stop : c.stops) {
    s += "    - {x_m: " + num(stop.position_m.x()) + ", y_m: " + num(stop.position_m.y()) + ", shots: [";
    for (std::size_t i = 0; i < stop.shots.size(); ++i)
      s += (i ? ", " : "") + std::string("{base_yaw_rad: ") + num(stop.shots[i].base_yaw_rad) + ", pan_rad: " + num(stop.shots[i].pan_rad) +
           ", tilt_rad: " + num(stop.shots[i].tilt_rad) + "}";
    s += "]}\n";
  }
  return s;
}

std::vector<exploration::FrontierNote> read_notes(const io::CheckedYaml& y, const std::string& key) {
  std::vector<exploration::FrontierNote> out;
  for (const io::CheckedYaml& n : y.child_list(key))
    out.push_back({Eigen::Vector2d(n.number("x_m", -1e6, 1e6), n.number("y_m", -1e6, 1e6)), n.string("reason")});
  return out;
}

constexpr double kBig = 1e9;
constexpr int kMaxCount = std::numeric_limits<int>::max();

int count(const io::CheckedYaml& y, const std::string& key) { return static_cast<int>(y.count(key, kMaxCount)); }

RobotCheckpoint parse(const io::CheckedYaml& y) {
  RobotCheckpoint c;
  c.sequence = count(y, "sequence");
  c.stamp_s = y.number("stamp_s", 0.0, kBig);
  if (c.sequence < 1) throw input_error(y.file(), y.where("sequence"), "must be at least 1");
  c.resumes = count(y, "resumes");
  c.scans_saved = static_cast<std::size_t>(count(y, "scans_saved"));
  c.log_bytes = y.count("log_bytes", std::uint64_t{1} << 50);
  if (!y.has("exploring")) throw input_error(y.file(), "exploring", "missing");
  c.exploring = y.boolean("exploring", false);
  const io::CheckedYaml p = y.child("T_map_base");
  c.T_map_base = {p.number("x_m", -1e6, 1e6), p.number("y_m", -1e6, 1e6), p.number("yaw_rad", -10.0, 10.0)};
  const io::CheckedYaml e = y.child("exploration");
  ExplorationRecord& x = c.exploration;
  x.status = e.choice("status", ExplorationStatus::kExploring,
                      {{"exploring", ExplorationStatus::kExploring}, {"complete", ExplorationStatus::kComplete},
                       {"unreachable", ExplorationStatus::kUnreachable}, {"time_budget", ExplorationStatus::kTimeBudget}});
  x.stop_reason = e.string("stop_reason", "");
  x.started_s = e.number("started_s", -1.0, kBig);
  x.ended_s = e.number("ended_s", -1.0, kBig);
  for (const auto& [gx, gy] : e.points("goals_issued")) x.goals_issued.emplace_back(gx, gy);
  for (const auto& [gx, gy] : e.points("failed_at")) x.failed_at.emplace_back(gx, gy);
  x.blacklist = read_notes(e, "blacklist");
  x.left_unexplored = read_notes(e, "left_unexplored");
  const io::CheckedYaml t = y.child("tour");
  c.tour.stop = static_cast<std::size_t>(count(t, "stop"));
  c.tour.shot = static_cast<std::size_t>(count(t, "shot"));
  c.tour.stats.stops_reached = count(t, "stops_reached");
  c.tour.stats.stops_skipped = count(t, "stops_skipped");
  c.tour.stats.stops_moved = count(t, "stops_moved");
  c.tour.stats.shots_taken = count(t, "shots_taken");
  c.tour.stats.shots_failed = count(t, "shots_failed");
  c.tour.stats.shots_retried = count(t, "shots_retried");
  c.tour.stats.skipped = t.strings("skipped");
  for (const io::CheckedYaml& s : t.child_list("stops")) {
    ScanStop stop;
    stop.position_m = Eigen::Vector2d(s.number("x_m", -1e6, 1e6), s.number("y_m", -1e6, 1e6));
    for (const io::CheckedYaml& shot : s.child_list("shots"))
      stop.shots.push_back({shot.number("base_yaw_rad", -10.0, 10.0), shot.number("pan_rad", -10.0, 10.0), shot.number("tilt_rad", -10.0, 10.0)});
    if (stop.shots.empty()) throw input_error(s.file(), s.where("shots"), "a stop without shots");
    c.stops.push_back(std::move(stop));
  }
  c.tour.stats.stops = static_cast<int>(c.stops.size());
  y.reject_unknown_keys();
  return c;
}

}  // namespace

void write_robot_checkpoint(const std::string& dir, const RobotCheckpoint& c) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the checkpoint folder: " + ec.message());
  io::write_file_atomic(file_of(dir, c.sequence), yaml_of(c));
  if (c.sequence > 2) fs::remove(file_of(dir, c.sequence - 2), ec);
}

std::optional<RobotCheckpoint> read_robot_checkpoint(const std::string& dir, int sequence) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  std::string path;
  if (sequence >= 0) {
    path = file_of(dir, sequence);
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
  } else {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.size() == 17 && name.rfind("robot_", 0) == 0 && name.substr(12) == ".yaml" && entry.is_regular_file(ec) &&
          (path.empty() || entry.path().string() > path))
        path = entry.path().string();
    }
    if (path.empty()) return std::nullopt;
  }
  RobotCheckpoint c = parse(io::CheckedYaml::load_file(path));
  if (!c.exploring && c.stops.empty()) throw input_error(path, "tour.stops", "a tour checkpoint without stops");
  if (c.tour.stop > c.stops.size() || (c.tour.stop < c.stops.size() && c.tour.shot >= c.stops[c.tour.stop].shots.size()))
    throw InputError(path + ": tour: stop " + std::to_string(c.tour.stop) + " shot " + std::to_string(c.tour.shot) + " lies past the tour");
  return c;
}

}  // namespace aimbot::stack::robot
