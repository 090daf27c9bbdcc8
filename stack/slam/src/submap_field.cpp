#include "aimbot/stack/submap_field.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace aimbot::stack {

std::int32_t SubmapField::tile_for(int x, int y, float fill) {
  std::int32_t& t = tile_index_[static_cast<std::size_t>(y / kTileCells) * static_cast<std::size_t>(tiles_x_) +
                                static_cast<std::size_t>(x / kTileCells)];
  if (t < 0) {
    t = static_cast<std::int32_t>(likelihood_.size() / kTileArea);
    likelihood_.resize(likelihood_.size() + kTileArea, fill);
    if (!surfels_.empty()) nearest_.resize(nearest_.size() + kTileArea, -1);
  }
  return t;
}

SubmapField::SubmapField(const ProbabilityGrid& grid, double sigma_m, float occupied_log_odds)
    : resolution_m_(grid.resolution_m()), sigma_m_(sigma_m), max_distance_m_(3.0 * sigma_m) {
  if (grid.empty()) return;
  const int r = static_cast<int>(std::ceil(max_distance_m_ / resolution_m_));
  x0_ = grid.min_cell().x() - r;
  y0_ = grid.min_cell().y() - r;
  width_ = grid.size().x() + 2 * r;
  height_ = grid.size().y() + 2 * r;
  tiles_x_ = (width_ + kTileCells - 1) / kTileCells;
  tiles_y_ = (height_ + kTileCells - 1) / kTileCells;
  tile_index_.assign(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_), -1);
  // Surface elements: the mean hit of every occupied cell.
  std::vector<Eigen::Vector2i> surfel_cell;
  for (int iy = grid.min_cell().y(); iy < grid.min_cell().y() + grid.size().y(); ++iy)
    for (int ix = grid.min_cell().x(); ix < grid.min_cell().x() + grid.size().x(); ++ix) {
      if (grid.log_odds(ix, iy) <= occupied_log_odds) continue;
      Eigen::Vector2d m;
      if (!grid.mean_hit(ix, iy, &m)) m = Eigen::Vector2d((ix + 0.5) * resolution_m_, (iy + 0.5) * resolution_m_);
      surfels_.push_back({m.cast<float>(), Eigen::Vector2f::Zero()});
      surfel_cell.emplace_back(ix, iy);
    }
  // Index of surfels by cell for the normal fit (temporary, dense over the
  // grid: freed before the field is used).
  std::vector<std::int32_t> by_cell(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), -1);
  for (std::size_t k = 0; k < surfels_.size(); ++k)
    by_cell[static_cast<std::size_t>(surfel_cell[k].y() - y0_) * width_ + (surfel_cell[k].x() - x0_)] = static_cast<std::int32_t>(k);
  for (std::size_t k = 0; k < surfels_.size(); ++k) {
    // Normal from the surfels within two cells (PCA); none at corners and clutter.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    int n = 0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = surfel_cell[k].x() + dx - x0_, y = surfel_cell[k].y() + dy - y0_;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        const std::int32_t j = by_cell[static_cast<std::size_t>(y) * width_ + x];
        if (j < 0) continue;
        const Eigen::Vector2d q = surfels_[static_cast<std::size_t>(j)].point.cast<double>();
        mean += q;
        cov += q * q.transpose();
        ++n;
      }
    // Too few neighbours (the ragged end of what a scan reached, a lone
    // reading): no surface to match against, or it would fake a feature.
    if (n < 3) {
      surfels_[k].usable = false;
      continue;
    }
    mean /= n;
    cov = cov / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (eig.eigenvalues()(0) > 0.1 * eig.eigenvalues()(1)) continue;  // not a line: a corner (point to point)
    surfels_[k].normal = eig.eigenvectors().col(0).cast<float>();
  }
  by_cell = {};
  // Distances from every cell centre to the nearest surfel within the radius,
  // held in the likelihood tiles until converted below; only the tiles a
  // surfel's radius touches are created.
  for (std::size_t k = 0; k < surfels_.size(); ++k) {
    const Eigen::Vector2i c = surfel_cell[k];
    const Eigen::Vector2f m = surfels_[k].point;
    for (int dy = -r; dy <= r; ++dy) {
      const int y = c.y() + dy - y0_;
      for (int dx = -r; dx <= r; ++dx) {
        const int x = c.x() + dx - x0_;
        const std::size_t f = static_cast<std::size_t>(tile_for(x, y, static_cast<float>(max_distance_m_))) * kTileArea +
                              static_cast<std::size_t>(in_tile(x, y));
        const Eigen::Vector2f centre(static_cast<float>((c.x() + dx + 0.5) * resolution_m_),
                                     static_cast<float>((c.y() + dy + 0.5) * resolution_m_));
        const float d = (centre - m).norm();
        if (d < likelihood_[f]) {
          likelihood_[f] = d;
          nearest_[f] = static_cast<std::int32_t>(k);
        }
      }
    }
  }
  const double inv = 1.0 / (2.0 * sigma_m * sigma_m);
  for (float& v : likelihood_) {
    const float d = v;
    v = d >= max_distance_m_ ? 0.0f : static_cast<float>(std::exp(-d * d * inv));
  }
  // Tiles were appended as found: return the growth slack.
  likelihood_.shrink_to_fit();
  nearest_.shrink_to_fit();
  surfels_.shrink_to_fit();
}

