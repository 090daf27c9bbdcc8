// Where the robot is, on its own sensors: one of wheel odometry, SLAM or AMCL
// (robot_config.hpp), behind one interface for the robot program.
// Frames (REP-105): odom (wheel odometry: smooth, drifts), map (SLAM's map,
// whose origin is the first scan's pose; or the saved map's frame for AMCL).
// T_map_base = T_map_odom * T_odom_base, with T_map_odom corrected at each
// scan from that scan's SLAM or AMCL pose. (The EKF that feeds SLAM and AMCL
// is not the odom frame: its yaw follows the magnetometer at 100 Hz, which
// would shake the map pose between scans.)
// With AMCL, each scan is also matched against the saved map's surfaces from
// AMCL's pose (correlative search + point-to-line refinement, the SLAM
// front end's matcher), and that match is the pose when it agrees with AMCL.
// Inputs in time order; never sees ground truth; never throws on data.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/amcl.hpp"
#include "aimbot/stack/correlative_matcher.hpp"
#include "aimbot/stack/mapping_pipeline.hpp"
#include "aimbot/stack/robot/robot_config.hpp"

namespace aimbot::stack::robot {

class Localizer {
 public:
  // `saved_map`: required for kAmcl (LogicError otherwise), ignored else.
  Localizer(const LocalizationOptions& options, const hal::Pose2& T_base_laser, const std::optional<hal::OccupancyGrid>& saved_map);

  // The base pose from wheel encoders (or a log's integrated odometry) in
  // its own frame.
  void add_odometry(const hal::Pose2& T_wheel_base, hal::Stamp stamp);
  void add_imu(const hal::ImuSample& sample);
  void add_scan(const hal::LaserScan& scan);
  void finish();

  LocalizationMode mode() const { return options_.mode; }
  hal::Pose2 T_odom_base() const { return wheel_; }
  hal::Pose2 T_map_base() const { return compose(T_map_odom_, T_odom_base()); }
  hal::Pose2 T_map_odom() const { return T_map_odom_; }
  // Safe to navigate on: AMCL's best hypothesis holds most of the weight and
  // is compact to within a few decimetres (a corridor spreads the cloud along
  // its axis without the robot being lost); for SLAM, false while it is lost
  // (GraphSlam::lost); always true for odometry.
  bool localized() const { return localized_; }
  // AMCL's own, stricter convergence (what scoring of global localization
  // uses); true for SLAM/odometry.
  bool converged() const { return converged_; }

  // Poses up to this stamp are vouched for: SLAM's newest scan that fitted
  // its map (a pose after it may still turn out to be a jump odometry did
  // not see); +inf for AMCL and odometry, which have no such check.
  hal::Stamp vouched_until_s() const;
  // SLAM: check the next scan against the map even if the robot stands.
  void check_soon();

  // kSlam: the keyframe map now (empty optional before the first keyframe).
  std::optional<hal::OccupancyGrid> slam_map() const;
  const MappingPipeline* pipeline() const { return pipeline_ ? &*pipeline_ : nullptr; }
  const Amcl* amcl() const { return amcl_ ? &*amcl_ : nullptr; }
  // Scans whose AMCL pose the map match refined, of those tried.
  std::size_t refined_scans() const { return refined_; }
  std::size_t refinements_tried() const { return refinements_tried_; }

 private:
  LocalizationOptions options_;
  std::optional<MappingPipeline> pipeline_;
  std::optional<Amcl> amcl_;
  std::optional<SubmapField> map_field_;  // the saved map's surfaces, for the refinement
  hal::Pose2 T_base_laser_;
  std::vector<Eigen::Vector2d> points_, no_returns_;
  std::size_t refined_ = 0, refinements_tried_ = 0;
  hal::Pose2 wheel_;
  bool have_wheel_ = false;
  hal::Pose2 T_map_odom_;
  bool localized_ = true, converged_ = true;
  int refinement_misses_ = 0, disagreements_ = 0;
};

}  // namespace aimbot::stack::robot
