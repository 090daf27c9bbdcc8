// The robot's checkpoint of a mission (issue 12's --resume): what it needs to
// go on after its program was killed, written by the robot program itself so
// it works on every backend. Taken every kExploreCheckpointPeriod_s while
// exploring, when the tour starts and after every shot or skipped stop, in
// robot_<sequence>.yaml: the pose estimate (map frame),
// how exploration ended, the tour's stops and how far it got, and how much
// of localizer.log (localizer_log.hpp, every localizer input since the
// start) belongs to it. A resumed program replays that much of the log into
// a fresh localizer, which rebuilds its SLAM map and graph exactly; the
// replayed pose must equal the checkpoint's. A mission resumed while
// exploring keeps its explorer's memory (blacklist, goals) and chooses its
// next frontier afresh; one killed in its first survey starts again.
//
// Files are written atomically (a reader sees the old or the new file); the
// two newest sequences are kept, so a judge that records its own state after
// the robot's finds the robot's matching one. Reading checks every key and
// throws InputError naming the file and the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/exploration/explorer.hpp"
#include "aimbot/stack/robot/scan_tour.hpp"

namespace aimbot::stack::robot {

// How exploration ended, as a value (the live explorer's or a restored one).
struct ExplorationRecord {
  exploration::ExplorationStatus status = exploration::ExplorationStatus::kExploring;
  std::string stop_reason;
  std::vector<exploration::FrontierNote> blacklist, left_unexplored;
  std::vector<Eigen::Vector2d> goals_issued;  // map frame, in order
  std::vector<Eigen::Vector2d> failed_at;     // drives that failed once
  hal::Stamp started_s = -1.0, ended_s = -1.0;
};

struct RobotCheckpoint {
  int sequence = 0;          // 1, 2, ... within a run
  hal::Stamp stamp_s = 0.0;  // the robot's clock when taken
  hal::Pose2 T_map_base;
  bool exploring = false;  // taken while exploring (no tour yet)
  ExplorationRecord exploration;
  std::vector<ScanStop> stops;  // the whole tour, map frame
  TourProgress tour;
  std::size_t scans_saved = 0;
  std::uint64_t log_bytes = 0;  // of localizer.log
  int resumes = 0;  // how often this mission has been resumed before
};

inline constexpr double kExploreCheckpointPeriod_s = 10.0;

inline std::string localizer_log_path(const std::string& dir) { return dir + "/localizer.log"; }

// Writes robot_<c.sequence>.yaml into `dir` (created); removes sequence
// c.sequence - 2. Throws InputError when the folder cannot be written.
void write_robot_checkpoint(const std::string& dir, const RobotCheckpoint& c);

// The checkpoint of that sequence (newest when `sequence` < 0); nullopt
// when the folder holds none. Throws InputError "FILE: key: what" on a
// malformed file.
std::optional<RobotCheckpoint> read_robot_checkpoint(const std::string& dir, int sequence);

}  // namespace aimbot::stack::robot
