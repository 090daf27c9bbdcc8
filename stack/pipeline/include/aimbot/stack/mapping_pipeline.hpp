// The original robot's best pipeline, rebuilt: a laser scan matcher (PLICP,
// scan to scan, odometry as the guess) and wheel odometry and the IMU fused
// by an EKF (gated magnetometer), and on top of the fused pose a graph SLAM
// that builds submaps, closes loops and makes the map.
// Inputs are HAL readings in time order; nothing here sees ground truth.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/graph_slam.hpp"
#include "aimbot/stack/pose_ekf.hpp"
#include "aimbot/stack/scan_matcher.hpp"

namespace aimbot::stack {

struct MappingPipelineOptions {
  PoseEkfConfig ekf;
  ScanMatcherConfig scan_matcher;
  GraphSlamOptions slam = default_slam_options();
  bool use_odometry = true;
  bool use_imu = true;
  bool run_slam = true;  // false: scan matcher + EKF only (e.g. to feed AMCL)
  static GraphSlamOptions default_slam_options();
};

class MappingPipeline {
 public:
  // `T_base_laser`: the laser's mount (planar) in base_footprint.
  MappingPipeline(const hal::Pose2& T_base_laser, const MappingPipelineOptions& options = {});

  // Wheel odometry pose (odom frame) whenever it is read.
  void add_odometry(const hal::Pose2& T_odom_base, hal::Stamp stamp);
  void add_imu(const hal::ImuSample& sample);
  void add_scan(const hal::LaserScan& scan);
  void finish() { slam_.finish(); }

  hal::Pose2 fused_pose() const { return ekf_.pose(); }
  const GraphSlam& slam() const { return slam_; }
  GraphSlam& slam() { return slam_; }
  const PoseEkf& ekf() const { return ekf_; }

 private:
  MappingPipelineOptions options_;
  hal::Pose2 mount_;
  PoseEkf ekf_;
  ScanMatcher matcher_;
  GraphSlam slam_;
  bool have_reference_ = false;
  std::optional<hal::Pose2> odom_last_;
  hal::Pose2 odom_at_scan_;
  double imu_last_ = -1.0;
};

}  // namespace aimbot::stack
