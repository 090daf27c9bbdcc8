// Log-odds occupancy grid that grows to fit what is inserted (Moravec &
// Elfes; Thrun et al., Probabilistic Robotics ch. 9). Used for submaps and
// for the final map. Cells are square, `resolution_m` wide, addressed by
// integer (ix, iy) with cell (ix, iy) covering [ix*res, (ix+1)*res).
// Storage is tiled: square tiles of kTileCells cells exist only where a ray
// or hit reached, so memory follows the area observed, not its bounding box
// (a building's map, a submap's long rays), and growing never copies cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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
  // keep_hit_means: also keep each cell's mean hit point (for mean_hit(),
  // the matching fields' surfaces); a map for output does without.
  explicit ProbabilityGrid(double resolution_m, const GridUpdate& update = {}, bool keep_hit_means = true);
  ~ProbabilityGrid();
  ProbabilityGrid(ProbabilityGrid&&) noexcept;
  ProbabilityGrid& operator=(ProbabilityGrid&&) noexcept;
  static constexpr int kTileCells = 32;

  // One scan: the cells on each ray from origin to endpoint get a miss, the
  // endpoint's cell a hit. `no_return_ends` are ends of beams that returned
  // nothing: cleared, not marked hit, and only up to the first cell the grid
  // already believes occupied. All points in the grid's frame.
  // A scan that would grow the grid's bounds past kMaxCells, or with a point
  // not finite or beyond kMaxCoordinateM, is not inserted (false): a pose
  // gone wild must not take the memory or overflow the cell index.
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
  // The grid's bounds in cells: everything inserted plus the margin it grew
  // by (64 cells), as a dense grid would hold them; tiles exist inside only
  // where something was inserted.
  Eigen::Vector2i min_cell() const { return {x0_, y0_}; }
  Eigen::Vector2i size() const { return {width_, height_}; }
  // Heap bytes held.
  std::size_t memory_bytes() const;

  // nav_msgs/OccupancyGrid: occupied (100) above p = 0.65, free (0) below
  // p = 0.35, unknown (-1) otherwise or unobserved.
  hal::OccupancyGrid to_occupancy_grid() const;

 private:
  static constexpr int kTileArea = kTileCells * kTileCells;
  // Tile coordinates of a cell (floor division: C++20 shifts are arithmetic).
  static int tile_coord(int i) { return i >> 5; }
  static_assert(kTileCells == 32, "tile_coord shifts by log2(kTileCells)");
  // One tile's cells, row-major, allocated on its own: growing the grid
  // never copies or reallocates cells.
  struct Tile;
  static int in_tile(int ix, int iy) { return (iy & (kTileCells - 1)) * kTileCells + (ix & (kTileCells - 1)); }
  const Tile* tile(int ix, int iy) const;  // nullptr where absent
  Tile& tile_or_add(int ix, int iy);       // bounds already cover it
  // Grows the bounds to hold cell (ix, iy) (with a margin, so a moving robot
  // does not regrow every scan) and the tile index to cover them.
  void grow_to(int ix, int iy);
  void cover_tiles(int tx_lo, int ty_lo, int tx_hi, int ty_hi);
  void add(Tile& t, int i, float delta);

  double resolution_m_;
  GridUpdate update_;
  bool keep_hit_means_;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  int tx0_ = 0, ty0_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::int32_t> tile_index_;  // per tile of the bounds: index into tiles_, -1 absent
  std::vector<std::unique_ptr<Tile>> tiles_;
  std::uint32_t scan_counter_ = 0;
};

}  // namespace aimbot::stack
