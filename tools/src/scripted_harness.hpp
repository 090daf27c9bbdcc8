// Scripted scanning at stops (the tour a scan plan gives): drive to each
// stop, turn in place to its base yaw (when given), then for each shot point
// the pan-tilt unit, wait for it to settle and trigger the camera. Like
// drive_controller.hpp it steers on the pose it is given (the harness's
// ground truth in scenarios).
#pragma once

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "drive_controller.hpp"

namespace aimbot::tools {

struct ScanStop {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  std::optional<double> yaw_rad;
  std::vector<std::pair<double, double>> shots_deg;  // (pan, tilt); none: a waypoint passed through
  double reach_m = 0.0;                               // 0: the scanner's reach radius
};

class StopScanner {
 public:
  struct Step {
    hal::Twist2 command;
    bool trigger = false;        // take a frame now
    std::optional<std::pair<double, double>> ptu_rad;  // command the PTU to (pan, tilt)
  };

  StopScanner(std::vector<ScanStop> stops, double speed_mps, double yaw_rate_radps, double reach_m, double settle_s)
      : stops_(std::move(stops)), speed_(speed_mps), yaw_rate_(yaw_rate_radps), reach_(reach_m), settle_(settle_s) {}

  bool done() const { return stop_ >= stops_.size(); }
  std::size_t shots_taken() const { return shots_taken_; }

  Step update(const hal::Pose2& pose, bool ptu_moving, double time_s) {
    Step s;
    if (done()) return s;
    const ScanStop& stop = stops_[stop_];
    switch (phase_) {
      case Phase::Drive:
        if ((stop.position_m - Eigen::Vector2d(pose.x_m, pose.y_m)).norm() < (stop.reach_m > 0 ? stop.reach_m : reach_)) {
          phase_ = stop.yaw_rad && !stop.shots_deg.empty() ? Phase::Turn : Phase::Aim;
        } else {
          s.command = follow_waypoint(pose, stop.position_m, speed_, yaw_rate_);
        }
        break;
      case Phase::Turn: {
        const double e = std::remainder(*stop.yaw_rad - pose.yaw_rad, 2.0 * M_PI);
        if (std::abs(e) < 0.5 * M_PI / 180.0) phase_ = Phase::Aim;
        else s.command.angular_radps = std::clamp(2.0 * e, -yaw_rate_, yaw_rate_);
        break;
      }
      case Phase::Aim:
        if (shot_ >= stop.shots_deg.size()) {
          ++stop_;
          shot_ = 0;
          phase_ = Phase::Drive;
          break;
        }
        s.ptu_rad = std::make_pair(stop.shots_deg[shot_].first * M_PI / 180.0, stop.shots_deg[shot_].second * M_PI / 180.0);
        phase_ = Phase::Settle;
        settle_until_ = time_s + settle_;
        break;
      case Phase::Settle:
        // The base has stopped and the PTU reached its target: no motion blur.
        if (!ptu_moving && time_s >= settle_until_) {
          s.trigger = true;
          ++shots_taken_;
          ++shot_;
          phase_ = Phase::Aim;
        }
        break;
    }
    return s;
  }

 private:
  enum class Phase { Drive, Turn, Aim, Settle };
  std::vector<ScanStop> stops_;
  double speed_, yaw_rate_, reach_, settle_;
  std::size_t stop_ = 0, shot_ = 0, shots_taken_ = 0;
  Phase phase_ = Phase::Drive;
  double settle_until_ = 0.0;
};

}  // namespace aimbot::tools
