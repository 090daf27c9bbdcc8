// ObstacleLayer: a planar LiDAR's marking and ray-traced clearing, as
// costmap_2d's ObstacleLayer (every beam cleared first, then marked, so that
// a beam grazing a neighbour's hit cell cannot erase it), with the REP-117
// reading conventions. Beams clear every cell they cross (Amanatides & Woo
// traversal) rather than costmap_2d's Bresenham line between cell centres,
// which can miss the cell an earlier beam marked and leave a ghost.
#include <cmath>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/costmap/layers.hpp"
#include "grid_ops.hpp"

namespace aimbot::stack::costmap {

namespace {

enum class Beam { kSkip, kHit, kNoReturn };

// REP-117: NaN invalid; -inf (too close) and finite readings under range_min
// carry no range; +inf and finite readings beyond range_max mean no return.
Beam classify(float r, const hal::LaserScan& scan) {
  if (std::isnan(r) || r == -std::numeric_limits<float>::infinity()) return Beam::kSkip;
  if (std::isinf(r)) return Beam::kNoReturn;
  if (r < scan.range_min_m) return Beam::kSkip;
  if (scan.range_max_m > 0.0f && r > scan.range_max_m) return Beam::kNoReturn;
  return Beam::kHit;
}

}  // namespace

ObstacleLayer::ObstacleLayer(const GridFrame& frame, const ObstacleLayerOptions& options)
    : options_(options), costs_(frame, kFreeSpace) {
  AIMBOT_CHECK(std::isfinite(options.mark_max_range_m) && options.mark_max_range_m >= 0.0, "mark_max_range_m must be >= 0");
  AIMBOT_CHECK(std::isfinite(options.clear_max_range_m) && options.clear_max_range_m >= 0.0, "clear_max_range_m must be >= 0");
}

void ObstacleLayer::add_scan(const hal::LaserScan& scan, const hal::Pose2& T_frame_laser) {
  const GridFrame& f = costs_.frame();
  if (f.size() == 0) return;
  const Eigen::Vector2d o(T_frame_laser.x_m, T_frame_laser.y_m);
  auto direction = [&](std::size_t i) {
    const double a = T_frame_laser.yaw_rad + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    return Eigen::Vector2d(std::cos(a), std::sin(a));
  };
  auto& cells = costs_.cells();
  auto clear = [&](std::size_t i) { cells[i] = kFreeSpace; };
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    const Beam b = classify(r, scan);
    if (b == Beam::kSkip) continue;
    const bool hit_in_reach = b == Beam::kHit && r <= options_.clear_max_range_m;
    const double len_m = hit_in_reach ? r : options_.clear_max_range_m;
    // A hit's own cell is the obstacle: clear up to just before it.
    detail::trace_segment(f, o, o + len_m * direction(i), hit_in_reach, clear);
  }
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (classify(r, scan) != Beam::kHit || r > options_.mark_max_range_m) continue;
    const Eigen::Vector2i c = f.cell_of(o + static_cast<double>(r) * direction(i));
    if (f.contains(c.x(), c.y())) costs_.at(c.x(), c.y()) = kLethalObstacle;
  }
}

void ObstacleLayer::clear() { std::fill(costs_.cells().begin(), costs_.cells().end(), kFreeSpace); }

void ObstacleLayer::clear_disc(const Eigen::Vector2d& center_m, double radius_m) {
  detail::for_cells_in_disc(costs_.frame(), center_m, radius_m, [&](std::size_t i) { costs_.cells()[i] = kFreeSpace; });
}

void ObstacleLayer::move_origin(const Eigen::Vector2d& new_origin_m) {
  GridFrame f = costs_.frame();
  const Eigen::Vector2i d = detail::shift_cells_to(f, new_origin_m);
  if (d == Eigen::Vector2i::Zero()) return;
  detail::shift_buffer(costs_.cells(), f.width, f.height, d.x(), d.y(), kFreeSpace);
  f.origin_m += f.resolution_m * d.cast<double>();
  // Costmap has no frame setter: a new one takes the shifted cells.
  Costmap moved(f, kFreeSpace);
  moved.cells().swap(costs_.cells());
  costs_ = std::move(moved);
}

void ObstacleLayer::reframe(const GridFrame& frame) {
  if (frame == costs_.frame()) return;
  Costmap regridded(frame, kFreeSpace);
  regridded.cells() = detail::regrid_buffer(costs_.cells(), costs_.frame(), frame, kFreeSpace);
  costs_ = std::move(regridded);
}

}  // namespace aimbot::stack::costmap
