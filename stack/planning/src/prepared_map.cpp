#include "aimbot/stack/planning/prepared_map.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aimbot::stack::planning {

PreparedMap prepare_map(const hal::OccupancyGrid& grid, const MapFilterConfig& cfg) {
  PreparedMap m;
  prepare_map(grid, cfg, m);
  return m;
}

void prepare_map(const hal::OccupancyGrid& grid, const MapFilterConfig& cfg, PreparedMap& m) {
  // Scratch images kept per thread: at 0.025 m a building-sized map means
  // ~15 MB of temporaries, and fresh pages cost more than the filtering.
  thread_local struct {
    cv::Mat obstacle, seen, ones, padded, sum, filtered, free_img, padded_free, dist;
  } ws;
  m.width = m.height = m.free_cells = 0;
  m.origin_m.setZero();
  m.resolution_m = grid.resolution_m;
  if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height ||
      !(grid.resolution_m > 0))
    return;
  // Crop window in cells, clamped to the grid.
  int c0 = 0, r0 = 0, c1 = grid.width, r1 = grid.height;
  if (cfg.crop) {
    const double res = grid.resolution_m;
    c0 = static_cast<int>(std::floor((cfg.crop_x_m - grid.origin.x_m) / res));
    r0 = static_cast<int>(std::floor((cfg.crop_y_m - grid.origin.y_m) / res));
    if (cfg.crop_width_m > 0) c1 = c0 + static_cast<int>(std::lround(cfg.crop_width_m / res));
    if (cfg.crop_height_m > 0) r1 = r0 + static_cast<int>(std::lround(cfg.crop_height_m / res));
    c0 = std::clamp(c0, 0, grid.width);
    r0 = std::clamp(r0, 0, grid.height);
    c1 = std::clamp(c1, 0, grid.width);
    r1 = std::clamp(r1, 0, grid.height);
  }
  if (c1 <= c0 || r1 <= r0) return;
  m.width = c1 - c0;
  m.height = r1 - r0;
  m.origin_m = Eigen::Vector2d(grid.origin.x_m + c0 * grid.resolution_m, grid.origin.y_m + r0 * grid.resolution_m);

  // Obstacle image: 255 obstacle or unknown, 0 free.
  ws.obstacle.create(m.height, m.width, CV_8U);
  ws.seen.create(m.height, m.width, CV_8U);
  cv::Mat obstacle = ws.obstacle, seen = ws.seen;
  for (int r = 0; r < m.height; ++r) {
    const std::int8_t* src = &grid.cells[static_cast<std::size_t>(r + r0) * grid.width + c0];
    std::uint8_t* o = obstacle.ptr<std::uint8_t>(r);
    std::uint8_t* s = seen.ptr<std::uint8_t>(r);
    for (int c = 0; c < m.width; ++c) {
      const int v = src[c];
      o[c] = (v < 0 || v >= cfg.occupied_threshold) ? 255 : 0;
      s[c] = v >= cfg.occupied_threshold ? 255 : 0;
    }
  }
  int k = static_cast<int>(std::lround(cfg.median_filter_m / grid.resolution_m));
  if (k % 2 == 0) ++k;  // medianBlur needs an odd kernel
  if (k >= 3) {
    // On a 0/255 image the median is a majority vote: isolated free pixels in
    // unknown space and unknown speckle inside rooms disappear. Counting the
    // votes with an integral image gives exactly cv::medianBlur's result
    // (same BORDER_REPLICATE) in O(1) per pixel; medianBlur's 8-bit kernel
    // path for mid-sized kernels (e.g. 21 px) was the pipeline's bottleneck.
    const int h = k / 2;
    cv::Mat &ones = ws.ones, &padded = ws.padded, &sum = ws.sum;
    cv::threshold(obstacle, ones, 127, 1, cv::THRESH_BINARY);
    cv::copyMakeBorder(ones, padded, h, h, h, h, cv::BORDER_REPLICATE);
    cv::integral(padded, sum, CV_32S);
    ws.filtered.create(m.height, m.width, CV_8U);
    cv::Mat filtered = ws.filtered;
    const int half_votes = k * k / 2;
    for (int r = 0; r < m.height; ++r) {
      const int* top = sum.ptr<int>(r);
      const int* bottom = sum.ptr<int>(r + k);
      std::uint8_t* out = filtered.ptr<std::uint8_t>(r);
      for (int c = 0; c < m.width; ++c) {
        const int votes = bottom[c + k] - bottom[c] - top[c + k] + top[c];
        out[c] = votes > half_votes ? 255 : 0;
      }
    }
    if (cfg.keep_seen_obstacles) cv::bitwise_or(filtered, seen, filtered);
    obstacle = filtered;
  }
  cv::Mat& free_img = ws.free_img;
  cv::bitwise_not(obstacle, free_img);
  // A frame of obstacle round the map: space beyond the map is not free.
  cv::copyMakeBorder(free_img, ws.padded_free, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat& dist = ws.dist;
  cv::distanceTransform(ws.padded_free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  m.free.resize(static_cast<std::size_t>(m.width) * m.height);
  m.wall_distance_m.resize(m.free.size());
  const float res = static_cast<float>(m.resolution_m);
  for (int r = 0; r < m.height; ++r) {
    const std::uint8_t* f = free_img.ptr<std::uint8_t>(r);
    const float* d = dist.ptr<float>(r + 1) + 1;
    for (int c = 0; c < m.width; ++c) {
      const std::size_t i = m.index(c, r);
      m.free[i] = f[c] ? 1 : 0;
      m.free_cells += m.free[i];
      // distanceTransform gives the distance between cell centres; the wall's
      // face is half a cell nearer.
      m.wall_distance_m[i] = f[c] ? std::max(0.0f, (d[c] - 0.5f) * res) : 0.0f;
    }
  }
}

}  // namespace aimbot::stack::planning
