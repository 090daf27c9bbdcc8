// Ros2Bridge's publishers: our types into the idlc-generated ROS 2 message
// structs. Sequences and strings borrow our buffers (_release = false):
// dds_write serializes before returning, so nothing here owns DDS memory.
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "aimbot/hal/dds/ros2_convert.hpp"
#include "aimbot/hal/error.hpp"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "ros2_bridge_impl.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace aimbot::hal::dds {
namespace {

using Header = std_msgs_msg_dds__Header_;
using TransformStamped = geometry_msgs_msg_dds__TransformStamped_;

char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

template <typename Seq, typename T>
void borrow(Seq& seq, const std::vector<T>& v) {
  seq._maximum = seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = const_cast<T*>(v.data());
  seq._release = false;
}

void set_header(Header& h, const Ros2BridgeOptions& o, Stamp stamp, const std::string& frame) {
  const RosTime t = to_ros_time(stamp + o.stamp_offset_s);
  h.stamp.sec = t.sec;
  h.stamp.nanosec = t.nanosec;
  h.frame_id = borrow(frame);
}

void set_planar_pose(geometry_msgs_msg_dds__Pose_& p, const Pose2& pose) {
  const Eigen::Quaterniond q = yaw_quaternion(pose.yaw_rad);
  p.position = {pose.x_m, pose.y_m, 0.0};
  p.orientation = {q.x(), q.y(), q.z(), q.w()};
}

TransformStamped transform(const Ros2BridgeOptions& o, Stamp stamp, const std::string& parent, const std::string& child,
                           const Eigen::Isometry3d& T_parent_child) {
  TransformStamped t{};
  set_header(t.header, o, stamp, parent);
  t.child_frame_id = borrow(child);
  const Eigen::Vector3d p = T_parent_child.translation();
  const Eigen::Quaterniond q(T_parent_child.rotation());
  t.transform.translation = {p.x(), p.y(), p.z()};
  t.transform.rotation = {q.x(), q.y(), q.z(), q.w()};
  return t;
}

Eigen::Isometry3d planar(const Pose2& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  T.linear() = yaw_quaternion(p.yaw_rad).toRotationMatrix();
  return T;
}

void write_tf(Ros2Bridge::Impl& impl, dds_entity_t writer, const std::vector<TransformStamped>& transforms) {
  tf2_msgs_msg_dds__TFMessage_ m{};
  borrow(m.transforms, transforms);
  impl.write(writer, &m);
}

}  // namespace

void Ros2Bridge::publish_scan(const LaserScan& scan) {
  AIMBOT_CHECK(scan.intensities.empty() || scan.intensities.size() == scan.ranges_m.size(), "scan intensities size");
  sensor_msgs_msg_dds__LaserScan_ m{};
  set_header(m.header, impl_->options, scan.stamp, impl_->options.laser_frame);
  m.angle_min = scan.angle_min_rad;
  m.angle_max = scan.angle_max_rad;
  m.angle_increment = scan.angle_increment_rad;
  m.time_increment = scan.time_increment_s;
  m.scan_time = scan.scan_time_s;
  m.range_min = scan.range_min_m;
  m.range_max = scan.range_max_m;
  borrow(m.ranges, scan.ranges_m);
  borrow(m.intensities, scan.intensities);
  impl_->write(impl_->scan_writer, &m);
}

void Ros2Bridge::publish_odometry(Stamp stamp, const Pose2& T_odom_base, const Twist2& twist_base) {
  const Ros2BridgeOptions& o = impl_->options;
  nav_msgs_msg_dds__Odometry_ m{};
  set_header(m.header, o, stamp, o.odom_frame);
  m.child_frame_id = borrow(o.base_frame);
  set_planar_pose(m.pose.pose, T_odom_base);
  m.twist.twist.linear = {twist_base.linear_mps, 0.0, 0.0};
  m.twist.twist.angular = {0.0, 0.0, twist_base.angular_radps};
  // Row-major 6x6 over (x, y, z, roll, pitch, yaw): diagonal entry i is [i * 7].
  const double pose_var[6] = {o.odom_xy_variance_m2, o.odom_xy_variance_m2, o.unmeasured_variance,
                              o.unmeasured_variance, o.unmeasured_variance, o.odom_yaw_variance_rad2};
  const double twist_var[6] = {o.odom_linear_variance_m2ps2, o.unmeasured_variance, o.unmeasured_variance,
                               o.unmeasured_variance, o.unmeasured_variance, o.odom_angular_variance_rad2ps2};
  for (int i = 0; i < 6; ++i) {
    m.pose.covariance[i * 7] = pose_var[i];
    m.twist.covariance[i * 7] = twist_var[i];
  }
  impl_->write(impl_->odom_writer, &m);
}

