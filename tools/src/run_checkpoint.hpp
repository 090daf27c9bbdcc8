// The judge's side of a resumable mission (`aimbot run --resume`): whenever
// the robot program writes its checkpoint (stack/robot/checkpoint.hpp), the
// runner records what the judge knew at that instant, so a killed run goes on
// with the world where it was and is scored as one run: the simulator's time,
// true pose and counts, the observer's logs, the exploration's true path, the
// timeline's coverage samples, each saved scan's true camera pose and which
// surface samples the scans saw.
//
// Layout in CHECKPOINT_DIR: judge_<sequence>/ (state.yaml and TUM files),
// then judge_current.yaml naming that sequence, written last and atomically;
// the two newest sequences are kept. Evaluation code: the robot never reads it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/sim/simulator.hpp"
#include "observer.hpp"

namespace aimbot::tools {

struct JudgeCheckpoint {
  int sequence = 0;  // the robot checkpoint's it matches
  std::string scenario, world_path;
  std::uint64_t seed = 0;
  hal::Pose2 true_pose;
  sim::SimResume sim;
  double wall_s = 0.0;  // wall time of the lives so far
  Observer::Record observer;
  std::vector<std::pair<double, double>> coverage;  // the timeline's samples
  std::vector<Eigen::Isometry3d> scan_truth;        // each saved scan's true camera pose
  std::vector<std::uint8_t> surface_seen;           // ScanScoring's samples seen
};

// Throws InputError when the folder cannot be written.
void write_judge_checkpoint(const std::string& dir, const JudgeCheckpoint& c);
// nullopt when the folder holds none; InputError "FILE: key: what" on a
// malformed one.
std::optional<JudgeCheckpoint> read_judge_checkpoint(const std::string& dir);

}  // namespace aimbot::tools
