#include "aimbot/hal/replay_backend.hpp"

#include <utility>

namespace aimbot::hal {

ReplayBackend::ReplayBackend(io::LaserLog log) : log_(std::move(log)) {}

ReplayBackend ReplayBackend::open(const std::string& path) { return ReplayBackend(io::read_laser_log(path)); }

bool ReplayBackend::advance() {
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
  return log_.records.empty() ? 0.0 : log_.records.back().scan.stamp - log_.records.front().scan.stamp;
}

std::optional<LaserScan> ReplayBackend::take_scan() {
  if (!scan_pending_ || next_ == 0) return std::nullopt;
  scan_pending_ = false;
  return log_.records[next_ - 1].scan;
}

std::optional<Pose2> ReplayBackend::pose() const {
  if (next_ == 0) return std::nullopt;
  const io::LaserLogRecord& r = log_.records[next_ - 1];
  return r.has_odom ? std::optional<Pose2>(r.odom) : std::nullopt;
}

RobotInterfaces ReplayBackend::interfaces() {
  RobotInterfaces i;
  i.clock = this;
  i.laser = this;
  i.odometry = this;
  return i;
}

}  // namespace aimbot::hal
