#include "ros2_link.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::tools {
namespace {

bool same_grid(const hal::OccupancyGrid& a, const hal::OccupancyGrid& b) {
  return a.width == b.width && a.height == b.height && a.resolution_m == b.resolution_m && a.origin.x_m == b.origin.x_m &&
         a.origin.y_m == b.origin.y_m && a.origin.yaw_rad == b.origin.yaw_rad && a.cells == b.cells;
}

}  // namespace

std::unique_ptr<Ros2Link> Ros2Link::start(const Scenario& sc, const hal::RobotDescription& robot, double stamp_offset_s) {
  if (!sc.ros2.enabled) return nullptr;
  hal::dds::Ros2BridgeOptions options = sc.ros2.bridge;
  options.stamp_offset_s = stamp_offset_s;
  return std::make_unique<Ros2Link>(options, robot, sc.ros2_goals());
}

double Ros2Link::wall_offset_s(hal::Stamp clock_now_s) {
  const double unix_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return unix_s - clock_now_s;
}

Ros2Link::Ros2Link(const hal::dds::Ros2BridgeOptions& options, const hal::RobotDescription& robot, bool accept_goals)
    : bridge_(hal::dds::Ros2Bridge::create(options)), accept_goals_(accept_goals) {
  laser_ = {options.base_frame, options.laser_frame, robot.T_footprint_laser()};
  std::fprintf(stderr, "ros2: on DDS domain %d%s%s; %s\n", options.domain_id, options.namespace_prefix.empty() ? "" : ", namespace ",
               options.namespace_prefix.c_str(),
               accept_goals ? "goal_pose sets the robot's navigation goal, cmd_vel drives it (teleop)"
                            : "the scenario's task drives (goal_pose and cmd_vel are ignored)");
}

Ros2Link::~Ros2Link() {
  std::fprintf(stderr,
               "ros2: published %llu scans, %llu maps; received %llu goal_pose (%llu applied), %llu cmd_vel (%llu applied); "
               "refused %llu goal_pose, %llu cmd_vel; %llu DDS write failures\n",
               static_cast<unsigned long long>(counts_.scans_published), static_cast<unsigned long long>(counts_.maps_published),
               static_cast<unsigned long long>(counts_.goals_received), static_cast<unsigned long long>(counts_.goals_applied),
               static_cast<unsigned long long>(counts_.cmd_vel_received), static_cast<unsigned long long>(counts_.cmd_vel_applied),
               static_cast<unsigned long long>(bridge_->rejected_goal_pose()),
               static_cast<unsigned long long>(bridge_->rejected_cmd_vel()), static_cast<unsigned long long>(bridge_->write_failures()));
}

void Ros2Link::tick(stack::robot::RobotProgram& program, hal::Stamp now_s) {
  if (!static_sent_) {
    bridge_->publish_tf_static(now_s, {laser_});
    static_sent_ = true;
  }
  const std::optional<hal::LaserScan>& scan = program.last_scan();
  if (scan && (!last_scan_s_ || scan->stamp > *last_scan_s_)) publish_scan_and_pose(program, *scan);
  maybe_publish_map(program, now_s);
  take_commands(program);
}

void Ros2Link::publish_scan_and_pose(const stack::robot::RobotProgram& program, const hal::LaserScan& scan) {
  bridge_->publish_scan(scan);
  ++counts_.scans_published;
  const hal::Pose2 T_odom_base = program.T_odom_base();
  const hal::Pose2 T_map_odom = hal::compose(program.T_map_base(), hal::inverse(T_odom_base));
  hal::Twist2 twist_base;
  if (last_scan_s_ && scan.stamp > *last_scan_s_) {
    const double dt_s = scan.stamp - *last_scan_s_;
    const hal::Pose2 step = hal::compose(hal::inverse(last_T_odom_base_), T_odom_base);  // in the previous base frame
    twist_base.linear_mps = step.x_m / dt_s;  // a planar base does not move sideways
    twist_base.angular_radps = std::remainder(step.yaw_rad, 2.0 * M_PI) / dt_s;
  }
  bridge_->publish_odometry(scan.stamp, T_odom_base, twist_base);
  bridge_->publish_tf(scan.stamp, T_map_odom, T_odom_base);
  last_scan_s_ = scan.stamp;
  last_T_odom_base_ = T_odom_base;
}

void Ros2Link::maybe_publish_map(const stack::robot::RobotProgram& program, hal::Stamp now_s) {
  if (now_s < next_map_check_s_) return;
  // Unchanged since the last look: the map is not built again to compare.
  const hal::Stamp refreshed_s = program.map_refreshed_s();
  if (map_refreshed_s_ && *map_refreshed_s_ == refreshed_s) return;
  next_map_check_s_ = now_s + kMapPeriodS;
  map_refreshed_s_ = refreshed_s;
  std::optional<hal::OccupancyGrid> map = program.current_map();
  if (!map || map->cells.empty() || (last_map_ && same_grid(*last_map_, *map))) return;
  bridge_->publish_map(now_s, *map);
  ++counts_.maps_published;
  last_map_ = std::move(map);
}

void Ros2Link::take_commands(stack::robot::RobotProgram& program) {
  if (const std::optional<hal::Twist2> twist = bridge_->take_cmd_vel()) {
    if (accept_goals_) {
      program.teleop(*twist);
      ++counts_.cmd_vel_applied;
    }
    if (counts_.cmd_vel_received++ == 0)
      std::fprintf(stderr, "ros2: cmd_vel received: %s\n",
                   accept_goals_ ? "driving (teleop)" : "ignored (the scenario's task drives)");
  }
  if (const std::optional<hal::Pose2> goal = bridge_->take_goal_pose()) {
    ++counts_.goals_received;
    if (accept_goals_) {
      program.navigate_to({*goal, true});
      ++counts_.goals_applied;
    }
    std::fprintf(stderr, "ros2: goal_pose x %.3f m, y %.3f m, yaw %.1f deg: %s\n", goal->x_m, goal->y_m, goal->yaw_rad * 180.0 / M_PI,
                 accept_goals_ ? "navigating" : "ignored (the scenario's task drives)");
  }
}

}  // namespace aimbot::tools
