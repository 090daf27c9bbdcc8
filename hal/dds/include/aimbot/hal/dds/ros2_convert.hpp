// Conversions between our types and ROS 2 message conventions, shared by the
// bridge and its tests. No DDS here.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::hal::dds {

// builtin_interfaces/Time: sec = floor(t), nanosec in [0, 1e9) (rounded to
// the nearest nanosecond, carrying into sec). Throws LogicError when t is not
// finite or floor(t) does not fit an int32.
struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
RosTime to_ros_time(Stamp t_s);
Stamp from_ros_time(const RosTime& t);

// Planar yaw <-> quaternion about z (unit quaternion; yaw in (-pi, pi]).
Eigen::Quaterniond yaw_quaternion(double yaw_rad);
double quaternion_yaw(const Eigen::Quaterniond& q);

// A PointCloud2 "rgb" field: 0x00RRGGBB reinterpreted as float32 (PCL and
// rviz2 read it that way), and back.
float pack_rgb_float(const Rgb8& rgb);
Rgb8 unpack_rgb_float(float packed);

// The DDS topic name for a ROS 2 topic: "rt/" + namespace + "/" + name, e.g.
// ros2_topic_name("robot1", "scan") == "rt/robot1/scan". The namespace may
// start with '/'; returns "" when it is not a valid ROS 2 namespace
// (tokens of [A-Za-z0-9_], not starting with a digit, separated by single '/').
std::string ros2_topic_name(const std::string& namespace_prefix, const std::string& name);

}  // namespace aimbot::hal::dds
