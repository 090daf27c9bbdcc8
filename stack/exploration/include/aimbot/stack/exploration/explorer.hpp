// The explorer: which frontier to drive to next, on the robot's own map.
//
// Every retarget_period_s (and when a drive ends) it finds the frontiers on
// the global costmap's static layer, measures the path to each over the
// inflated costmap (known free space only: a frontier is a place the robot
// can stand and look from), and scores each by its nearest reachable point:
// path_m - gain_per_m * min(length_m, gain_cap_m). It keeps pursuing the
// frontier it chose unless another scores switch_margin_m better (no
// oscillation between two similar frontiers), and re-aims within it as the
// frontier recedes.
//
// A target the navigator fails to reach twice (once may be the growing map
// putting a wall where the robot was to stand: it chooses again), one not
// reached within goal_timeout_s, or one reached whose frontier the sensors
// did not clear, is blacklisted with its reason (frontier cells within blacklist_radius_m are
// then ignored): no frontier is chosen for ever, and one unreachable goal
// does not end the exploration.
//
// It stops, and says why, when: no frontier is left on a map refreshed after
// the robot last stopped (kComplete); frontiers remain but none can be
// reached or all are blacklisted (kUnreachable, each listed with its
// reason); or time_budget_s of exploring has passed (kTimeBudget).
// The caller drives: step() returns the goal to hand to the navigator.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::exploration {

struct ExplorationOptions {
  double min_frontier_length_m = 0.25;
  double min_unknown_width_m = 0.4;  // narrower unknown (a wall's inside) is no frontier
  double gain_per_m = 1.0;
  double gain_cap_m = 3.0;
  double approach_m = 0.3;           // a goal may stand this far from its frontier cell
  double retarget_period_s = 2.0;
  double switch_margin_m = 1.5;
  double track_radius_m = 1.0;       // the pursued frontier: the one within this of the target
  double reaim_m = 0.75;             // a new goal within the same frontier when its best point moved this much
  double blacklist_radius_m = 0.6;
  double goal_timeout_s = 120.0;
  double time_budget_s = 1800.0;
};

enum class ExplorationStatus { kExploring, kComplete, kUnreachable, kTimeBudget };
const char* to_string(ExplorationStatus s);

// How the drive to the current target ended (the navigator's outcome).
enum class DriveOutcome { kNone, kActive, kSucceeded, kFailed };

struct ExplorerInput {
  hal::Stamp now = 0.0;
  Eigen::Vector2d robot_m = Eigen::Vector2d::Zero();  // map frame
  const costmap::Costmap* known = nullptr;            // static layer of the global costmap
  const costmap::Costmap* inflated = nullptr;         // same frame
  hal::Stamp map_stamp = -1e9;                        // when `known` was last refreshed
  DriveOutcome drive = DriveOutcome::kNone;
  std::string drive_message;                          // the navigator's failure, when kFailed
};

struct ExplorerStep {
  // A new goal for the navigator: the point to stand at, facing the
  // frontier (the LiDAR's blind sector is behind the robot).
  std::optional<hal::Pose2> go_to;
  bool stop = false;                     // cancel the drive (exploration ended)
};

struct FrontierNote {
  Eigen::Vector2d at_m = Eigen::Vector2d::Zero();
  std::string reason;
};

// What an explorer remembers across targets (a resumed mission restores it):
// when it began (its time budget), the blacklist, the goals it gave, and
// where a drive failed once.
struct ExplorerMemory {
  hal::Stamp started_s = -1.0;
  std::vector<FrontierNote> blacklist;
  std::vector<Eigen::Vector2d> issued, failed_at;
};

class Explorer {
 public:
  explicit Explorer(const ExplorationOptions& options);
  ExplorerStep step(const ExplorerInput& in);
  ExplorerMemory memory() const { return {started_s_, blacklist_, issued_, failed_at_}; }
  // Before the first step: goes on from `m` (it chooses a target afresh).
  void restore(const ExplorerMemory& m) {
    started_s_ = m.started_s;
    blacklist_ = m.blacklist;
    issued_ = m.issued;
    failed_at_ = m.failed_at;
  }

  ExplorationStatus status() const { return status_; }
  const std::string& stop_reason() const { return stop_reason_; }
  const std::vector<FrontierNote>& blacklist() const { return blacklist_; }
  // When kUnreachable: the frontiers left, each with why it was not taken.
  const std::vector<FrontierNote>& left_unexplored() const { return left_; }
  const std::vector<Eigen::Vector2d>& goals_issued() const { return issued_; }
  int frontiers_last_seen() const { return frontiers_seen_; }

 private:
  struct Candidate {
    hal::Pose2 goal;
    double score = 0.0;
    bool tracked = false;  // the frontier currently pursued
  };
  void evaluate(const ExplorerInput& in, ExplorerStep& out);
  void finish(ExplorationStatus s, std::string reason, ExplorerStep& out);
  void blacklist_target(std::string reason, hal::Stamp now);
  bool blacklisted(const Eigen::Vector2d& p) const;

  ExplorationOptions options_;
  ExplorationStatus status_ = ExplorationStatus::kExploring;
  std::string stop_reason_;
  std::optional<Eigen::Vector2d> target_;
  hal::Stamp started_s_ = -1.0, target_since_s_ = 0.0, last_eval_s_ = -1e9;
  hal::Stamp drive_ended_s_ = -std::numeric_limits<double>::infinity();
  std::optional<Eigen::Vector2d> reached_;  // checked for clearing on the next fresh map
  std::vector<FrontierNote> blacklist_, left_;
  std::vector<Eigen::Vector2d> issued_, failed_at_;
  int frontiers_seen_ = 0;
};

}  // namespace aimbot::stack::exploration
