// DepthLayer: depth-camera obstacles projected onto the plane, with clearing
// along each ray's ground projection (Nav2's ObstacleLayer fed a point cloud,
// with its min/max obstacle height, and its clear-then-mark order so that a
// ray passing over a cell another ray hit in the same frame cannot erase it).
//
// Clearing, per ray from the camera o to its point p: the cells crossed by
// the ground projection of the part of o -> p that lies in the height band
// and within max_range_m. A ray ending below the band (the floor) clears up
// to its point. Obstacle hits are marked after all clearing, which is the
// same as stopping each ray before its hit cell.
//
// Cost: rays share cells. When the camera is inside the band (the usual
// case), every ray's cleared part starts at o, so among rays of one
// direction only the longest matters. Rays are binned by azimuth (bins
// narrower than kLateralSlackCells cells at max_range_m) and only each bin's
// longest ray is traced: a shorter ray of the bin deviates from that line by
// less than the slack. Otherwise each ray is traced on its own.
#include <algorithm>
#include <cmath>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/costmap/layers.hpp"
#include "grid_ops.hpp"

namespace aimbot::stack::costmap {

namespace {

constexpr double kLateralSlackCells = 1.0 / 16.0;

// The azimuth bin of a non-zero horizontal direction: its octant, then the
// ratio of its smaller to larger component cut into n equal steps. A step of
// the ratio r spans at most 1/n rad (d atan(r) / dr <= 1), without atan2.
inline int azimuth_bin(float dx, float dy, int n) {
  const float ax = std::abs(dx), ay = std::abs(dy);
  const bool steep = ay > ax;
  const float r = steep ? ax / ay : ay / ax;
  const int octant = (dx < 0.0f ? 4 : 0) + (dy < 0.0f ? 2 : 0) + (steep ? 1 : 0);
  return octant * n + std::min(n - 1, static_cast<int>(r * static_cast<float>(n)));
}

// floor() without the libm call it is under plain SSE2 (no roundss).
inline int floor_int(float f) {
  const int i = static_cast<int>(f);  // truncates toward zero
  return i - static_cast<int>(f < static_cast<float>(i));
}

// The height band and range, in the frame's floats.
struct Band {
  float min_h, max_h, max_r, max_r2;
};

// The cleared part [t0, t1] of the ray o + t (p - o) (empty unless t0 < t1):
// where its height oz + t (h - oz) is in the band, extended to the point for
// a ray that ends below the band (the floor), and within max_range_m.
inline void cleared_part(const Band& b, float oz, float h, float range2, float& t0, float& t1) {
  t0 = 0.0f;
  t1 = 1.0f;
  if (h > b.max_h) t1 = oz < b.max_h ? (b.max_h - oz) / (h - oz) : 0.0f;  // leaves the band upwards
  if (oz > b.max_h) t0 = h < b.max_h ? (oz - b.max_h) / (oz - h) : 2.0f;  // enters it downwards
  if (oz < b.min_h) t0 = h > b.min_h ? (b.min_h - oz) / (h - oz) : 2.0f;  // enters it upwards
  if (range2 > b.max_r2) t1 = std::min(t1, b.max_r / std::sqrt(range2));
}

// Per azimuth bin, the end (relative to the camera) of the longest cleared
// part seen; views the layer's scratch (3 floats per bin).
struct LongestRays {
  float* len2;
  float* x;
  float* y;
  int bins_per_octant;
  LongestRays(std::vector<float>& scratch, int per_octant)
      : len2(scratch.data()), x(len2 + 8 * per_octant), y(x + 8 * per_octant), bins_per_octant(per_octant) {
    std::fill(len2, len2 + 8 * per_octant, 0.0f);
  }
  void offer(float ex, float ey) {
    const float l2 = ex * ex + ey * ey;
    if (!(l2 > 0.0f)) return;
    const int bin = azimuth_bin(ex, ey, bins_per_octant);
    if (l2 <= len2[bin]) return;
    len2[bin] = l2;
    x[bin] = ex;
    y[bin] = ey;
  }
  template <typename F>
  void trace(const GridFrame& g, const Eigen::Vector2d& o, F&& clear) const {
    for (int bin = 0; bin < 8 * bins_per_octant; ++bin)
      if (len2[bin] > 0.0f) detail::trace_segment(g, o, o + Eigen::Vector2d(x[bin], y[bin]), false, clear);
  }
};

}  // namespace

DepthLayer::DepthLayer(const GridFrame& frame, const DepthLayerOptions& options)
    : options_(options), costs_(frame, kFreeSpace), marked_at_(frame.size(), 0.0) {
  AIMBOT_CHECK(std::isfinite(options.min_height_m) && std::isfinite(options.max_height_m) &&
                   options.min_height_m < options.max_height_m,
               "depth layer: min_height_m must be below max_height_m");
  AIMBOT_CHECK(std::isfinite(options.max_range_m) && options.max_range_m > 0.0, "depth layer: max_range_m must be > 0");
  AIMBOT_CHECK(options.stride_px >= 1, "depth layer: stride_px must be >= 1");
  AIMBOT_CHECK(std::isfinite(options.decay_s) && options.decay_s >= 0.0, "depth layer: decay_s must be >= 0");
  bins_per_octant_ = static_cast<int>(std::ceil(options.max_range_m / (frame.resolution_m * kLateralSlackCells)));
  longest_ray_.assign(3 * 8 * static_cast<std::size_t>(bins_per_octant_), 0.0f);
}

void DepthLayer::add_frame(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_frame_optical) {
  const hal::CameraIntrinsics& k = frame.intrinsics;
  const GridFrame& g = costs_.frame();
  if (k.width_px <= 0 || k.height_px <= 0 || g.size() == 0) return;
  AIMBOT_CHECK(frame.depth_m.size() == static_cast<std::size_t>(k.width_px) * static_cast<std::size_t>(k.height_px),
               "depth layer: depth_m must hold width_px * height_px values");
  AIMBOT_CHECK(k.fx_px > 0.0 && k.fy_px > 0.0, "depth layer: focal lengths must be > 0");
  const Eigen::Vector3d o = T_frame_optical.translation();
  const Eigen::Matrix3f R = T_frame_optical.linear().cast<float>();
  const auto oz = static_cast<float>(o.z());
  const Band band{static_cast<float>(options_.min_height_m), static_cast<float>(options_.max_height_m),
                  static_cast<float>(options_.max_range_m), static_cast<float>(options_.max_range_m * options_.max_range_m)};
  const bool shared_start = oz >= band.min_h && oz <= band.max_h;
  LongestRays longest(longest_ray_, bins_per_octant_);
  marks_.clear();
  // Grid coordinates (cells) of the camera, for marking in floats.
  const auto inv_res = static_cast<float>(1.0 / g.resolution_m);
  const auto gx0 = static_cast<float>((o.x() - g.origin_m.x()) / g.resolution_m);
  const auto gy0 = static_cast<float>((o.y() - g.origin_m.y()) / g.resolution_m);
  auto& cells = costs_.cells();
  auto clear = [&](std::size_t i) { cells[i] = kFreeSpace; };
  const int s = options_.stride_px;
  const auto inv_fx = static_cast<float>(1.0 / k.fx_px), a0 = static_cast<float>(-k.cx_px / k.fx_px);
  for (int v = 0; v < k.height_px; v += s) {
    const auto b = static_cast<float>((v - k.cy_px) / k.fy_px);
    const Eigen::Vector3f row_dir = R.col(2) + b * R.col(1);  // o -> p per unit depth at u = cx
    const float row_n2 = 1.0f + b * b;
    const float* depth = frame.depth_m.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px);
    std::uint32_t last_mark = std::numeric_limits<std::uint32_t>::max();
    for (int u = 0; u < k.width_px; u += s) {
      const float z = depth[u];
      if (!(z > 0.0f) || !(z < std::numeric_limits<float>::infinity())) continue;  // invalid: nothing
      const float a = a0 + static_cast<float>(u) * inv_fx;
      const Eigen::Vector3f rel = z * (row_dir + a * R.col(0));  // o -> p
      const float h = oz + rel.z();
      const float range2 = z * z * (row_n2 + a * a);
      if (h >= band.min_h && h <= band.max_h && range2 <= band.max_r2) {
        const int cx = floor_int(gx0 + rel.x() * inv_res), cy = floor_int(gy0 + rel.y() * inv_res);
        const auto idx = static_cast<std::uint32_t>(g.index(cx, cy));
        if (g.contains(cx, cy) && idx != last_mark) marks_.push_back(last_mark = idx);
      }
      float t0, t1;
      cleared_part(band, oz, h, range2, t0, t1);
      if (!(t0 < t1)) continue;
      if (shared_start) {
        longest.offer(t1 * rel.x(), t1 * rel.y());
      } else {
        const Eigen::Vector2d d(rel.x(), rel.y());
        detail::trace_segment(g, o.head<2>() + t0 * d, o.head<2>() + t1 * d, false, clear);
      }
    }
  }
  if (shared_start) longest.trace(g, o.head<2>(), clear);
  for (const std::uint32_t idx : marks_) {  // after all clearing
    cells[idx] = kLethalObstacle;
    marked_at_[idx] = frame.stamp;
  }
}