SubmapField SubmapField::max_pooled(int factor) const {
  SubmapField c;
  c.resolution_m_ = resolution_m_ * factor;
  c.sigma_m_ = sigma_m_;
  c.max_distance_m_ = max_distance_m_;
  c.dense_ = true;
  auto fdiv = [factor](int a) { return a >= 0 ? a / factor : -((-a + factor - 1) / factor); };
  // Bounds: the pooled cells of the non-zero fine cells (all else is 0).
  auto for_each_nonzero = [&](auto&& f) {
    for (int ty = 0; ty < tiles_y_; ++ty)
      for (int tx = 0; tx < tiles_x_; ++tx) {
        const std::int32_t t = tile_index_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
        if (t < 0) continue;
        for (int y = ty * kTileCells; y < std::min(height_, (ty + 1) * kTileCells); ++y)
          for (int x = tx * kTileCells; x < std::min(width_, (tx + 1) * kTileCells); ++x) {
            const float v = likelihood_[static_cast<std::size_t>(t) * kTileArea + in_tile(x, y)];
            if (v > 0.0f) f(fdiv(x + x0_), fdiv(y + y0_), v);
          }
      }
  };
  int lo_x = 0, lo_y = 0, hi_x = -1, hi_y = -1;
  for_each_nonzero([&](int cx, int cy, float) {
    if (hi_x < lo_x) { lo_x = hi_x = cx; lo_y = hi_y = cy; }
    lo_x = std::min(lo_x, cx); hi_x = std::max(hi_x, cx);
    lo_y = std::min(lo_y, cy); hi_y = std::max(hi_y, cy);
  });
  if (hi_x < lo_x) return c;
  c.x0_ = lo_x;
  c.y0_ = lo_y;
  c.width_ = hi_x - lo_x + 1;
  c.height_ = hi_y - lo_y + 1;
  c.likelihood_.assign(static_cast<std::size_t>(c.width_) * static_cast<std::size_t>(c.height_), 0.0f);
  for_each_nonzero([&](int cx, int cy, float v) {
    float& dst = c.likelihood_[static_cast<std::size_t>(cy - c.y0_) * c.width_ + (cx - c.x0_)];
    dst = std::max(dst, v);
  });
  return c;
}

void SubmapField::accumulate_row_tiled(int ix0, int iy, int count, float* out, float weight) const {
  const int y = iy - y0_;
  if (y < 0 || y >= height_) return;
  const int base = ix0 - x0_;
  const int x_end = std::min(base + count, width_);
  const std::size_t tile_row = static_cast<std::size_t>(y / kTileCells) * static_cast<std::size_t>(tiles_x_);
  const int row_offset = (y % kTileCells) * kTileCells;
  // x is never negative here: unsigned shifts and masks, no divisions.
  for (unsigned x = static_cast<unsigned>(std::max(base, 0)); static_cast<int>(x) < x_end;) {
    const unsigned tx = x / kTileCells;
    const unsigned tile_end = std::min((tx + 1) * kTileCells, static_cast<unsigned>(x_end));
    const std::int32_t t = tile_index_[tile_row + tx];
    if (t < 0) {
      x = tile_end;
      continue;
    }
    // One contiguous run per tile (vectorised).
    const float* src = &likelihood_[static_cast<std::size_t>(t) * kTileArea + static_cast<std::size_t>(row_offset) +
                                    (x - tx * kTileCells)];
    float* dst = out + (static_cast<int>(x) - base);
    const unsigned run = tile_end - x;
    for (unsigned k = 0; k < run; ++k) dst[k] += weight * src[k];
    x = tile_end;
  }
}

const SubmapField::Surfel* SubmapField::nearest_surfel(const Eigen::Vector2d& p) const {
  if (nearest_.empty()) return nullptr;
  const int ix = static_cast<int>(std::floor(p.x() / resolution_m_)), iy = static_cast<int>(std::floor(p.y() / resolution_m_));
  const std::int32_t t = tile_at(ix, iy);
  if (t < 0) return nullptr;
  const std::int32_t k = nearest_[static_cast<std::size_t>(t) * kTileArea + in_tile(ix - x0_, iy - y0_)];
  return k < 0 ? nullptr : &surfels_[static_cast<std::size_t>(k)];
}

double SubmapField::distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  // Cell centres sit at (i + 0.5) * res; the likelihood inverts to the distance.
  const double gx = p.x() / resolution_m_ - 0.5, gy = p.y() / resolution_m_ - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  const double fx = gx - ix, fy = gy - iy;
  auto d = [&](int x, int y) {
    const float l = at(x, y);
    return l > 0.0f ? std::min(max_distance_m_, sigma_m_ * std::sqrt(-2.0 * std::log(static_cast<double>(l)))) : max_distance_m_;
  };
  const double d00 = d(ix, iy), d10 = d(ix + 1, iy), d01 = d(ix, iy + 1), d11 = d(ix + 1, iy + 1);
  if (gradient) {
    gradient->x() = ((d10 - d00) * (1 - fy) + (d11 - d01) * fy) / resolution_m_;
    gradient->y() = ((d01 - d00) * (1 - fx) + (d11 - d10) * fx) / resolution_m_;
  }
  return (d00 * (1 - fx) + d10 * fx) * (1 - fy) + (d01 * (1 - fx) + d11 * fx) * fy;
}

std::size_t SubmapField::memory_bytes() const {
  return tile_index_.capacity() * sizeof(std::int32_t) + likelihood_.capacity() * sizeof(float) +
         nearest_.capacity() * sizeof(std::int32_t) + surfels_.capacity() * sizeof(Surfel);
}

}  // namespace aimbot::stack
