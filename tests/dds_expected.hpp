// The data test_dds publishes through Ros2Bridge and dds_peer expects to
// receive (and the commands the peer sends back), in our HAL types. Both
// sides include this; the peer re-derives the ROS 2 encoding on its own.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::dds_test {

// 1234 s + 0.75 s: Time{sec = 1234, nanosec = 750000000}.
inline constexpr double kStamp_s = 1234.75;
inline constexpr int kStampSec = 1234;
inline constexpr unsigned kStampNanosec = 750000000u;

inline hal::LaserScan scan() {
  hal::LaserScan s;
  s.stamp = kStamp_s;
  s.angle_min_rad = -1.0f;
  s.angle_max_rad = 1.0f;
  s.angle_increment_rad = 0.5f;
  s.time_increment_s = 1e-4f;
  s.scan_time_s = 0.1f;
  s.range_min_m = 0.1f;
  s.range_max_m = 30.0f;
  s.ranges_m = {1.0f, 2.5f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(), 4.0f};
  s.intensities = {10.0f, 20.0f, 30.0f, 40.0f, 50.0f};
  return s;
}

inline constexpr hal::Pose2 kOdomBase{1.5, -2.0, 0.3};
inline constexpr hal::Twist2 kTwistBase{0.4, -0.2};
inline constexpr hal::Pose2 kMapOdom{0.1, 0.2, -0.05};

inline hal::OccupancyGrid map() {
  hal::OccupancyGrid g;
  g.width = 3;
  g.height = 2;
  g.resolution_m = 0.05;
  g.origin = {-1.0, -2.0, 0.25};
  g.cells = {-1, 0, 100, 50, -1, 7};
  return g;
}

// Static transforms: base_footprint -> laser (0.2, 0, 0.3), no rotation;
// base_footprint -> camera (0, 0.1, 0.5), 90 degrees about z.
inline constexpr double kLaserX_m = 0.2, kLaserZ_m = 0.3;
inline constexpr double kCameraY_m = 0.1, kCameraZ_m = 0.5, kCameraYaw_rad = M_PI / 2;

inline std::vector<Eigen::Vector3f> cloud_points() { return {{1.0f, 2.0f, 3.0f}, {-0.5f, 0.25f, 4.0f}, {0.0f, 0.0f, 0.125f}}; }
inline std::vector<hal::Rgb8> cloud_colours() { return {hal::Rgb8(255, 0, 0), hal::Rgb8(0, 128, 255), hal::Rgb8(1, 2, 3)}; }

// Odometry covariance diagonals the test sets (distinct, so a misplaced
// entry shows).
inline constexpr double kXyVar = 0.01, kYawVar = 0.02, kLinearVar = 0.03, kAngularVar = 0.04, kUnmeasuredVar = 1e6;

// What the peer sends: cmd_vel and goal_pose (map frame).
inline constexpr hal::Twist2 kCmdVel{0.25, -0.5};
inline constexpr hal::Pose2 kGoal{3.0, 4.0, 1.0};

// Cyclone DDS configuration for tests: loopback only, no multicast,
// unicast discovery of participants on this host.
inline const char* kLocalhostConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

}  // namespace aimbot::dds_test
