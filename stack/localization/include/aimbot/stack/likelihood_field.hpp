// Likelihood-field range-finder model after S. Thrun, W. Burgard, D. Fox,
// "Probabilistic Robotics", MIT Press 2005, sec. 6.4 (table 6.3): each beam's
// endpoint is scored by its distance d to the nearest obstacle,
//   p(z_k | x, m) = z_hit * N(d; 0, sigma_hit^2) + z_rand / z_max,
// and beams are taken as independent (the scan's log-likelihood is the sum).
// The distance to the nearest occupied cell is precomputed for the whole map
// with an exact Euclidean distance transform: P. F. Felzenszwalb,
// D. P. Huttenlocher, "Distance Transforms of Sampled Functions", Theory of
// Computing 8(19), 2012 (lower envelope of parabolas, one pass over columns
// and one over rows, linear in the number of cells).
//
// Map: hal::OccupancyGrid (nav_msgs layout; the origin may be rotated).
// Cells >= occupied_threshold are obstacles, cells in [0, free_threshold] are
// free (where a robot may stand), -1 is unknown. Distances are between cell
// centres, in metres, clamped at max_distance_m.
// Unknown space: an endpoint in an unknown cell or off the map is scored as if
// max_distance_m from every obstacle, which leaves (almost) only the z_rand
// term: the map cannot explain such a reading, nor can it rule it out.
// Beams: NaN (dropout), +inf or >= range_max (no return; Thrun drops max-range
// readings for this model) and < range_min are skipped; of the others, those
// at up to max_beams evenly spaced indices are used (ROS amcl's subsampling).
// Frames: endpoints are moved into base_footprint with the laser's planar
// mount pose T_base_laser once per scan, then into the map per hypothesis.
// Failure: the constructor throws LogicError on an inconsistent grid or
// config; scoring never throws (a scan without usable beams has 0 endpoints
// and log-likelihood 0).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

// Defaults follow ROS amcl (laser_model_type likelihood_field).
struct LikelihoodFieldConfig {
  double z_hit = 0.95;           // laser_z_hit
  double z_rand = 0.05;          // laser_z_rand
  double sigma_hit_m = 0.2;      // laser_sigma_hit
  double max_distance_m = 2.0;   // laser_likelihood_max_dist
  int max_beams = 60;            // laser_max_beams is 30; 60 halves the spread for ~1 ms more
  int occupied_threshold = 65;   // map_server trinary: occupied_thresh 0.65
  int free_threshold = 25;       // free_thresh 0.196 -> 0..25
};

// The usable, subsampled beam endpoints of one scan, in base_footprint (m),
// and the log-likelihood of an endpoint by its squared distance in cells.
struct ScanEndpoints {
  std::vector<Eigen::Vector2d> points_base_m;
  std::vector<double> log_p_by_sq_cells;  // last entry: far / unknown / off map
};

class LikelihoodField {
 public:
  LikelihoodField(const hal::OccupancyGrid& map, const LikelihoodFieldConfig& config);

  // Endpoints of `scan` taken by a laser at T_base_laser (planar) in base_footprint.
  ScanEndpoints endpoints(const hal::LaserScan& scan, const hal::Pose2& T_base_laser) const;
  // sum_k log p(z_k | T_map_base, map) over the scan's endpoints.
  double log_likelihood(const ScanEndpoints& scan, const hal::Pose2& T_map_base) const;

  // Distance (m) from cell (col, row)'s centre to the nearest occupied cell's
  // centre, clamped to max_distance_m (also when the map has no obstacle).
  // Unknown cells give max_distance_m: that is how they are scored.
  double distance_m(int col, int row) const;
  // The cell holding map point (x, y), or nullopt off the map.
  std::optional<Eigen::Vector2i> cell_of(double x_m, double y_m) const;
  // Map point at grid coordinates (col, row) (cell units; +0.5 is a centre).
  Eigen::Vector2d map_point(double col, double row) const;
  // Row-major indices (row * width + col) of the free cells.
  const std::vector<int>& free_cells() const { return free_cells_; }
  const hal::OccupancyGrid& map() const { return map_; }
  const LikelihoodFieldConfig& config() const { return config_; }

 private:
  hal::OccupancyGrid map_;
  LikelihoodFieldConfig config_;
  std::uint32_t far_sq_cells_ = 0;      // squared distances above this are "far"
  std::vector<std::uint32_t> sq_cells_;  // per cell, capped at far_sq_cells_ + 1
  std::vector<int> free_cells_;
};

// Exact squared Euclidean distance transform of a binary grid (row-major,
// width x height, true = obstacle), in squared cells. Cells are width^2 +
// height^2 + 1 or more when the grid has no obstacle. Exposed for tests.
std::vector<double> squared_distance_transform(const std::vector<bool>& obstacle, int width, int height);

}  // namespace aimbot::stack