void DepthLayer::decay(hal::Stamp now) {
  if (options_.decay_s <= 0.0) return;
  auto& cells = costs_.cells();
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i] == kLethalObstacle && now - marked_at_[i] > options_.decay_s) cells[i] = kFreeSpace;
}

void DepthLayer::clear() { std::fill(costs_.cells().begin(), costs_.cells().end(), kFreeSpace); }

void DepthLayer::clear_disc(const Eigen::Vector2d& center_m, double radius_m) {
  detail::for_cells_in_disc(costs_.frame(), center_m, radius_m, [&](std::size_t i) { costs_.cells()[i] = kFreeSpace; });
}

void DepthLayer::move_origin(const Eigen::Vector2d& new_origin_m) {
  GridFrame f = costs_.frame();
  const Eigen::Vector2i d = detail::shift_cells_to(f, new_origin_m);
  if (d == Eigen::Vector2i::Zero()) return;
  detail::shift_buffer(costs_.cells(), f.width, f.height, d.x(), d.y(), kFreeSpace);
  detail::shift_buffer(marked_at_, f.width, f.height, d.x(), d.y(), 0.0);
  f.origin_m += f.resolution_m * d.cast<double>();
  Costmap moved(f, kFreeSpace);  // Costmap has no frame setter
  moved.cells().swap(costs_.cells());
  costs_ = std::move(moved);
}

void DepthLayer::reframe(const GridFrame& frame) {
  if (frame == costs_.frame()) return;
  Costmap regridded(frame, kFreeSpace);
  regridded.cells() = detail::regrid_buffer(costs_.cells(), costs_.frame(), frame, kFreeSpace);
  marked_at_ = detail::regrid_buffer(marked_at_, costs_.frame(), frame, 0.0);
  costs_ = std::move(regridded);
  bins_per_octant_ = static_cast<int>(std::ceil(options_.max_range_m / (frame.resolution_m * kLateralSlackCells)));
  longest_ray_.assign(3 * 8 * static_cast<std::size_t>(bins_per_octant_), 0.0f);
}

}  // namespace aimbot::stack::costmap
