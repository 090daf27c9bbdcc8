// The robot program's configuration: which localization it runs, its
// costmaps, navigation, scan saving and rates. Plain values; the YAML reader
// (robot_config_yaml.hpp) checks every key.
#pragma once

#include <string>

#include "aimbot/stack/amcl.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"
#include "aimbot/stack/mapping_pipeline.hpp"
#include "aimbot/stack/navigation/navigator.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"

namespace aimbot::stack::robot {

// kOdometry: wheel odometry is the pose (map = odom). kSlam: the mapping
// pipeline (scan matcher + EKF + graph SLAM) builds the map it localizes in.
// kAmcl: AMCL in a saved map, fed by the EKF or by wheel odometry.
enum class LocalizationMode { kOdometry, kSlam, kAmcl };
enum class AmclFeed { kEkf, kOdometry };
const char* to_string(LocalizationMode mode);

struct LocalizationOptions {
  LocalizationMode mode = LocalizationMode::kOdometry;
  MappingPipelineOptions mapping;  // kSlam; kAmcl uses its EKF (run_slam off)
  AmclConfig amcl;
  AmclFeed amcl_feed = AmclFeed::kEkf;
  bool global_start = false;       // AMCL: unknown start (uniform over free cells)
  hal::Pose2 initial_pose;         // AMCL: the start in the map frame (when known)
  double initial_sigma_xy_m = 0.05, initial_sigma_yaw_rad = 0.03;
  double map_refresh_period_s = 2.0;  // kSlam: SLAM map -> global costmap
  // AMCL's cloud wider than this (largest axis, yaw) counts as lost.
  double lost_xy_std_m = 0.4;
  double lost_yaw_std_rad = 0.15;
  // kAmcl: each scan matched against the saved map from the current
  // estimate (the particle cloud's mean wanders by centimetres and degrees);
  // a match that moves the estimate by at most the correction bounds is the
  // pose; AMCL takes over when it disagrees by more than the reset bounds.
  bool map_refinement = true;
  double refinement_max_correction_m = 0.05;
  double refinement_max_correction_rad = 0.035;
  double refinement_reset_m = 0.25;
  double refinement_reset_rad = 0.17;
  double refinement_min_score = 0.5;
};

// Camera frames saved as scans (pc_<UTC>.pcd, VIEWPOINT = the camera pose
// estimate in the map frame), for the reconstruction.
enum class ScanSaving { kOff, kEveryFrame, kRequested };
struct ScanSavingOptions {
  ScanSaving mode = ScanSaving::kOff;
  std::string folder;              // set by the composition root
  double epoch_unix_s = 0.0;       // UTC of stamp 0, for the file names
  DepthSmoothing depth_smoothing;
};

struct RobotConfig {
  LocalizationOptions localization;
  costmap::CostmapOptions costmap;
  navigation::NavigatorOptions navigation;
  ScanSavingOptions scans;
  // Where a mission keeps its checkpoint (checkpoint.hpp); empty: none. Set
  // by the composition root.
  std::string checkpoint_folder;
  bool drive = true;                   // false: never command the base or the PTU (a harness or a log drives)
  double control_period_s = 0.05;      // navigator + controller (20 Hz)
  double global_costmap_period_s = 1.0;
  double sensor_timeout_s = 0.5;       // no LiDAR scan this long: stop
  double navigation_tilt_rad = 0.44;   // camera looks down ahead while driving (depth layer)
  double look_ahead_m = 1.5;           // ... toward the path this far ahead
  double look_ahead_max_pan_rad = 1.05;
  double map_padding_m = 3.0;          // unknown margin around a growing map for planning
  // SLAM lost with no drive under way (the navigator turns a lost robot it
  // is driving): turn in place at this rate so new views can place it again.
  double lost_turn_rate_radps = 0.4;
};

}  // namespace aimbot::stack::robot
