#include "aimbot/stack/robot/scan_tour.hpp"

#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::robot {

std::vector<ScanStop> stops_from_plan(const planning::ScanPlan& plan) {
  std::vector<ScanStop> stops;
  for (const planning::PlannedGoal& g : plan.goals) {
    ScanStop s;
    s.position_m = g.position_m;
    for (const planning::Shot& shot : g.shots) s.shots.push_back({shot.base_yaw_rad, shot.pan_rad, shot.tilt_rad});
    if (!s.shots.empty()) stops.push_back(std::move(s));
  }
  return stops;
}

ScanTour::ScanTour(std::vector<ScanStop> stops, double settle_s) : stops_(std::move(stops)), settle_s_(settle_s) {
  stats_.stops = static_cast<int>(stops_.size());
}

ScanTour::ScanTour(std::vector<ScanStop> stops, double settle_s, const TourProgress& from) : ScanTour(std::move(stops), settle_s) {
  const bool past = from.stop > stops_.size() || (from.stop < stops_.size() && from.shot >= stops_[from.stop].shots.size()) ||
                    (from.stop == stops_.size() && from.shot != 0);
  if (past) throw InputError("scan tour: resumed at stop " + std::to_string(from.stop) + " shot " + std::to_string(from.shot) +
                             ", past the tour's " + std::to_string(stops_.size()) + " stops");
  stop_ = from.stop;
  shot_ = from.shot;
  stats_ = from.stats;
  stats_.stops = static_cast<int>(stops_.size());
}

bool ScanTour::move_if_occupied(RobotActions& robot) {
  if (moves_ >= kMaxStopMoves) return false;
  const std::optional<Eigen::Vector2d> here = robot.standable_near(at_m_, 0.0);
  if (here && (*here - at_m_).norm() < 1e-9) return false;  // free where it is
  // From the planned place again: the map may have grown since the last move.
  const std::optional<Eigen::Vector2d> near = robot.standable_near(stops_[stop_].position_m, kMaxStopShift_m);
  if (!near || (*near - at_m_).norm() < 1e-9) return false;
  at_m_ = *near;
  if (moves_++ == 0) ++stats_.stops_moved;
  return true;
}

void ScanTour::next_stop() {
  ++stop_;
  shot_ = 0;
  phase_ = Phase::kStart;
}

void ScanTour::step(RobotActions& robot) {
  using navigation::NavStatus;
  if (done()) return;
  const ScanStop& stop = stops_[stop_];
  const ScanShot& shot = stop.shots[shot_];
  switch (phase_) {
    case Phase::kStart: {
      at_m_ = stop.position_m;
      moves_ = 0;
      move_if_occupied(robot);
      robot.navigate_to({{at_m_.x(), at_m_.y(), shot.base_yaw_rad}, true});
      phase_ = Phase::kDrive;
      break;
    }
    case Phase::kDrive:
    case Phase::kTurn: {
      const NavStatus s = robot.navigation_status();
      if (s == NavStatus::kActive) {
        // The place turned out occupied on the way (the depth camera saw a
        // desk top): go beside it now, rather than creep towards it.
        if (phase_ == Phase::kDrive && move_if_occupied(robot)) robot.navigate_to({{at_m_.x(), at_m_.y(), shot.base_yaw_rad}, true});
        break;
      }
      if (s == NavStatus::kSucceeded) {
        // (A tour resumed in the middle of a stop reached it before.)
        if (phase_ == Phase::kDrive && shot_ == 0) ++stats_.stops_reached;
        robot.point_camera(shot.pan_rad, shot.tilt_rad);
        settle_from_s_ = robot.now();
        phase_ = Phase::kAim;
      } else if (phase_ == Phase::kDrive && s == NavStatus::kFailed && robot.navigation_failure() == navigation::NavFailure::kGoalOccupied &&
                 move_if_occupied(robot)) {
        // The map showed the place occupied only on the way (the depth
        // camera saw the desk top): stand beside it.
        robot.navigate_to({{at_m_.x(), at_m_.y(), shot.base_yaw_rad}, true});
      } else if (phase_ == Phase::kDrive) {
        ++stats_.stops_skipped;
        stats_.skipped.push_back("stop " + std::to_string(stop_) + ": " + robot.navigation_message());
        next_stop();
      } else {
        // Could not turn to this shot's heading: take the others.
        if (++shot_ >= stop.shots.size()) next_stop();
        else phase_ = Phase::kAim;
      }
      break;
    }
    case Phase::kAim:
      robot.point_camera(shot.pan_rad, shot.tilt_rad);
      settle_from_s_ = robot.now();
      phase_ = Phase::kSettle;
      break;
    case Phase::kSettle:
      // No motion blur: the PTU at its angles and the base standing still.
      if (robot.camera_still() && robot.now() - settle_from_s_ >= settle_s_) {
        robot.capture_scan();
        capture_from_s_ = robot.now();
        capture_attempt_ = 1;
        phase_ = Phase::kCapture;
      }
      break;
    case Phase::kCapture:
      if (robot.capture_pending()) {
        if (robot.now() - capture_from_s_ < kCaptureTimeout_s) break;
        if (capture_attempt_ < kCaptureAttempts) {
          ++capture_attempt_;
          ++stats_.shots_retried;
          robot.capture_scan();
          capture_from_s_ = robot.now();
          break;
        }
        ++stats_.shots_failed;
      } else {
        ++stats_.shots_taken;
      }
      if (++shot_ >= stop.shots.size()) {
        next_stop();
        break;
      }
      {
        const ScanShot& next = stop.shots[shot_];
        // A new base heading: turn in place (the navigator aligns at the goal).
        if (std::abs(std::remainder(next.base_yaw_rad - shot.base_yaw_rad, 2.0 * M_PI)) > 1e-3) {
          robot.navigate_to({{at_m_.x(), at_m_.y(), next.base_yaw_rad}, true});
          phase_ = Phase::kTurn;
        } else {
          phase_ = Phase::kAim;
        }
      }
      break;
  }
}

}  // namespace aimbot::stack::robot
