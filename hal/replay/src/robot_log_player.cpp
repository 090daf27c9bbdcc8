#include "robot_log_player.hpp"

#include <algorithm>
#include <utility>

namespace aimbot::hal {
namespace {

template <class T>
void add_moments(const std::vector<io::Received<T>>& stream, std::vector<Stamp>& out) {
  for (const auto& r : stream) out.push_back(r.received_s);
}

}  // namespace

RobotLogPlayer::RobotLogPlayer(io::RobotBag bag) : bag_(std::move(bag)) {
  add_moments(bag_.scans, moments_);
  add_moments(bag_.imu, moments_);
  add_moments(bag_.frames, moments_);
  add_moments(bag_.camera_info, moments_);
  add_moments(bag_.wheel_ticks, moments_);
  add_moments(bag_.odometry, moments_);
  add_moments(bag_.pan_tilt, moments_);
  std::sort(moments_.begin(), moments_.end());
  moments_.erase(std::unique(moments_.begin(), moments_.end()), moments_.end());
}

template <class T, class StampOf>
void RobotLogPlayer::arrive(const std::vector<io::Received<T>>& stream, Cursor& c, StampOf&& stamp_of) {
  for (; c.next < stream.size() && stream[c.next].received_s <= now_; ++c.next) {
    const double stamp = stamp_of(stream[c.next].value);
    if (stamp < c.last_stamp) {  // the stamp contract: never back in time
      ++dropped_;
      continue;
    }
    c.last_stamp = stamp;
    c.newest = c.next;
    c.pending = true;
  }
}

template <class T>
std::optional<T> RobotLogPlayer::take(const std::vector<io::Received<T>>& stream, Cursor& c) {
  if (!c.pending) return std::nullopt;
  c.pending = false;
  return stream[*c.newest].value;
}

bool RobotLogPlayer::advance() {
  if (next_moment_ >= moments_.size()) return false;
  now_ = moments_[next_moment_++];
  const auto own = [](const auto& v) { return v.stamp; };
  const auto received = [this](const auto&) { return now_; };  // values without a stamp of their own
  arrive(bag_.scans, scans_, own);
  arrive(bag_.imu, imu_, own);
  arrive(bag_.frames, frames_, own);
  arrive(bag_.camera_info, info_, received);
  arrive(bag_.wheel_ticks, ticks_, own);
  arrive(bag_.odometry, odometry_, received);
  arrive(bag_.pan_tilt, pan_tilt_, own);
  return true;
}

RobotInterfaces RobotLogPlayer::interfaces() {
  RobotInterfaces i;
  i.clock = this;
  i.laser = this;
  if (!bag_.wheel_ticks.empty()) i.drive = this;
  if (!bag_.frames.empty() || !bag_.camera_info.empty()) i.camera = this;
  if (!bag_.imu.empty()) i.imu = this;
  if (!bag_.pan_tilt.empty()) i.pan_tilt = this;
  if (!bag_.odometry.empty()) i.odometry = this;
  return i;
}

WheelTicks RobotLogPlayer::ticks() const { return ticks_.newest ? bag_.wheel_ticks[*ticks_.newest].value : WheelTicks{}; }
std::optional<LaserScan> RobotLogPlayer::take_scan() { return take(bag_.scans, scans_); }
std::optional<RgbdFrame> RobotLogPlayer::take_frame() { return take(bag_.frames, frames_); }
std::optional<ImuSample> RobotLogPlayer::take_sample() { return take(bag_.imu, imu_); }

CameraIntrinsics RobotLogPlayer::intrinsics() const {
  if (info_.newest) return bag_.camera_info[*info_.newest].value;
  // Asked before any arrived: what the camera will report.
  if (!bag_.camera_info.empty()) return bag_.camera_info.front().value;
  return bag_.frames.empty() ? CameraIntrinsics{} : bag_.frames.front().value.intrinsics;
}

PanTiltState RobotLogPlayer::state() const {
  return pan_tilt_.newest ? bag_.pan_tilt[*pan_tilt_.newest].value : PanTiltState{now_, 0.0, 0.0, false};
}

std::optional<Pose2> RobotLogPlayer::pose() const {
  return odometry_.newest ? std::optional<Pose2>(bag_.odometry[*odometry_.newest].value) : std::nullopt;
}

}  // namespace aimbot::hal
