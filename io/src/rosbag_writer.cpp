// The robot bag writer (rosbag_writer.hpp) through Debian's rosbag_storage.
#include "aimbot/io/rosbag_writer.hpp"

#include <rosbag/bag.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <unordered_set>

#include "aimbot/hal/error.hpp"
#include "ros1_messages.hpp"

namespace aimbot::io {

using namespace detail;

struct RosbagWriter::Impl {
  std::string path, active;
  RobotBagTopics topics;
  rosbag::Bag bag;
  bool open = false;
  std::string error;                          // the first failure: later calls repeat it
  std::unordered_set<std::int64_t> stamped;  // ns already given on /aimbot/stamp
  std::size_t written = 0;

  [[noreturn]] void fail(const std::string& what) {
    error = what;
    throw InputError(error);
  }

  // The ROS time of `t_s`, given once on the exact-stamp topic.
  ros::Time time(const std::string& topic, double t_s) {
    const std::optional<ros::Time> r = ros_time_of(t_s);
    if (!r) throw input_error(path, topic, "stamp " + std::to_string(t_s) + " s cannot be ROS time (finite, > -1 s, < 4294967294 s)");
    if (stamped.insert(ns_of(*r)).second) {
      Float64Msg m;
      m.data = t_s;
      put(topics.exact_stamps, *r, m);
    }
    return *r;
  }

  template <class Msg>
  void put(const std::string& topic, const ros::Time& t, const Msg& m) {
    try {
      bag.write(topic, t, m);
      ++written;
    } catch (const std::exception& e) {
      fail(path + ": cannot write ROS bag (" + active + ") on " + topic + ": " + e.what());
    }
  }

  void check(const std::string& topic) {
    if (!error.empty()) throw InputError(error);
    if (!open) throw input_error(path, topic, "the bag is closed");
  }
};

RosbagWriter::RosbagWriter(const std::string& path, const RobotBagTopics& topics) : path_(path), impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->active = path + ".active";
  impl_->topics = topics;
  try {
    impl_->bag.open(impl_->active, rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw input_error(path, "", "cannot write ROS bag: " + what);
  }
  impl_->open = true;
}

RosbagWriter::~RosbagWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
}

bool RosbagWriter::is_open() const { return impl_->open; }
std::size_t RosbagWriter::messages_written() const { return impl_->written; }

void RosbagWriter::close() {
  if (!impl_->open) {
    if (!impl_->error.empty()) throw InputError(impl_->error);
    return;
  }
  impl_->open = false;
  try {
    impl_->bag.close();
  } catch (const std::exception& e) {
    impl_->fail(path_ + ": cannot write ROS bag (" + impl_->active + "): " + e.what());
  }
  if (!impl_->error.empty()) throw InputError(impl_->error);
  std::error_code ec;
  std::filesystem::rename(impl_->active, path_, ec);
  if (ec) impl_->fail(path_ + ": cannot rename " + impl_->active + " to it: " + ec.message());
}

void RosbagWriter::scan(hal::Stamp received_s, const hal::LaserScan& s) {
  const std::string& topic = impl_->topics.scan;
  impl_->check(topic);
  ScanMsg m;
  m.header.stamp = impl_->time(topic, s.stamp);
  m.header.frame_id = s.frame_id;
  m.angle_min = s.angle_min_rad;
  m.angle_max = s.angle_max_rad;
  m.angle_increment = s.angle_increment_rad;
  m.time_increment = s.time_increment_s;
  m.scan_time = s.scan_time_s;
  m.range_min = s.range_min_m;
  m.range_max = s.range_max_m;
  m.ranges.assign(s.ranges_m.begin(), s.ranges_m.end());
  m.intensities.assign(s.intensities.begin(), s.intensities.end());
  impl_->put(topic, impl_->time(topic, received_s), m);
}

