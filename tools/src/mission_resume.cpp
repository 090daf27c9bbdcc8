#include "mission_resume.hpp"

#include <filesystem>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/scan_folder.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;

// Scans newer than the checkpoint: the judge has no true pose for them and
// the robot takes those shots again.
int set_aside_later_scans(const std::string& out_dir, double checkpoint_stamp_s) {
  const fs::path scans = fs::path(out_dir) / "scans", aside = fs::path(out_dir) / "scans_after_checkpoint";
  std::error_code ec;
  if (!fs::is_directory(scans, ec)) return 0;
  int moved = 0;
  for (const auto& entry : fs::directory_iterator(scans, ec)) {
    const std::string name = entry.path().filename().string();
    double stamp = 0.0;
    try {
      stamp = io::parse_scan_file_name(name);
    } catch (const InputError&) {
      continue;  // not a scan (a temporary file of an interrupted write stays too)
    }
    if (stamp <= kScenarioEpochUnixS + checkpoint_stamp_s + 1e-6) continue;
    fs::create_directories(aside, ec);
    fs::rename(entry.path(), aside / name, ec);
    if (ec) throw InputError(entry.path().string() + ": cannot be moved aside: " + ec.message());
    ++moved;
  }
  return moved;
}

}  // namespace

std::optional<Resume> load_resume(const Scenario& sc, std::uint64_t seed, const std::string& out_dir) {
  const std::string dir = checkpoint_dir(out_dir);
  std::optional<JudgeCheckpoint> judge = read_judge_checkpoint(dir);
  if (!judge) return std::nullopt;
  const std::string state = dir + "/judge_" + std::to_string(judge->sequence);
  if (judge->scenario != sc.name || judge->world_path != sc.world_path || judge->seed != seed)
    throw InputError(dir + ": the checkpoint is of scenario '" + judge->scenario + "' in " + judge->world_path + " with seed " +
                     std::to_string(judge->seed) + ", not of this run");
  Resume r;
  std::optional<stack::robot::RobotCheckpoint> robot = stack::robot::read_robot_checkpoint(dir, judge->sequence);
  if (!robot) throw InputError(dir + ": the robot's checkpoint " + std::to_string(judge->sequence) + " the judge's names is missing");
  r.robot = std::move(*robot);
  r.judge = std::move(*judge);
  const int moved = set_aside_later_scans(out_dir, r.robot.stamp_s);
  if (moved > 0)
    std::fprintf(stderr, "%s: %d scan(s) saved after the checkpoint moved to scans_after_checkpoint (their shots are taken again)\n",
                 out_dir.c_str(), moved);
  return r;
}

JudgeCheckpoint judge_state(const Scenario& sc, std::uint64_t seed, const sim::Simulator& sim, const stack::robot::RobotProgram& program,
                            const Observer& obs, const MissionTimeline& timeline, const ScanScoring* scoring,
                            const JudgeCheckpoint* resumed, double wall_s) {
  JudgeCheckpoint c;
  c.sequence = program.checkpoint_sequence();
  c.scenario = sc.name;
  c.world_path = sc.world_path;
  c.seed = seed;
  c.true_pose = sim.true_pose();
  c.sim = sim.resume_state();
  c.wall_s = wall_s + (resumed ? resumed->wall_s : 0.0);
  c.observer = obs.record();
  c.coverage = timeline.coverage();
  if (scoring) {
    c.scan_truth = scoring->scan_truth();
    c.surface_seen = scoring->surface_seen();
  }
  return c;
}

}  // namespace aimbot::tools
