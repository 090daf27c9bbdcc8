// The mission executive: the whole job in one plain state machine, stepped
// by the robot program at its control rate on the backend's clock.
//   kSurvey   turn in place once so SLAM has a first map;
//   kExplore  frontier exploration on that map until the explorer stops
//             (complete, the rest unreachable, or the time budget);
//   kPlan     plan scans (goals, tour, pan/tilt shots) on the built map;
//   kTour     drive the tour and take the shots;
//   kDone, or kFailed with its reason (a scan plan that cannot be made, the
//   robot lost for longer than lost_timeout_s).
// It sees only the robot program's public face: no ground truth.
#pragma once

#include <optional>
#include <string>

#include "aimbot/hal/types.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/exploration/explorer.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "aimbot/stack/robot/checkpoint.hpp"

namespace aimbot::stack::robot {

class RobotProgram;

struct MissionOptions {
  bool survey_first = true;
  exploration::ExplorationOptions exploration;
  bool scan = true;  // false: explore only
  planning::ScanPlanConfig scan_plan;
  double settle_s = 0.3;
  // Lost (the localizer says so: a kidnapping, a map that no longer fits)
  // for longer than this: the mission stops and fails, saying so. While
  // lost it issues no goal and takes no shot.
  double lost_timeout_s = 120.0;
};

// Keys: survey_first, exploration: {...}, scan, scan_plan: {planner keys}, settle_s, lost_timeout_s.
void read_mission_options(const io::CheckedYaml& y, MissionOptions& o);

enum class MissionPhase { kSurvey, kExplore, kPlan, kTour, kDone, kFailed };
const char* to_string(MissionPhase p);

class Mission {
 public:
  explicit Mission(const MissionOptions& options);
  // A mission resumed from its checkpoint: exploring (its explorer's memory
  // restored), on its tour (the robot program restores the tour itself), or
  // done when the tour was.
  Mission(const MissionOptions& options, const RobotCheckpoint& resumed);
  void step(RobotProgram& robot);

  MissionPhase phase() const { return phase_; }
  bool finished() const { return phase_ == MissionPhase::kDone || phase_ == MissionPhase::kFailed; }
  const std::string& failure() const { return failure_; }
  const exploration::Explorer& explorer() const { return explorer_; }  // the live one
  // How exploration went (so far, while it runs; restored when resumed).
  ExplorationRecord exploration() const;
  const std::optional<planning::ScanPlan>& scan_plan() const { return plan_; }
  // When each phase began (stamps; negative: not yet).
  hal::Stamp explore_started_s() const { return restored_ ? restored_->started_s : explore_started_s_; }
  hal::Stamp explore_ended_s() const { return restored_ ? restored_->ended_s : explore_ended_s_; }

 private:
  void enter(MissionPhase p, hal::Stamp now);
  MissionOptions options_;
  MissionPhase phase_ = MissionPhase::kSurvey;
  bool survey_requested_ = false;
  exploration::Explorer explorer_;
  std::optional<ExplorationRecord> restored_;
  bool drive_issued_ = false;
  std::optional<planning::ScanPlan> plan_;
  std::string failure_;
  hal::Stamp explore_started_s_ = -1.0, explore_ended_s_ = -1.0;
  hal::Stamp lost_since_s_ = -1.0;
  // True when the mission may go on; false while lost (then failed after
  // lost_timeout_s).
  bool check_localized(RobotProgram& robot, hal::Stamp now);
};

}  // namespace aimbot::stack::robot