void RosbagWriter::imu(hal::Stamp received_s, const hal::ImuSample& s) {
  const std::string& topic = impl_->topics.imu;
  impl_->check(topic);
  ImuMsg m;
  m.header.stamp = impl_->time(topic, s.stamp);
  m.header.frame_id = kBaseFrame;  // the HAL's imu frame is base_link
  m.orientation.x = s.orientation.x();
  m.orientation.y = s.orientation.y();
  m.orientation.z = s.orientation.z();
  m.orientation.w = s.orientation.w();
  m.angular_velocity.x = s.angular_velocity_radps.x();
  m.angular_velocity.y = s.angular_velocity_radps.y();
  m.angular_velocity.z = s.angular_velocity_radps.z();
  m.linear_acceleration.x = s.linear_acceleration_mps2.x();
  m.linear_acceleration.y = s.linear_acceleration_mps2.y();
  m.linear_acceleration.z = s.linear_acceleration_mps2.z();
  impl_->put(topic, impl_->time(topic, received_s), m);  // covariances all 0: unknown
}

namespace {

CameraInfoMsg info_msg(const hal::CameraIntrinsics& c) {
  CameraInfoMsg m;
  m.header.frame_id = kCameraOpticalFrame;
  m.width = static_cast<std::uint32_t>(c.width_px);
  m.height = static_cast<std::uint32_t>(c.height_px);
  m.distortion_model = "plumb_bob";
  m.D.assign(5, 0.0);
  m.K = {c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0};
  m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m.P = {c.fx_px, 0.0, c.cx_px, 0.0, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

}  // namespace

void RosbagWriter::camera_info(hal::Stamp received_s, const hal::CameraIntrinsics& c) {
  const std::string& topic = impl_->topics.camera_info;
  impl_->check(topic);
  CameraInfoMsg m = info_msg(c);
  m.header.stamp = impl_->time(topic, received_s);
  impl_->put(topic, m.header.stamp, m);
}

void RosbagWriter::frame(hal::Stamp received_s, const hal::RgbdFrame& f) {
  const RobotBagTopics& t = impl_->topics;
  impl_->check(t.depth);
  const hal::CameraIntrinsics& c = f.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(std::max(c.width_px, 0)) * static_cast<std::size_t>(std::max(c.height_px, 0));
  if (c.width_px <= 0 || c.height_px <= 0 || f.depth_m.size() != pixels || f.rgb.size() != 3 * pixels)
    throw input_error(path_, t.depth, "a frame of " + std::to_string(f.depth_m.size()) + " depth and " + std::to_string(f.rgb.size()) +
                                          " colour bytes for " + std::to_string(c.width_px) + " x " + std::to_string(c.height_px) + " px");
  const ros::Time stamp = impl_->time(t.depth, f.stamp);
  const ros::Time received = impl_->time(t.depth, received_s);
  ImageMsg depth;
  depth.header.stamp = stamp;
  depth.header.frame_id = kCameraOpticalFrame;
  depth.width = static_cast<std::uint32_t>(c.width_px);
  depth.height = static_cast<std::uint32_t>(c.height_px);
  depth.encoding = "32FC1";
  depth.is_bigendian = 0;  // x86 and ARM: little-endian floats
  depth.step = depth.width * 4;
  depth.data.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float d = f.depth_m[i] == 0.0f ? std::numeric_limits<float>::quiet_NaN() : f.depth_m[i];  // REP-118
    std::memcpy(&depth.data[4 * i], &d, 4);
  }
  impl_->put(t.depth, received, depth);
  ImageMsg rgb;
  rgb.header = depth.header;
  rgb.width = depth.width;
  rgb.height = depth.height;
  rgb.encoding = "rgb8";
  rgb.step = rgb.width * 3;
  rgb.data.assign(f.rgb.begin(), f.rgb.end());
  impl_->put(t.colour, received, rgb);
  CameraInfoMsg info = info_msg(c);
  info.header.stamp = stamp;
  impl_->put(t.camera_info, received, info);
  TransformStampedMsg tr;
  tr.header.stamp = stamp;
  tr.header.frame_id = kBaseFrame;
  tr.child_frame_id = kCameraOpticalFrame;
  const Eigen::Vector3d p = f.T_base_camera.translation();
  const Eigen::Quaterniond q(f.T_base_camera.rotation());
  tr.transform.translation.x = p.x();
  tr.transform.translation.y = p.y();
  tr.transform.translation.z = p.z();
  tr.transform.rotation.x = q.x();
  tr.transform.rotation.y = q.y();
  tr.transform.rotation.z = q.z();
  tr.transform.rotation.w = q.w();
  TfMsg tf;
  tf.transforms.push_back(tr);
  impl_->put(t.tf, received, tf);
}

namespace {

JointStateMsg joints(const ros::Time& stamp, const char* a, double pa, const char* b, double pb) {
  JointStateMsg m;
  m.header.stamp = stamp;
  m.name = {a, b};
  m.position = {pa, pb};
  return m;
}

}  // namespace

void RosbagWriter::wheel_ticks(hal::Stamp received_s, const hal::WheelTicks& k) {
  const std::string& topic = impl_->topics.wheel_ticks;
  impl_->check(topic);
  constexpr std::int64_t kExact = std::int64_t{1} << 53;  // counts stay exact as doubles
  if (k.left > kExact || k.left < -kExact || k.right > kExact || k.right < -kExact)
    throw input_error(path_, topic, "encoder counts beyond 2^53 cannot be written exactly");
  const JointStateMsg m = joints(impl_->time(topic, k.stamp), "left_wheel", static_cast<double>(k.left), "right_wheel",
                                 static_cast<double>(k.right));
  impl_->put(topic, impl_->time(topic, received_s), m);
}

void RosbagWriter::odometry(hal::Stamp received_s, const hal::Pose2& p) {
  const std::string& topic = impl_->topics.odometry;
  impl_->check(topic);
  OdomMsg m;
  m.header.stamp = impl_->time(topic, received_s);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_footprint";
  m.pose.pose.position.x = p.x_m;
  m.pose.pose.position.y = p.y_m;
  m.pose.pose.orientation.z = std::sin(0.5 * p.yaw_rad);
  m.pose.pose.orientation.w = std::cos(0.5 * p.yaw_rad);
  impl_->put(topic, m.header.stamp, m);
}

void RosbagWriter::pan_tilt_state(hal::Stamp received_s, const hal::PanTiltState& s) {
  const RobotBagTopics& t = impl_->topics;
  impl_->check(t.pan_tilt_state);
  const JointStateMsg m = joints(impl_->time(t.pan_tilt_state, s.stamp), "pan", s.pan_rad, "tilt", s.tilt_rad);
  const ros::Time received = impl_->time(t.pan_tilt_state, received_s);
  impl_->put(t.pan_tilt_state, received, m);
  BoolMsg moving;
  moving.data = s.moving;
  impl_->put(t.pan_tilt_moving, received, moving);
}

void RosbagWriter::drive_command(hal::Stamp received_s, const hal::Twist2& twist) {
  const std::string& topic = impl_->topics.drive_command;
  impl_->check(topic);
  TwistMsg m;
  m.linear.x = twist.linear_mps;
  m.angular.z = twist.angular_radps;
  impl_->put(topic, impl_->time(topic, received_s), m);
}

void RosbagWriter::pan_tilt_command(hal::Stamp received_s, double pan_rad, double tilt_rad) {
  const std::string& topic = impl_->topics.pan_tilt_command;
  impl_->check(topic);
  const ros::Time received = impl_->time(topic, received_s);
  impl_->put(topic, received, joints(received, "pan", pan_rad, "tilt", tilt_rad));
}

void RosbagWriter::capture_request(hal::Stamp received_s) {
  const std::string& topic = impl_->topics.capture_request;
  impl_->check(topic);
  HeaderMsg m;
  m.stamp = impl_->time(topic, received_s);
  m.frame_id = kCameraOpticalFrame;
  impl_->put(topic, m.stamp, m);
}

}  // namespace aimbot::io
