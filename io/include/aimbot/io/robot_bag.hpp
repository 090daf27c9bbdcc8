// A robot's whole run in a ROS 1 bag: every sensor stream and command that
// passed the HAL seam (written by RosbagWriter, rosbag_writer.hpp; recorded
// by hal::Recorder), read back into our types for the replay backend.
//
// Topics and types (standard ROS 1 messages; names configurable):
//   /scan                   sensor_msgs/LaserScan  each scan taken
//   /imu                    sensor_msgs/Imu        each sample taken (covariances 0 = unknown)
//   /camera/depth/image     sensor_msgs/Image      32FC1, metres along the optical axis; NaN = invalid (REP-118; HAL 0)
//   /camera/rgb/image       sensor_msgs/Image      rgb8
//   /camera/rgb/camera_info sensor_msgs/CameraInfo with each frame, and when intrinsics() first returns / changes
//   /tf                     tf2_msgs/TFMessage     base_link -> camera_optical_frame (T_base_camera) with each frame
//   /joint_states           sensor_msgs/JointState wheel encoders: names {left_wheel, right_wheel}, position =
//                                                  cumulative encoder COUNTS (not rad; exact as double to 2^53)
//   /odom                   nav_msgs/Odometry      integrated odometry (odom -> base_footprint), when it changes
//   /ptu/state              sensor_msgs/JointState names {pan, tilt}, position in rad
//   /ptu/moving             std_msgs/Bool          PanTiltState::moving, one per /ptu/state, same order
//   /cmd_vel                geometry_msgs/Twist    DriveBase::command (linear.x, angular.z)
//   /ptu/cmd                sensor_msgs/JointState PanTilt::command: names {pan, tilt}, position in rad
//   /camera/request         std_msgs/Header        RgbdCamera::request_capture (stamp = when asked)
//   /aimbot/stamp           std_msgs/Float64       the exact HAL stamp (data) of every distinct bag time
//
// Time. ROS 1 time is unsigned sec + nsec (resolution 1 ns) and cannot be 0,
// while a simulated run starts at HAL stamp 0. A HAL stamp t is written as
// ROS time round(t * 1e9) ns + kBagTimeOffset_s (an exact integer offset of
// 1 s), so t must be finite, > -1 s and < 4294967294 s. Header stamps hold the
// reading's own stamp; the bag (receive) time is the HAL clock when the
// robot program took, read or sent it. Nanoseconds cannot hold every double
// (13 % of a 500 Hz sim's stamps are not n*1e-9 exactly), so each distinct
// ROS time written is also given once on /aimbot/stamp as the double it came
// from: reading a bag with that topic maps every time back bit-identically
// (two HAL stamps within the same nanosecond share the first one's double).
// A bag without it (recorded elsewhere) is read with offset 0 at 1 ns.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::io {

inline constexpr double kBagTimeOffset_s = 1.0;

struct RobotBagTopics {
  std::string scan = "/scan";
  std::string imu = "/imu";
  std::string depth = "/camera/depth/image";
  std::string colour = "/camera/rgb/image";
  std::string camera_info = "/camera/rgb/camera_info";
  std::string tf = "/tf";
  std::string wheel_ticks = "/joint_states";
  std::string odometry = "/odom";
  std::string pan_tilt_state = "/ptu/state";
  std::string pan_tilt_moving = "/ptu/moving";
  std::string drive_command = "/cmd_vel";
  std::string pan_tilt_command = "/ptu/cmd";
  std::string capture_request = "/camera/request";
  std::string exact_stamps = "/aimbot/stamp";
};

// The tf frames of T_base_camera.
inline constexpr const char* kBaseFrame = "base_link";
inline constexpr const char* kCameraOpticalFrame = "camera_optical_frame";

// One reading or command with the HAL clock when it passed the seam.
template <class T>
struct Received {
  hal::Stamp received_s = 0.0;
  T value{};
};

struct PanTiltCommand {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
};

// Each stream in bag order (received_s non-decreasing).
struct RobotBag {
  std::vector<Received<hal::LaserScan>> scans;
  std::vector<Received<hal::ImuSample>> imu;
  std::vector<Received<hal::RgbdFrame>> frames;  // depth + colour + camera_info + tf of one stamp
  std::vector<Received<hal::CameraIntrinsics>> camera_info;  // every /camera_info message
  std::vector<Received<hal::WheelTicks>> wheel_ticks;
  std::vector<Received<hal::Pose2>> odometry;
  std::vector<Received<hal::PanTiltState>> pan_tilt;
  std::vector<Received<hal::Twist2>> drive_commands;
  std::vector<Received<PanTiltCommand>> pan_tilt_commands;
  std::vector<hal::Stamp> capture_requests;  // received_s of each
  bool exact_stamps = false;  // had /aimbot/stamp: stamps are the recorded doubles
  std::size_t skipped_messages = 0;  // on other topics
};

// Reads a bag (layout above). Frames: each depth image joined with the colour
// image, camera_info and tf transform of the same header stamp (camera_info:
// else the newest before it). Laser ranges are kept as written (no REP-117
// normalisation: a recorded run replays what the robot saw).
// Throws InputError "FILE: what" when the file is not a readable bag (checked
// as read_rosbag_log does, before rosbag opens it), when a topic carries
// another type or definition, and "FILE: message K on TOPIC: what" for a
// message that does not fit (wrong encoding or size, joint names, non-finite
// stamps, a depth image without its colour image or transform, a /ptu/moving
// count that differs from /ptu/state's).
RobotBag read_robot_bag(const std::string& path, const RobotBagTopics& topics = {});

// True when the bag at `path` has any of the topics above besides /scan,
// /odom and /tf (which laser benchmark bags have too): then it is a robot
// recording, read by read_robot_bag, not a laser log. Reads only the
// connection records; InputError as read_robot_bag for an unreadable bag.
bool is_robot_bag(const std::string& path, const RobotBagTopics& topics = {});

}  // namespace aimbot::io
