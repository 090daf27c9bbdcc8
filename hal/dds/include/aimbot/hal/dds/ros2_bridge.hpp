// The robot's topics on a ROS 2 network, the way rmw_cyclonedds_cpp puts them
// on DDS, so rviz2, Foxglove or Nav2 on another machine see them without a
// ROS 2 install here (Cyclone DDS's C API stays inside src/).
//
// Topics (DDS names carry ROS 2's "rt/" prefix, then the namespace if any):
//   published   rt/scan (sensor_msgs/LaserScan)     best effort, keep last 5, volatile
//               rt/camera/points (PointCloud2)      best effort, keep last 5, volatile
//               rt/odom (nav_msgs/Odometry)         reliable, keep last 10, volatile
//               rt/tf (tf2_msgs/TFMessage)          reliable, keep last 100, volatile
//               rt/tf_static (TFMessage)            reliable, keep last 1, transient local
//               rt/map (nav_msgs/OccupancyGrid)     reliable, keep last 1, transient local
//   subscribed  rt/cmd_vel (geometry_msgs/Twist)       reliable, keep last 10, volatile
//               rt/goal_pose (geometry_msgs/PoseStamped) reliable, keep last 10, volatile
// DDS type names are ROS 2's: <pkg>::msg::dds_::<Type>_; data is XCDR1
// (plain CDR, little endian). A reliable reader also matches the reliable
// writers of `ros2 topic pub` and of teleop tools.
//
// Stamps: hal::Stamp seconds plus options.stamp_offset_s, as Time
// {sec = floor(t), nanosec = the rest}. Discovery follows Cyclone's own
// configuration (CYCLONEDDS_URI), as for any ROS 2 node.
//
// One object per process per domain; its methods are meant for one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::hal::dds {

struct Ros2BridgeOptions {
  int domain_id = 0;             // ROS_DOMAIN_ID, [0, 232]
  std::string namespace_prefix;  // "" or e.g. "robot1": topics rt/robot1/scan, ...
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_footprint";
  std::string laser_frame = "laser";    // header.frame_id of rt/scan
  std::string camera_frame = "camera";  // header.frame_id of rt/camera/points
  double stamp_offset_s = 0.0;          // added to every stamp (e.g. wall minus backend clock)
  // Odometry covariance diagonals (the rest is 0). z, roll and pitch, which
  // a planar base does not measure, get unmeasured_variance.
  double odom_xy_variance_m2 = 1e-3;
  double odom_yaw_variance_rad2 = 1e-3;
  double odom_linear_variance_m2ps2 = 1e-3;
  double odom_angular_variance_rad2ps2 = 1e-3;
  double unmeasured_variance = 1e6;
};

// A fixed transform for rt/tf_static: the child's pose in the parent.
struct StaticTransform {
  std::string parent_frame;
  std::string child_frame;
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
};

class Ros2Bridge {
 public:
  // Joins DDS domain options.domain_id and creates every topic, writer and
  // reader. Throws InputError("ros2: ...", one line) when an option is out of
  // range or DDS cannot start (e.g. a malformed CYCLONEDDS_URI).
  static std::unique_ptr<Ros2Bridge> create(const Ros2BridgeOptions& options);
  ~Ros2Bridge();
  Ros2Bridge(const Ros2Bridge&) = delete;
  Ros2Bridge& operator=(const Ros2Bridge&) = delete;

  // Every publish_* throws LogicError on a non-finite stamp or malformed
  // input (e.g. grid cells != width * height); a DDS write failure is
  // counted in write_failures(), not thrown (telemetry must not stop the robot).

  // rt/scan, header.frame_id = laser_frame (scan.frame_id is ours, not ROS's).
  void publish_scan(const LaserScan& scan);
  // rt/odom: pose of base_frame in odom_frame, twist in base_frame.
  void publish_odometry(Stamp stamp, const Pose2& T_odom_base, const Twist2& twist_base);
  // rt/tf: map -> odom and odom -> base in one message.
  void publish_tf(Stamp stamp, const Pose2& T_map_odom, const Pose2& T_odom_base);
  // rt/tf_static: adds (or replaces, by child frame) these transforms and
  // publishes the whole set, so a late joiner gets every static transform.
  void publish_tf_static(Stamp stamp, const std::vector<StaticTransform>& transforms);
  // rt/map in map_frame; info.map_load_time = stamp. Late joiners get the last one.
  void publish_map(Stamp stamp, const OccupancyGrid& grid);
  // rt/camera/points in camera_frame: one unordered row of x y z float32
  // (+ rgb packed as float32, PCL style, when rgb is not empty; then
  // rgb.size() == points_m.size()). is_dense is false if any point is non-finite.
  void publish_cloud(Stamp stamp, const std::vector<Eigen::Vector3f>& points_m, std::span<const Rgb8> rgb = {});

  // Non-blocking: the newest valid command received since the last call
  // (linear.x and angular.z of rt/cmd_vel), or nullopt. Commands with a
  // non-finite linear.x or angular.z are dropped and counted.
  std::optional<Twist2> take_cmd_vel();
  // Non-blocking: the newest valid rt/goal_pose since the last call, as a
  // planar pose in map_frame (yaw from the quaternion). Dropped and counted:
  // non-finite values, a zero quaternion, a frame_id other than map_frame
  // (an empty frame_id is taken as map_frame).
  std::optional<Pose2> take_goal_pose();

  std::uint64_t rejected_cmd_vel() const;
  std::uint64_t rejected_goal_pose() const;
  std::uint64_t write_failures() const;
  const Ros2BridgeOptions& options() const;

  struct Impl;  // DDS entities (src/ros2_bridge_impl.hpp)

 private:
  explicit Ros2Bridge(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace aimbot::hal::dds
