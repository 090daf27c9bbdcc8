// Decoding one ROS 1 message of a robot bag into our types (robot_bag.hpp).
// Internal to aimbot_io. Each function throws InputError
// "FILE: message K on TOPIC: what" (through Where) for a message that does
// not fit; stamps come in already mapped to HAL seconds.
#pragma once

#include <cstdint>
#include <string>

#include "aimbot/hal/types.hpp"
#include "aimbot/io/robot_bag.hpp"
#include "ros1_messages.hpp"

namespace aimbot::io::detail {

// Names one message for errors.
struct Where {
  const std::string& path;
  const std::string& topic;
  std::size_t index;
  [[noreturn]] void fail(const std::string& what) const;
};

hal::LaserScan decode_scan(const Where& w, const ScanMsg& m, hal::Stamp stamp);
hal::ImuSample decode_imu(const Where& w, const ImuMsg& m, hal::Stamp stamp);
// A 32FC1 depth image's pixels in metres (NaN, inf, <= 0 become 0: invalid).
std::vector<float> decode_depth(const Where& w, const ImageMsg& m);
// An rgb8 image of width x height.
std::vector<std::uint8_t> decode_rgb(const Where& w, const ImageMsg& m, std::uint32_t width, std::uint32_t height);
hal::CameraIntrinsics decode_camera_info(const Where& w, const CameraInfoMsg& m);
// T_base_camera from a TransformStamped base_link -> camera_optical_frame.
Eigen::Isometry3d decode_transform(const Where& w, const TransformStampedMsg& m);
// Positions of joints `a` and `b` (in any order; others refused).
std::pair<double, double> decode_joints(const Where& w, const JointStateMsg& m, const char* a, const char* b);
hal::WheelTicks decode_ticks(const Where& w, const JointStateMsg& m, hal::Stamp stamp);
hal::Pose2 decode_odometry(const Where& w, const OdomMsg& m);
hal::Twist2 decode_twist(const Where& w, const TwistMsg& m);

}  // namespace aimbot::io::detail
