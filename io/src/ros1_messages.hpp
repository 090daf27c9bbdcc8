// ROS 1 message classes as aimbot_io compiles them, and the time mapping of
// the bags it writes. Internal to aimbot_io: only its .cpp files include it.
//
// The generated (Noetic-era) headers name `ContainerAllocator::template
// rebind<T>::other`, which C++20 removed from std::allocator. RebindAllocator
// still has it, so the official headers and serializers compile unchanged in
// C++20 (how rosbag_log.cpp has always been built: no file of ours needs
// -std=c++17); and while a message is decoded it refuses an array longer than
// the message's bytes (a corrupt length, see DecodeLimit).
#pragma once

#include <geometry_msgs/Twist.h>
#include <rosbag/view.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Header.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::io::detail {

// The most elements an array or string of the message being decoded can
// have: one per byte of its serialized form (+1, a string's NUL). The
// generated deserializers resize to a length read from the message before
// checking it against the bytes there, so a corrupt length zero-filled up to
// 16 GB (libFuzzer: malloc(4831838208) from an 8 kB bag).
inline thread_local std::size_t t_max_elements = std::numeric_limits<std::size_t>::max();

// Sets t_max_elements while one message is decoded.
struct DecodeLimit {
  explicit DecodeLimit(std::size_t message_bytes) { t_max_elements = message_bytes + 1; }
  ~DecodeLimit() { t_max_elements = std::numeric_limits<std::size_t>::max(); }
  DecodeLimit(const DecodeLimit&) = delete;
  DecodeLimit& operator=(const DecodeLimit&) = delete;
};

template <class T>
struct RebindAllocator : std::allocator<T> {
  RebindAllocator() = default;
  template <class U>
  RebindAllocator(const RebindAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = RebindAllocator<U>;
  };
  T* allocate(std::size_t n) {
    if (n > t_max_elements)
      throw std::length_error("an array of " + std::to_string(n) + " elements in a message of " +
                              std::to_string(t_max_elements - 1) + " bytes (a corrupt length)");
    return std::allocator<T>::allocate(n);
  }
};

using Alloc = RebindAllocator<void>;
using ScanMsg = sensor_msgs::LaserScan_<Alloc>;
using OdomMsg = nav_msgs::Odometry_<Alloc>;
using ImuMsg = sensor_msgs::Imu_<Alloc>;
using ImageMsg = sensor_msgs::Image_<Alloc>;
using CameraInfoMsg = sensor_msgs::CameraInfo_<Alloc>;
using JointStateMsg = sensor_msgs::JointState_<Alloc>;
using TwistMsg = geometry_msgs::Twist_<Alloc>;
using TransformStampedMsg = geometry_msgs::TransformStamped_<Alloc>;
using TfMsg = tf2_msgs::TFMessage_<Alloc>;
using HeaderMsg = std_msgs::Header_<Alloc>;
using Float64Msg = std_msgs::Float64_<Alloc>;
using BoolMsg = std_msgs::Bool_<Alloc>;

// The ROS time of HAL stamp t in the bags we write (robot_bag.hpp):
// round(t * 1e9) ns plus the 1 s offset; nullopt when none can hold it.
inline std::optional<ros::Time> ros_time_of(double t_s) {
  constexpr std::int64_t kOffsetNs = 1'000'000'000;
  if (!std::isfinite(t_s) || !(t_s > -1.0) || !(t_s < 4294967294.0)) return std::nullopt;
  const std::int64_t ns = std::llround(t_s * 1e9) + kOffsetNs;
  if (ns <= 0) return std::nullopt;
  ros::Time r;
  r.sec = static_cast<std::uint32_t>(ns / 1'000'000'000);
  r.nsec = static_cast<std::uint32_t>(ns % 1'000'000'000);
  return r;
}

inline std::int64_t ns_of(const ros::Time& t) {
  return static_cast<std::int64_t>(t.sec) * 1'000'000'000 + static_cast<std::int64_t>(t.nsec);
}

// InputError "PATH: topic T carries X, expected Y" when a connection on
// `topic` has another datatype or message definition (md5sum) than Msg.
template <class Msg>
void check_connections(const std::string& path, rosbag::View& view, const std::string& topic) {
  const std::string want_type = ros::message_traits::DataType<Msg>::value();
  const std::string want_md5 = ros::message_traits::MD5Sum<Msg>::value();
  for (const rosbag::ConnectionInfo* c : view.getConnections()) {
    if (c->topic != topic) continue;
    if (c->datatype != want_type)
      throw input_error(path, "", "topic " + topic + " carries " + c->datatype + ", expected " + want_type);
    if (c->md5sum != want_md5 && c->md5sum != "*")
      throw input_error(path, "",
                        "topic " + topic + ": " + want_type + " definition differs (md5sum " + c->md5sum +
                            ", expected " + want_md5 + ")");
  }
}

// A LaserScan message's fields as the HAL's, unchecked: each reader checks
// what it must (stamps, beam counts) itself.
inline hal::LaserScan scan_fields(const ScanMsg& m, double stamp) {
  hal::LaserScan s;
  s.stamp = stamp;
  s.frame_id = m.header.frame_id;
  s.angle_min_rad = m.angle_min;
  s.angle_max_rad = m.angle_max;
  s.angle_increment_rad = m.angle_increment;
  s.time_increment_s = m.time_increment;
  s.scan_time_s = m.scan_time;
  s.range_min_m = m.range_min;
  s.range_max_m = m.range_max;
  s.ranges_m.assign(m.ranges.begin(), m.ranges.end());
  s.intensities.assign(m.intensities.begin(), m.intensities.end());
  return s;
}

// Runs a bag reader: rosbag::BagException, ros::Exception (stream overrun),
// bz2/lz4 errors, std::bad_alloc from a corrupt length field all mean "not a
// readable bag", one line naming the file.
template <class F>
auto guarded_bag_read(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw input_error(path, "", "cannot read ROS bag: " + what);
  }
}

}  // namespace aimbot::io::detail
