// `aimbot run --resume` (issue 12): a mission killed (SIGKILL, no warning)
// while exploring and again on its tour goes on from its checkpoint and ends
// as one run: every shot taken once, every scan judged, the figures of an
// unbroken run. And the judge's checkpoint round-trips and refuses another
// run's.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/robot/checkpoint.hpp"
#include "cli_util.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "run_checkpoint.hpp"
#include "scan_session.hpp"
#include "test_util.hpp"

extern char** environ;

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;

pid_t spawn_run(const std::string& out, bool resume) {
  std::vector<std::string> args = {AIMBOT_EXE, "run", std::string(AIMBOT_SOURCE_DIR) + "/scenarios/mission_seed_lab.yaml", "--out", out, "--quiet"};
  if (resume) args.push_back("--resume");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, (out + ".stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (out + ".stderr").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// The judge's newest checkpoint sequence and whether the robot's of that
// sequence was taken while exploring (-1: none yet).
std::pair<int, bool> newest_checkpoint(const std::string& out) {
  try {
    const auto judge = read_judge_checkpoint(out + "/checkpoint");
    if (!judge) return {-1, false};
    const auto robot = stack::robot::read_robot_checkpoint(out + "/checkpoint", judge->sequence);
    return {judge->sequence, robot && robot->exploring};
  } catch (const InputError&) {
    return {-1, false};  // being replaced just now
  }
}

// Kills the run (SIGKILL) as soon as `ready` holds of its newest checkpoint;
// false when it ended first.
template <typename Ready>
bool kill_when(pid_t pid, const std::string& out, Ready ready) {
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    const auto [sequence, exploring] = newest_checkpoint(out);
    if (sequence > 0 && ready(sequence, exploring)) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

TEST(Resume, AMissionKilledWhileExploringAndOnItsTourEndsAsOneRun) {
  const std::string out = test::temp_dir("run") + "/mission";
  // Killed while exploring (after its second checkpoint there) ...
  ASSERT_TRUE(kill_when(spawn_run(out, false), out, [](int seq, bool exploring) { return exploring && seq >= 2; }));
  const int first = newest_checkpoint(out).first;
  // ... and again well into its tour.
  ASSERT_TRUE(kill_when(spawn_run(out, true), out, [&](int seq, bool exploring) { return !exploring && seq >= first + 40; }));
  EXPECT_FALSE(newest_checkpoint(out).second);
  // A scan saved after the checkpoint (killed before the shot was counted):
  // set aside, not lost, and its shot taken again.
  const auto robot = stack::robot::read_robot_checkpoint(out + "/checkpoint", newest_checkpoint(out).first);
  ASSERT_TRUE(robot);
  const fs::path any_scan = fs::directory_iterator(out + "/scans")->path();
  const std::string later = io::scan_file_name(kScenarioEpochUnixS + robot->stamp_s + 0.01);
  fs::copy_file(any_scan, fs::path(out) / "scans" / later);
  int status = 0;
  const pid_t last = spawn_run(out, true);
  ASSERT_EQ(waitpid(last, &status, 0), last);
  ASSERT_TRUE(WIFEXITED(status)) << test::slurp(out + ".stderr");
  EXPECT_LE(WEXITSTATUS(status), 1) << test::slurp(out + ".stderr");

  const nlohmann::json m = nlohmann::json::parse(std::ifstream(out + "/metrics.json"))["metrics"];
  EXPECT_EQ(m["mission_resumes"].get<double>(), 2);
  EXPECT_EQ(m["mission_completed"].get<double>(), 1);
  EXPECT_EQ(m["collisions"].get<double>(), 0);
  // Every shot taken once: one scan per shot, each with its true pose.
  std::size_t scans = 0;
  for (const auto& e : fs::directory_iterator(out + "/scans")) scans += e.path().extension() == ".pcd";
  EXPECT_EQ(m["recon_scans"].get<double>(), static_cast<double>(scans));
  EXPECT_EQ(m["tour_shots"].get<double>(), static_cast<double>(scans));
  EXPECT_GE(scans, 100u);
  EXPECT_TRUE(fs::exists(fs::path(out) / "scans_after_checkpoint" / later));
  // The figures of an unbroken run (its criteria, mission_seed_lab.yaml);
  // only the exploration's path may grow, as the explorer chose its next
  // frontier afresh.
  EXPECT_GE(m["explored_fraction"].get<double>(), 0.99);
  EXPECT_GE(m["map_iou"].get<double>(), 0.95);
  EXPECT_LE(m["ate_rmse_m"].get<double>(), 0.03);
  EXPECT_LE(m["recon_accuracy_rms_m"].get<double>(), 0.01);
  EXPECT_GE(m["recon_completeness"].get<double>(), 0.90);
}

TEST(Resume, TheJudgesCheckpointRoundTripsAndANonMissionRefusesToResume) {
  const std::string dir = test::temp_dir("judge");
  JudgeCheckpoint c;
  c.sequence = 3;
  c.scenario = "a \"quoted\" name";
  c.world_path = "worlds/x.sdf";
  c.seed = 18446744073709551615ull;
  c.true_pose = {1.25, -2.0, 0.5};
  c.sim.step_index = 123456;
  c.sim.collisions = 2;
  c.observer.truth = c.observer.wheel = c.observer.estimate = {{0.0, Eigen::Isometry3d::Identity()}, {0.1, Eigen::Isometry3d::Identity()}};
  c.observer.contacts = {{1.5, {1, 2, 3}, true}};
  c.coverage = {{0.0, 0.1}, {10.0, 0.5}};
  c.scan_truth = {Eigen::Isometry3d::Identity()};
  c.surface_seen = {0, 1, 1, 0};
  write_judge_checkpoint(dir, c);
  const auto back = read_judge_checkpoint(dir);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->scenario, c.scenario);
  EXPECT_EQ(back->seed, c.seed);
  EXPECT_EQ(back->sim.step_index, 123456);
  EXPECT_EQ(back->sim.collisions, 2);
  EXPECT_EQ(back->observer.truth.size(), 2u);
  EXPECT_TRUE(back->observer.contacts.at(0).table_top);
  EXPECT_EQ(back->coverage, c.coverage);
  EXPECT_EQ(back->surface_seen, c.surface_seen);
  // A truncated state file is refused with its name.
  const std::string state = dir + "/judge_000003/state.yaml";
  fs::resize_file(state, fs::file_size(state) / 2);
  EXPECT_THROW(read_judge_checkpoint(dir), InputError);

  const std::string run = test::temp_dir("cli");
  const test::CliRun r = test::run_cli("run " + std::string(AIMBOT_SOURCE_DIR) + "/scenarios/seed_lab_circle.yaml --out " + run + "/o --resume", run);
  test::expect_one_line_error(r, {"seed_lab_circle.yaml", "--resume"});
}

}  // namespace
}  // namespace aimbot::tools
