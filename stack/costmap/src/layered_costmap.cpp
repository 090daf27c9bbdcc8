// GlobalCostmap and LocalCostmap: the layers combined (cell-wise maximum,
// a sensor layer's lethal overriding unknown) and inflated.
#include "aimbot/stack/costmap/layered_costmap.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::costmap {

namespace {

// combined := lethal where the sensor layer is; elsewhere unchanged (the
// sensor layers hold only free and lethal, and max(c, free) = c).
void overlay_lethal(const Costmap& sensor, Costmap& combined) {
  AIMBOT_DEBUG_ASSERT(sensor.frame() == combined.frame());
  const std::uint8_t* s = sensor.cells().data();
  std::uint8_t* c = combined.cells().data();
  const std::size_t n = combined.cells().size();
  for (std::size_t i = 0; i < n; ++i) c[i] = s[i] == kLethalObstacle ? kLethalObstacle : c[i];
}

GridFrame local_frame(const CostmapOptions& o) {
  AIMBOT_CHECK(std::isfinite(o.resolution_m) && o.resolution_m > 0.0, "costmap resolution_m must be > 0");
  AIMBOT_CHECK(std::isfinite(o.local_size_m) && o.local_size_m >= o.resolution_m, "local_size_m must be >= resolution_m");
  GridFrame f;
  f.width = f.height = static_cast<int>(std::lround(o.local_size_m / o.resolution_m));
  f.resolution_m = o.resolution_m;
  f.origin_m = Eigen::Vector2d::Constant(-0.5 * f.width * f.resolution_m);
  return f;
}

}  // namespace

namespace {

InflationOptions with_margin(InflationOptions o, double margin_m) {
  o.inscribed_radius_m += margin_m;
  o.inflation_radius_m += margin_m;
  return o;
}

}  // namespace

GlobalCostmap::GlobalCostmap(const CostmapOptions& options)
    : options_(options), inflator_(with_margin(options.inflation, options.global_margin_m)) {}

void GlobalCostmap::set_static_map(const hal::OccupancyGrid& map) {
  static_ = costmap_from_occupancy(map);
  const GridFrame& f = static_.frame();
  // reframe() is a no-op for the same frame and carries cells over otherwise.
  if (options_.use_lidar) {
    if (lidar_) lidar_->reframe(f);
    else lidar_.emplace(f, options_.lidar);
  }
  if (options_.use_depth) {
    if (depth_) depth_->reframe(f);
    else depth_.emplace(f, options_.depth);
  }
}

void GlobalCostmap::add_scan(const hal::LaserScan& scan, const hal::Pose2& T_map_laser) {
  if (lidar_) lidar_->add_scan(scan, T_map_laser);
}

void GlobalCostmap::add_depth(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_map_optical, hal::Stamp now) {
  now_ = std::max(now_, now);
  if (depth_) depth_->add_frame(frame, T_map_optical);
}

void GlobalCostmap::clear_obstacles() {
  if (lidar_) lidar_->clear();
  if (depth_) depth_->clear();
}

void GlobalCostmap::update() {
  if (!has_map()) return;
  combined_ = static_;  // copy assignment reuses combined_'s storage
  if (lidar_) overlay_lethal(lidar_->costs(), combined_);
  if (depth_) {
    depth_->decay(now_);
    overlay_lethal(depth_->costs(), combined_);
  }
  inflator_.inflate(combined_, inflated_);
}

LocalCostmap::LocalCostmap(const CostmapOptions& options)
    : options_(options),
      frame_(local_frame(options)),
      lidar_(frame_, options.lidar),
      depth_(frame_, options.depth),
      inflator_(options.inflation) {}

void LocalCostmap::recenter(const Eigen::Vector2d& robot_odom_m) {
  const Eigen::Vector2d origin = robot_odom_m - Eigen::Vector2d::Constant(0.5 * frame_.width * frame_.resolution_m);
  lidar_.move_origin(origin);
  depth_.move_origin(origin);
  frame_ = lidar_.costs().frame();
  AIMBOT_DEBUG_ASSERT(depth_.costs().frame() == frame_);
}

void LocalCostmap::add_scan(const hal::LaserScan& scan, const hal::Pose2& T_odom_laser) {
  if (options_.use_lidar) lidar_.add_scan(scan, T_odom_laser);
}

void LocalCostmap::add_depth(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_odom_optical, hal::Stamp now) {
  now_ = std::max(now_, now);
  if (options_.use_depth) depth_.add_frame(frame, T_odom_optical);
}

void LocalCostmap::clear_obstacles() {
  lidar_.clear();
  depth_.clear();
}

void LocalCostmap::clear_disc(const Eigen::Vector2d& center_m, double radius_m) {
  lidar_.clear_disc(center_m, radius_m);
  depth_.clear_disc(center_m, radius_m);
}

void LocalCostmap::update() {
  depth_.decay(now_);
  combined_ = lidar_.costs();  // copy assignment reuses combined_'s storage
  overlay_lethal(depth_.costs(), combined_);
  inflator_.inflate(combined_, inflated_);
}

}  // namespace aimbot::stack::costmap
