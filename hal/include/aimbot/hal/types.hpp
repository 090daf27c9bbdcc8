// Message types shared by every HAL backend (sim, replay, real) and the stack.
// Eigen only. Units are SI (m, rad, s) unless a name says otherwise.
// Frames follow REP-103 (x forward, y left, z up) and REP-105
// (map -> odom -> base_footprint -> base_link -> sensors).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimbot::hal {

// Seconds on the backend's clock. One contract for every backend: Clock::now()
// and every reading's stamp share one timebase, which never goes backwards
// (a backend drops a reading that would). Its zero is the backend's: the
// start of a simulated run, a log's own epoch (so results keep the log's
// stamps), the robot computer's monotonic clock. Consumers use differences.
using Stamp = double;

// A planar pose: position in metres and heading in radians (CCW, REP-103).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Body-frame velocity command / estimate of a differential-drive base.
struct Twist2 {
  double linear_mps = 0.0;     // along base x
  double angular_radps = 0.0;  // about base z
};

// Cumulative signed encoder counts per wheel since start (they do not wrap).
struct WheelTicks {
  Stamp stamp = 0.0;
  std::int64_t left = 0;
  std::int64_t right = 0;
};

// sensor_msgs/LaserScan layout. Beam i points at angle_min + i * angle_increment
// in the laser frame. Per REP-117: +inf means no return within range_max,
// NaN means an invalid reading (dropout).
struct LaserScan {
  Stamp stamp = 0.0;
  std::string frame_id = "laser";
  float angle_min_rad = 0.0f;
  float angle_max_rad = 0.0f;
  float angle_increment_rad = 0.0f;
  float time_increment_s = 0.0f;
  float scan_time_s = 0.0f;
  float range_min_m = 0.0f;
  float range_max_m = 0.0f;
  std::vector<float> ranges_m;
  std::vector<float> intensities;
};

// Pinhole intrinsics of the optical frame (z forward, x right, y down).
struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

// One RGB-D frame. depth_m is row-major, z along the optical axis in metres;
// 0 marks an invalid pixel. rgb is row-major RGB8 (3 bytes per pixel).
// T_base_camera is the optical frame's pose in base_link at capture time
// (it moves with the pan-tilt unit).
struct RgbdFrame {
  Stamp stamp = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<float> depth_m;
  std::vector<std::uint8_t> rgb;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
};

// IMU sample in the imu (= base_link) frame. orientation's yaw comes from a
// magnetometer and may be disturbed near steel; roll and pitch from gravity.
struct ImuSample {
  Stamp stamp = 0.0;
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Pan-tilt state. pan about ptu z (left positive), tilt about the pan link's
// y axis (positive looks down, REP-103 pitch). `moving` while not at target.
struct PanTiltState {
  Stamp stamp = 0.0;
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
  bool moving = false;
};

// nav_msgs/OccupancyGrid layout: row-major, cell (col, row) covers
// [origin + col*res, origin + (col+1)*res) in x and likewise row in y, so row 0
// is the lowest y (the PGM file stores it last). Values: -1 unknown,
// 0..100 occupancy probability in percent.
struct OccupancyGrid {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Pose2 origin;  // pose of cell (0,0)'s lower-left corner in the map frame
  std::vector<std::int8_t> cells;

  std::int8_t at(int col, int row) const { return cells[static_cast<std::size_t>(row) * width + col]; }
  std::int8_t& at(int col, int row) { return cells[static_cast<std::size_t>(row) * width + col]; }
};

// A pose with its time, as in a TUM trajectory file.
struct StampedPose {
  Stamp stamp = 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
};

}  // namespace aimbot::hal
