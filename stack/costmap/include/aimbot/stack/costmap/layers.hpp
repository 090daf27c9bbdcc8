// Costmap layers (after ROS costmap_2d / Nav2): sensor layers that mark and
// clear obstacles, and the inflation that turns obstacles into costs for a
// circular footprint.
//
// Frames: every layer lives in one planar frame (map for the global costmap,
// odom for the local one) extended by z up with the floor at z = 0. Poses
// given to a layer are in that frame. Layers own their grids; nothing is
// shared between them.
// Failure: none on data (NaN / inf readings are skipped per REP-117); a
// LogicError for inconsistent options (checked in the constructors).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/costmap/costmap.hpp"

namespace aimbot::stack::costmap {

// Nav2's inflation: at distance d from the nearest lethal cell (centre to
// centre), cost = 254 at d = 0, 253 for d <= inscribed_radius_m, then
// 252 * exp(-cost_scaling_factor * (d - inscribed_radius_m)) up to
// inflation_radius_m, 0 beyond.
struct InflationOptions {
  double inscribed_radius_m = 0.30;
  double inflation_radius_m = 0.80;
  double cost_scaling_factor = 4.0;
};

// Reuses its buffers between calls (no allocation while the frame's size is
// unchanged). Exact Euclidean distances within inflation_radius_m.
class Inflator {
 public:
  explicit Inflator(const InflationOptions& options);
  // out := in where in is lethal; elsewhere max(in, inflation cost), except
  // that an unknown cell (255) stays unknown unless its inflation cost is
  // inscribed or lethal. `out` takes in's frame. in and out may not alias.
  void inflate(const Costmap& in, Costmap& out);
  const InflationOptions& options() const { return options_; }
  // The cost at distance d (m) from an obstacle, per the formula above.
  std::uint8_t cost_at_distance(double d_m) const;

 private:
  InflationOptions options_;
  // Scratch reused across calls (see inflation.cpp).
  std::vector<std::uint8_t> column_distance_;        // capped column distances, in cells
  std::vector<std::int16_t> distance_sq_;            // one row's g^2 and D^2, in cells^2
  std::vector<std::uint16_t> column_distance_wide_;  // the same when R^2 overflows int16
  std::vector<std::int32_t> distance_sq_wide_;
  std::vector<int> block_k_max_;                     // per block of a row
  std::vector<std::uint8_t> cost_row_;               // one row's inflation costs
  std::vector<std::uint8_t> cost_of_distance_sq_;    // LUT for lut_resolution_m_
  double lut_resolution_m_ = 0.0;
  int radius_cells_ = 0;  // R: the inflation radius in whole cells
};

// LiDAR obstacles with ray-traced clearing (costmap_2d's ObstacleLayer for a
// planar scanner): a beam's return marks its cell lethal when within
// mark_max_range_m; every beam clears the cells it crossed before its return
// (a no-return +inf beam clears up to clear_max_range_m; NaN beams nothing).
struct ObstacleLayerOptions {
  double mark_max_range_m = 8.0;
  double clear_max_range_m = 10.0;
};

class ObstacleLayer {
 public:
  ObstacleLayer(const GridFrame& frame, const ObstacleLayerOptions& options);
  void add_scan(const hal::LaserScan& scan, const hal::Pose2& T_frame_laser);
  // Forgets every obstacle (a recovery: "clear costmaps").
  void clear();
  // Forgets obstacles within radius of a point (clearing around the robot).
  void clear_disc(const Eigen::Vector2d& center_m, double radius_m);
  // Shifts the window by whole cells so that its origin becomes (about)
  // new_origin_m; cells that leave are forgotten, cells that enter are free.
  void move_origin(const Eigen::Vector2d& new_origin_m);
  // Re-grids the layer onto `frame` (same planar frame, any extent and
  // resolution; e.g. a SLAM map that grew): each new cell takes the state of
  // the old cell holding its centre; cells outside the old grid are free.
  void reframe(const GridFrame& frame);
  // kFreeSpace or kLethalObstacle per cell.
  const Costmap& costs() const { return costs_; }

 private:
  ObstacleLayerOptions options_;
  Costmap costs_;
};

// Depth-camera obstacles: pixels whose 3D point lies between min_height_m
// and max_height_m above the floor are projected down and marked (a table
// top the 2D LiDAR passes under becomes an obstacle); each ray clears the
// cells it crosses at a height within the same band before its hit (a ray to
// the floor behind an object-free area clears it). Marks older than decay_s
// are forgotten (0: kept until cleared). Invalid pixels (depth 0) neither
// mark nor clear. stride_px subsamples the image in both directions.
struct DepthLayerOptions {
  double min_height_m = 0.06;
  double max_height_m = 1.20;
  double max_range_m = 3.5;
  int stride_px = 2;
  double decay_s = 0.0;
};

class DepthLayer {
 public:
  DepthLayer(const GridFrame& frame, const DepthLayerOptions& options);
  // T_frame_optical: the camera's optical frame (z forward, x right, y down)
  // in the layer's frame at capture time.
  void add_frame(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_frame_optical);
  // Forgets marks older than decay_s at time now (no-op when decay_s is 0).
  void decay(hal::Stamp now);
  void clear();
  void clear_disc(const Eigen::Vector2d& center_m, double radius_m);
  void move_origin(const Eigen::Vector2d& new_origin_m);
  // As ObstacleLayer::reframe; marks keep their time stamps.
  void reframe(const GridFrame& frame);
  const Costmap& costs() const { return costs_; }

 private:
  DepthLayerOptions options_;
  Costmap costs_;
  std::vector<hal::Stamp> marked_at_;  // per cell; meaningful where lethal
  std::vector<float> longest_ray_;     // scratch: per azimuth bin, squared length and end (x, y)
  std::vector<std::uint32_t> marks_;   // scratch: cells hit this frame
  int bins_per_octant_ = 0;
};

}  // namespace aimbot::stack::costmap
