// Log-odds occupancy grid that grows to fit what is inserted (Moravec &
// Elfes; Thrun et al., Probabilistic Robotics ch. 9). Used for submaps and
// for the final map. Cells are square, `resolution_m` wide, addressed by
// integer (ix, iy) with cell (ix, iy) covering [ix*res, (ix+1)*res).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

struct GridUpdate {
  float hit_log_odds = 0.85f;    // p = 0.70
  // Misses are weaker than hits: rays that graze a far wall cross its cells
  // before the hit, and must not erase it (Cartographer uses 0.55 / 0.49).
  float miss_log_odds = -0.2f;   // p = 0.45
  float min_log_odds = -4.0f;
  float max_log_odds = 4.0f;
};

class ProbabilityGrid {
 public:
  explicit ProbabilityGrid(double resolution_m, const GridUpdate& update = {});

  // One scan: the cells on each ray from origin to endpoint get a miss, the
  // endpoint's cell a hit. `no_return_ends` are ends of beams that returned
  // nothing: cleared, not marked hit, and only up to the first cell the grid
  // already believes occupied. All points in the grid's frame.
  // A scan that would grow the grid past kMaxCells, or with a point not
  // finite or beyond kMaxCoordinateM, is not inserted (false): a pose gone
  // wild must not take the memory or overflow the cell index.
  bool insert(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& hits,
              const std::vector<Eigen::Vector2d>& no_return_ends = {});
  static constexpr double kMaxCoordinateM = 1e6;
  static constexpr long long kMaxCells = 1LL << 27;  // about 580 m square at 5 cm

  double resolution_m() const { return resolution_m_; }
  bool empty() const { return width_ == 0; }
  // Log-odds of a cell; 0 (p = 0.5, unknown) outside the grid or unobserved.
  float log_odds(int ix, int iy) const;
  bool observed(int ix, int iy) const;
  // Mean of the hit points that fell in a cell (sub-cell accurate surface
  // position); false when no hit fell there.
  bool mean_hit(int ix, int iy, Eigen::Vector2d* mean) const;
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const;
  Eigen::Vector2i min_cell() const { return {x0_, y0_}; }
  Eigen::Vector2i size() const { return {width_, height_}; }
  // Heap bytes held.
  std::size_t memory_bytes() const {
    return log_odds_.capacity() * sizeof(float) + observed_.capacity() + last_update_.capacity() * sizeof(std::uint32_t) +
           hit_sum_.capacity() * sizeof(Eigen::Vector2f) + hit_count_.capacity() * sizeof(std::uint16_t);
  }

  // nav_msgs/OccupancyGrid: occupied (100) above p = 0.65, free (0) below
  // p = 0.35, unknown (-1) otherwise or unobserved.
  hal::OccupancyGrid to_occupancy_grid() const;

 private:
  void grow_to(int ix, int iy);
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy - y0_) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(ix - x0_);
  }
  void add(int ix, int iy, float delta);

  double resolution_m_;
  GridUpdate update_;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<float> log_odds_;
  std::vector<std::uint8_t> observed_;
  std::vector<std::uint32_t> last_update_;  // scan counter: one update per cell per scan
  std::vector<Eigen::Vector2f> hit_sum_;     // sum of hit points (relative to the cell corner)
  std::vector<std::uint16_t> hit_count_;
  std::uint32_t scan_counter_ = 0;
};

}  // namespace aimbot::stack
