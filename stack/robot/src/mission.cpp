#include "aimbot/stack/robot/mission.hpp"

#include "aimbot/stack/exploration/exploration_yaml.hpp"
#include "aimbot/stack/planning/scan_plan_yaml.hpp"
#include "aimbot/stack/robot/robot_program.hpp"

namespace aimbot::stack::robot {

const char* to_string(MissionPhase p) {
  switch (p) {
    case MissionPhase::kSurvey: return "survey";
    case MissionPhase::kExplore: return "explore";
    case MissionPhase::kPlan: return "plan";
    case MissionPhase::kTour: return "tour";
    case MissionPhase::kDone: return "done";
    case MissionPhase::kFailed: return "failed";
  }
  return "?";
}

void read_mission_options(const io::CheckedYaml& y, MissionOptions& o) {
  o.survey_first = y.boolean("survey_first", o.survey_first);
  if (y.has("exploration")) exploration::read_exploration_options(y.child("exploration"), o.exploration);
  o.scan = y.boolean("scan", o.scan);
  if (y.has("scan_plan")) planning::read_plan_config(y.child("scan_plan"), o.scan_plan);
  o.settle_s = y.number("settle_s", o.settle_s, 0.0, 60.0);
  o.lost_timeout_s = y.number("lost_timeout_s", o.lost_timeout_s, 1.0, 1e6);
}

Mission::Mission(const MissionOptions& options) : options_(options), explorer_(options.exploration) {
  if (!options_.survey_first) phase_ = MissionPhase::kExplore;
}

Mission::Mission(const MissionOptions& options, const RobotCheckpoint& resumed) : options_(options), explorer_(options.exploration) {
  const ExplorationRecord& e = resumed.exploration;
  survey_requested_ = true;
  if (resumed.exploring) {
    phase_ = MissionPhase::kExplore;
    explore_started_s_ = e.started_s;
    explorer_.restore({e.started_s, e.blacklist, e.goals_issued, e.failed_at});
  } else {
    phase_ = resumed.tour.stop >= resumed.stops.size() ? MissionPhase::kDone : MissionPhase::kTour;
    restored_ = e;
  }
}

ExplorationRecord Mission::exploration() const {
  if (restored_) return *restored_;
  ExplorationRecord r;
  r.status = explorer_.status();
  r.stop_reason = explorer_.stop_reason();
  r.blacklist = explorer_.blacklist();
  r.left_unexplored = explorer_.left_unexplored();
  r.goals_issued = explorer_.goals_issued();
  r.failed_at = explorer_.memory().failed_at;
  r.started_s = explore_started_s_;
  r.ended_s = explore_ended_s_;
  return r;
}

void Mission::enter(MissionPhase p, hal::Stamp now) {
  phase_ = p;
  if (p == MissionPhase::kExplore) explore_started_s_ = now;
}

void Mission::step(RobotProgram& robot) {
  using navigation::NavStatus;
  const hal::Stamp now = robot.now();
  switch (phase_) {
    case MissionPhase::kSurvey:
      if (!survey_requested_) {
        survey_requested_ = true;
        robot.survey_surroundings();
      } else if (!robot.surveying()) {
        enter(MissionPhase::kExplore, now);
      }
      break;
    case MissionPhase::kExplore: {
      if (explore_started_s_ < 0.0) explore_started_s_ = now;
      if (!check_localized(robot, now)) break;
      if (!robot.global_costmap().has_map()) break;
      exploration::ExplorerInput in;
      in.now = now;
      const hal::Pose2 p = robot.T_map_base();
      in.robot_m = Eigen::Vector2d(p.x_m, p.y_m);
      in.known = &robot.global_costmap().static_layer();
      in.inflated = &robot.global_costmap().inflated();
      in.map_stamp = robot.map_refreshed_s();
      const NavStatus s = robot.navigation_status();
      in.drive = !drive_issued_ ? exploration::DriveOutcome::kNone
                 : s == NavStatus::kActive   ? exploration::DriveOutcome::kActive
                 : s == NavStatus::kSucceeded ? exploration::DriveOutcome::kSucceeded
                                              : exploration::DriveOutcome::kFailed;
      if (in.drive == exploration::DriveOutcome::kFailed) in.drive_message = robot.navigation_message();
      if (in.drive == exploration::DriveOutcome::kSucceeded || in.drive == exploration::DriveOutcome::kFailed) drive_issued_ = false;
      const exploration::ExplorerStep step = explorer_.step(in);
      if (step.go_to) {
        robot.navigate_to({*step.go_to, true});
        drive_issued_ = true;
      }
      if (step.stop) {
        robot.cancel_navigation();
        drive_issued_ = false;
        explore_ended_s_ = now;
        enter(options_.scan ? MissionPhase::kPlan : MissionPhase::kDone, now);
      }
      break;
    }
    case MissionPhase::kPlan:
      plan_ = robot.plan_scan_tour(options_.scan_plan, options_.settle_s);
      if (plan_->status != planning::PlanStatus::kOk) {
        failure_ = std::string("scan plan: ") + planning::to_string(plan_->status) + ": " + plan_->message;
        enter(MissionPhase::kFailed, now);
      } else {
        enter(MissionPhase::kTour, now);
      }
      break;
    case MissionPhase::kTour:
      if (!check_localized(robot, now)) break;
      if (robot.scan_tour_done()) enter(MissionPhase::kDone, now);
      break;
    case MissionPhase::kDone:
    case MissionPhase::kFailed: break;
  }
}

bool Mission::check_localized(RobotProgram& robot, hal::Stamp now) {
  if (robot.localized()) {
    lost_since_s_ = -1.0;
    return true;
  }
  // The navigator has stopped the base (and turns it, which helps SLAM find
  // its place again); the mission waits, issuing nothing.
  if (lost_since_s_ < 0.0) lost_since_s_ = now;
  if (now - lost_since_s_ > options_.lost_timeout_s) {
    robot.cancel_navigation();
    failure_ = "localization lost for " + std::to_string(static_cast<int>(options_.lost_timeout_s)) +
               " s (kidnapped, or the map no longer fits the scans): stopped where it is";
    enter(MissionPhase::kFailed, now);
  }
  return false;
}

}  // namespace aimbot::stack::robot
