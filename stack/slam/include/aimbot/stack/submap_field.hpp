// The matching field of a probability grid: per cell, the likelihood
// exp(-d^2 / (2 sigma^2)) of the distance d from the cell centre to the
// nearest surface element (0 beyond 3 sigma and outside), and which surface
// element that is.
//
// Storage is sparse: cells are kept in square tiles of kTileCells x kTileCells
// and only tiles within 3 sigma of a surface exist, so a field costs memory in
// proportion to the surfaces it holds, not to the area its grid's rays swept
// (most of a submap is free space or unknown, where the field is 0).
// Reading a cell with no tile gives 0 and no surface element.
//
// Frames: the grid's frame; cell (ix, iy) covers [ix*res, (ix+1)*res).
// Metres, radians. Never throws on data.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/probability_grid.hpp"

namespace aimbot::stack {

class SubmapField {
 public:
  static constexpr int kTileCells = 8;

  // Surface elements: the mean hit point of every cell whose log-odds exceed
  // `occupied_log_odds`, and the normal fitted to its neighbours.
  SubmapField(const ProbabilityGrid& grid, double sigma_m, float occupied_log_odds = 0.4f);
  // A coarser field whose cells hold the maximum of factor x factor cells, so
  // a coarse score bounds every fine score beneath it. It has likelihoods
  // only (no surface elements) and is stored densely over the box of its
  // non-zero cells: a wide search reads it most, and it has factor^2 fewer
  // cells.
  SubmapField max_pooled(int factor) const;

  double resolution_m() const { return resolution_m_; }
  float at(int ix, int iy) const {
    if (dense_) {
      const int x = ix - x0_, y = iy - y0_;
      if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
      return likelihood_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
    }
    const std::int32_t t = tile_at(ix, iy);
    if (t < 0) return 0.0f;
    return likelihood_[static_cast<std::size_t>(t) * kTileArea + in_tile(ix - x0_, iy - y0_)];
  }
  // out[k] += weight * at(ix0 + k, iy) for k in [0, count): the correlative
  // search's inner loop (weight: how many points fell in the cell), skipping
  // absent tiles.
  void accumulate_row(int ix0, int iy, int count, float* out, float weight = 1.0f) const {
    if (!dense_) return accumulate_row_tiled(ix0, iy, count, out, weight);
    // Inline: the wide search calls this per point and row.
    const int y = iy - y0_;
    if (y < 0 || y >= height_) return;
    const int base = ix0 - x0_;
    const int x_end = base + count < width_ ? base + count : width_;
    const float* row = &likelihood_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_)];
    for (int x = base > 0 ? base : 0; x < x_end; ++x) out[x - base] += weight * row[x];
  }
  // Bilinear distance (m) between cell-centre distances (from the
  // likelihood) and its gradient; max distance where there is no surface.
  // Diagnostics only: refinement uses nearest_surfel.
  double distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const;
  double max_distance_m() const { return max_distance_m_; }
  // Bounds in cells (x0, y0 inclusive; width x height).
  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Heap bytes held (tiles, tile index, surface elements).
  std::size_t memory_bytes() const;

  // The surface element nearest to a cell: the mean hit point of the nearest
  // occupied cell and the normal of the surface there (zero when too few
  // neighbours to fit one). Refinement measures point-to-line distances to it,
  // which is exact below the cell size (a distance field sampled at cell
  // centres is biased by up to half a cell).
  struct Surfel {
    Eigen::Vector2f point = Eigen::Vector2f::Zero();
    Eigen::Vector2f normal = Eigen::Vector2f::Zero();
    bool usable = true;
  };
  // nullptr where no surface element lies within 3 sigma.
  const Surfel* nearest_surfel(const Eigen::Vector2d& p) const;

 private:
  static constexpr int kTileArea = kTileCells * kTileCells;
  SubmapField() = default;
  static int in_tile(int x, int y) { return (y % kTileCells) * kTileCells + (x % kTileCells); }
  std::int32_t tile_at(int ix, int iy) const {
    const int x = ix - x0_, y = iy - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
    return tile_index_[static_cast<std::size_t>(y / kTileCells) * static_cast<std::size_t>(tiles_x_) +
                       static_cast<std::size_t>(x / kTileCells)];
  }
  // Index of the tile holding local cell (x, y), created (filled with
  // `fill`) when absent.
  std::int32_t tile_for(int x, int y, float fill);
  void accumulate_row_tiled(int ix0, int iy, int count, float* out, float weight) const;

  double resolution_m_ = 0.05;
  double sigma_m_ = 0.05;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  int tiles_x_ = 0, tiles_y_ = 0;
  double max_distance_m_ = 0.15;
  bool dense_ = false;                    // likelihood_ row-major over the bounds, no tiles
  std::vector<std::int32_t> tile_index_;  // per tile of the bounds: index, -1 absent
  std::vector<float> likelihood_;         // kTileArea per present tile
  std::vector<std::int32_t> nearest_;     // kTileArea per present tile: surfel, -1 none; empty when pooled
  std::vector<Surfel> surfels_;
};

}  // namespace aimbot::stack
