#include "scripted_harness.hpp"

#include <algorithm>

namespace aimbot::tools {

hal::Twist2 follow_waypoint(const hal::Pose2& pose, const Eigen::Vector2d& goal, double speed_mps, double yaw_rate_radps) {
  const Eigen::Vector2d to = goal - Eigen::Vector2d(pose.x_m, pose.y_m);
  const double heading_error = std::remainder(std::atan2(to.y(), to.x()) - pose.yaw_rad, 2.0 * M_PI);
  hal::Twist2 t;
  t.angular_radps = std::clamp(2.0 * heading_error, -yaw_rate_radps, yaw_rate_radps);
  if (std::abs(heading_error) < 0.5) t.linear_mps = std::min(speed_mps, 0.8 * to.norm() + 0.05) * std::cos(heading_error);
  return t;
}

ScriptedHarness::ScriptedHarness(const ScriptedDrive& drive, const CameraCapture& capture, std::vector<ScanStop> stops,
                                 double settle_s, sim::Simulator& sim)
    : drive_(drive), capture_(capture), stops_(std::move(stops)), settle_s_(settle_s), sim_(sim) {
  done_ = drive_.waypoints_m.empty() && stops_.empty();
  const double deg = M_PI / 180.0;
  sim_.pan_tilt().command(capture_.pan_deg * deg, capture_.tilt_deg * deg);
}

void ScriptedHarness::resume_at(std::size_t waypoint) {
  if (!drive_.waypoints_m.empty()) waypoint_ = std::min(waypoint, drive_.waypoints_m.size() - 1);
}

void ScriptedHarness::step() {
  const hal::Pose2 pose = sim_.true_pose();
  if (!stops_.empty()) step_stops(pose);
  else step_waypoints(pose);
  // Distance-triggered frames (the paper drives), never while the PTU moves.
  if (capture_.every_m > 0.0 && sim_.true_distance_m() >= next_capture_m_ &&
      (capture_.max_frames == 0 || captured_ < capture_.max_frames) && !sim_.pan_tilt().state().moving) {
    sim_.camera().request_capture();
    next_capture_m_ += capture_.every_m;
    ++captured_;
  }
}

void ScriptedHarness::step_waypoints(const hal::Pose2& pose) {
  if (!done_) {
    const Eigen::Vector2d goal = drive_.waypoints_m[waypoint_];
    if ((goal - Eigen::Vector2d(pose.x_m, pose.y_m)).norm() < drive_.reach_radius_m && ++waypoint_ == drive_.waypoints_m.size()) {
      waypoint_ = 0;
      done_ = ++loop_ >= drive_.loops;
    }
  }
  sim_.drive_base().command(done_ ? hal::Twist2{}
                                  : follow_waypoint(pose, drive_.waypoints_m[waypoint_], drive_.speed_mps, drive_.yaw_rate_dps * M_PI / 180.0));
}

void ScriptedHarness::step_stops(const hal::Pose2& pose) {
  hal::Twist2 cmd;
  if (stop_ < stops_.size()) {
    const ScanStop& stop = stops_[stop_];
    const double yaw_rate = drive_.yaw_rate_dps * M_PI / 180.0;
    switch (phase_) {
      case Phase::kDrive:
        if ((stop.position_m - Eigen::Vector2d(pose.x_m, pose.y_m)).norm() < drive_.reach_radius_m) phase_ = stop.yaw_rad ? Phase::kTurn : Phase::kAim;
        else cmd = follow_waypoint(pose, stop.position_m, drive_.speed_mps, yaw_rate);
        break;
      case Phase::kTurn: {
        const double e = std::remainder(*stop.yaw_rad - pose.yaw_rad, 2.0 * M_PI);
        if (std::abs(e) < 0.5 * M_PI / 180.0) phase_ = Phase::kAim;
        else cmd.angular_radps = std::clamp(2.0 * e, -yaw_rate, yaw_rate);
        break;
      }
      case Phase::kAim:
        if (shot_ >= stop.shots_deg.size()) {
          ++stop_;
          shot_ = 0;
          phase_ = Phase::kDrive;
          break;
        }
        sim_.pan_tilt().command(stop.shots_deg[shot_].first * M_PI / 180.0, stop.shots_deg[shot_].second * M_PI / 180.0);
        phase_ = Phase::kSettle;
        settle_until_s_ = sim_.time() + settle_s_;
        break;
      case Phase::kSettle:
        // The base has stopped and the PTU reached its target: no motion blur.
        if (!sim_.pan_tilt().state().moving && sim_.time() >= settle_until_s_) {
          sim_.camera().request_capture();
          ++shot_;
          phase_ = Phase::kAim;
        }
        break;
    }
  }
  done_ = stop_ >= stops_.size();
  sim_.drive_base().command(cmd);
}

}  // namespace aimbot::tools