void Ros2Bridge::publish_tf(Stamp stamp, const Pose2& T_map_odom, const Pose2& T_odom_base) {
  const Ros2BridgeOptions& o = impl_->options;
  const std::vector<TransformStamped> transforms = {
      transform(o, stamp, o.map_frame, o.odom_frame, planar(T_map_odom)),
      transform(o, stamp, o.odom_frame, o.base_frame, planar(T_odom_base))};
  write_tf(*impl_, impl_->tf_writer, transforms);
}

void Ros2Bridge::publish_tf_static(Stamp stamp, const std::vector<StaticTransform>& transforms) {
  for (const StaticTransform& t : transforms) {
    AIMBOT_CHECK(!t.parent_frame.empty() && !t.child_frame.empty(), "static transform with an empty frame name");
    AIMBOT_CHECK(t.T_parent_child.matrix().allFinite(), "static transform " + t.child_frame + " is not finite");
    impl_->static_transforms[t.child_frame] = t;
  }
  std::vector<TransformStamped> all;
  for (const auto& [child, t] : impl_->static_transforms)
    all.push_back(transform(impl_->options, stamp, t.parent_frame, t.child_frame, t.T_parent_child));
  write_tf(*impl_, impl_->tf_static_writer, all);
}

void Ros2Bridge::publish_map(Stamp stamp, const OccupancyGrid& grid) {
  AIMBOT_CHECK(grid.width >= 0 && grid.height >= 0 &&
                   grid.cells.size() == static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height),
               "grid cells != width * height");
  const Ros2BridgeOptions& o = impl_->options;
  nav_msgs_msg_dds__OccupancyGrid_ m{};
  set_header(m.header, o, stamp, o.map_frame);
  m.info.map_load_time = m.header.stamp;
  m.info.resolution = static_cast<float>(grid.resolution_m);
  m.info.width = static_cast<std::uint32_t>(grid.width);
  m.info.height = static_cast<std::uint32_t>(grid.height);
  set_planar_pose(m.info.origin, grid.origin);
  borrow(m.data, grid.cells);
  impl_->write(impl_->map_writer, &m);
}

void Ros2Bridge::publish_cloud(Stamp stamp, const std::vector<Eigen::Vector3f>& points_m, std::span<const Rgb8> rgb) {
  static_assert(std::endian::native == std::endian::little, "PointCloud2 data is written little endian");
  AIMBOT_CHECK(rgb.empty() || rgb.size() == points_m.size(), "cloud rgb.size() != points.size()");
  const bool coloured = !rgb.empty();
  const std::uint32_t step = coloured ? 16 : 12;
  char names[4][2] = {"x", "y", "z", ""};
  char rgb_name[] = "rgb";
  constexpr std::uint8_t kFloat32 = 7;  // sensor_msgs/PointField FLOAT32
  std::vector<sensor_msgs_msg_dds__PointField_> fields = {
      {names[0], 0, kFloat32, 1}, {names[1], 4, kFloat32, 1}, {names[2], 8, kFloat32, 1}};
  if (coloured) fields.push_back({rgb_name, 12, kFloat32, 1});

  std::vector<std::uint8_t> data(points_m.size() * step);
  bool dense = true;
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    dense = dense && points_m[i].allFinite();
    std::memcpy(&data[i * step], points_m[i].data(), 12);
    if (coloured) {
      const float packed = pack_rgb_float(rgb[i]);
      std::memcpy(&data[i * step + 12], &packed, 4);
    }
  }
  sensor_msgs_msg_dds__PointCloud2_ m{};
  set_header(m.header, impl_->options, stamp, impl_->options.camera_frame);
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points_m.size());
  borrow(m.fields, fields);
  m.is_bigendian = false;
  m.point_step = step;
  m.row_step = step * m.width;
  borrow(m.data, data);
  m.is_dense = dense;
  impl_->write(impl_->cloud_writer, &m);
}

}  // namespace aimbot::hal::dds
