// Path following on the local costmap, at the control rate (20-50 Hz).
//
// Pure pursuit toward a look-ahead point on the path (R. C. Coulter, "Implementation
// of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01, 1992) at a
// regulated speed, checked on the local costmap; when its arc is blocked, a
// dynamic-window search (D. Fox, W. Burgard, S. Thrun, "The Dynamic Window
// Approach to Collision Avoidance", IEEE RAM 4(1), 1997): the twists (v, w)
// reachable within one control period under the acceleration limits are
// sampled; each is rolled out as a constant-twist arc over the horizon and is
// admissible only if the robot could still brake to a stop on it before the
// first cell of the inflated local costmap its centre may not enter. The
// admissible ones are scored by progress along the path, distance from it,
// heading toward the look-ahead point and clearance. The speed limit is
// regulated by clearance, path curvature and the distance to the goal (S.
// Macenski et al., "Regulated Pure Pursuit for Robot Path Tracking", Autonomous
// Robots 47, 2023). The base turns in place when the path heads far off and
// aligns to the goal's yaw at the end.
//
// Frames: the path and T_map_base are in the map frame (path geometry); the
// local costmap and T_odom_base in odom (collisions). Both poses are of the
// same instant. Units: m, rad, s. Never throws on data.
#pragma once

#include <optional>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"
#include "aimbot/stack/navigation/path.hpp"

namespace aimbot::stack::navigation {

struct ControllerOptions {
  double control_period_s = 0.05;
  double max_linear_mps = 0.5;
  double max_angular_radps = 1.0;          // below the base's limit: fast turns cost localization
  double max_linear_accel_mps2 = 0.8;
  double max_angular_accel_radps2 = 2.5;
  double brake_decel_mps2 = 0.8;           // assumed when checking that a stop is possible
  double horizon_s = 1.5;
  double rollout_step_s = 0.1;
  int linear_samples = 7;
  int angular_samples = 15;
  double lookahead_m = 0.6;
  double rotate_in_place_rad = 0.6;        // heading error to the look-ahead point that turns in place
  double slow_cost = 120.0;                // local cost (0..252) at which the speed limit is halved
  double min_turn_radius_m = 0.6;          // below: speed scaled down with the path's radius
  double approach_gain_per_s = 1.2;        // v <= gain * distance to the goal
  double xy_tolerance_m = 0.025;     // once inside, aligning holds until 4x this (estimate jitter)
  double yaw_tolerance_rad = 0.03;
  // Score weights (per metre of progress, metre off the path, radian, unit cost).
  double w_progress = 4.0;
  double w_path_distance = 3.0;
  double w_heading = 0.6;
  double w_obstacle = 1.5;
};

enum class ControlStatus { kFollowing, kTurning, kAligning, kArrived, kBlocked };
const char* to_string(ControlStatus status);

struct ControlCommand {
  hal::Twist2 twist;
  ControlStatus status = ControlStatus::kFollowing;
  double remaining_m = 0.0;  // path left from the robot's nearest point
};

class Controller {
 public:
  explicit Controller(const ControllerOptions& options);
  const ControllerOptions& options() const { return options_; }

  // A new path (map frame) ending at the goal; goal_yaw_rad in the map frame
  // when the goal has a heading. Resets the progress along the path.
  void set_path(Path path_map, std::optional<double> goal_yaw_rad);
  bool has_path() const { return path_.size() >= 2 || (path_.size() == 1 && goal_yaw_); }
  const Path& path() const { return path_; }
  // The segment the base is on (progress along the path).
  std::size_t progress_segment() const { return progress_segment_; }
  void clear();

  // One control period. `current` is the twist the base is executing (the
  // last command); the result respects the acceleration limits from it.
  ControlCommand step(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, const hal::Twist2& current,
                      const costmap::Costmap& local_inflated);

  // Distance (m) the base can travel on the arc (v, w) from T_odom_base before
  // its centre reaches a cell it may not enter, up to the horizon's length
  // (infinite when nothing is met). Exposed for recoveries and tests.
  double free_distance(const hal::Pose2& T_odom_base, double v_mps, double w_radps, const costmap::Costmap& local) const;

 private:
  struct Rollout;
  ControlCommand align(const hal::Pose2& T_map_base, const hal::Twist2& current, double yaw_goal) const;
  hal::Twist2 turn_toward(double heading_error_rad, const hal::Twist2& current) const;
  Eigen::Vector2d pursuit_carrot(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, const PathPoint& nearest, double remaining_m,
                                 const costmap::Costmap& local) const;
  double speed_limit(const hal::Pose2& T_map_base, const PathPoint& nearest, double remaining_m, std::uint8_t cost_here) const;
  Rollout roll_out(const hal::Pose2& T_map_base, const hal::Pose2& T_odom_base, double v, double w,
                   const costmap::Costmap& local, double remaining_m) const;

  ControllerOptions options_;
  Path path_;
  std::optional<double> goal_yaw_;
  std::size_t progress_segment_ = 0;
  bool aligning_ = false;
};

}  // namespace aimbot::stack::navigation
