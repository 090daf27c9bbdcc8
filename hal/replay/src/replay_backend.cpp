#include "aimbot/hal/replay_backend.hpp"

#include <utility>

#include "robot_log_player.hpp"

namespace aimbot::hal {

ReplayBackend::ReplayBackend(io::LaserLog log) : log_(std::move(log)) {}
ReplayBackend::ReplayBackend(io::RobotBag bag) : player_(std::make_unique<RobotLogPlayer>(std::move(bag))) {}
ReplayBackend::ReplayBackend(ReplayBackend&&) noexcept = default;
ReplayBackend& ReplayBackend::operator=(ReplayBackend&&) noexcept = default;
ReplayBackend::~ReplayBackend() = default;

ReplayBackend ReplayBackend::open(const std::string& path) {
  const bool bag = path.size() >= 4 && path.compare(path.size() - 4, 4, ".bag") == 0;
  if (bag && io::is_robot_bag(path)) return ReplayBackend(io::read_robot_bag(path));
  return ReplayBackend(io::read_laser_log(path));
}

std::size_t ReplayBackend::dropped_out_of_order() const { return player_ ? player_->dropped_out_of_order() : dropped_; }

std::size_t ReplayBackend::size() const { return player_ ? player_->size() : log_.records.size(); }

bool ReplayBackend::advance() {
  if (player_) {
    if (!player_->advance()) return false;
    now_ = player_->now();
    return true;
  }
  // The stamp contract: time never goes back (nor is it NaN).
  while (next_ < log_.records.size() && next_ > 0 && !(log_.records[next_].scan.stamp >= now_)) {
    ++dropped_;
    ++next_;
  }
  if (next_ >= log_.records.size()) return false;
  now_ = log_.records[next_].scan.stamp;
  scan_pending_ = true;
  ++next_;
  return true;
}

double ReplayBackend::span_s() const {
  if (player_) return player_->span_s();
  return log_.records.empty() ? 0.0 : log_.records.back().scan.stamp - log_.records.front().scan.stamp;
}

std::optional<LaserScan> ReplayBackend::take_scan() {
  if (player_) return player_->take_scan();
  if (!scan_pending_ || next_ == 0) return std::nullopt;
  scan_pending_ = false;
  return log_.records[next_ - 1].scan;
}

std::optional<Pose2> ReplayBackend::pose() const {
  if (player_) return player_->pose();
  if (next_ == 0) return std::nullopt;
  const io::LaserLogRecord& r = log_.records[next_ - 1];
  return r.has_odom ? std::optional<Pose2>(r.odom) : std::nullopt;
}

RobotInterfaces ReplayBackend::interfaces() {
  if (player_) return player_->interfaces();
  RobotInterfaces i;
  i.clock = this;
  i.laser = this;
  i.odometry = this;
  return i;
}

}  // namespace aimbot::hal
