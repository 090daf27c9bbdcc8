#include "aimbot/eval/model_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "point_index.hpp"

namespace aimbot::eval {
namespace {

constexpr double kThresholds[3] = {0.01, 0.02, 0.05};

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

ModelMetrics evaluate_model(const std::vector<Eigen::Vector3f>& model, const std::vector<Eigen::Vector3f>& truth,
                            const std::vector<Eigen::Vector3f>& normals, const std::vector<std::uint8_t>* mask, double cap_m,
                            std::vector<float>* point_errors_m, std::vector<std::uint8_t>* truth_covered) {
  if (point_errors_m) point_errors_m->clear();
  ModelMetrics m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3f> counted;
  std::vector<Eigen::Vector3f> counted_normals;
  std::vector<std::size_t> counted_index;
  if (truth_covered) truth_covered->assign(truth.size(), 0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    counted_index.push_back(i);
    counted.push_back(truth[i]);
    counted_normals.push_back(normals[i]);
  }
  m.model_points = model.size();
  m.truth_points = counted.size();
  if (model.empty() || counted.empty()) {
    m.accuracy_mean_m = m.accuracy_median_m = m.accuracy_rms_m = m.completeness_2cm = nan;
    for (int k = 0; k < 3; ++k) m.precision[k] = m.recall[k] = m.fscore[k] = nan;
    return m;
  }
  // Accuracy: model -> truth (the truth index holds every truth sample, seen
  // or not: a model point on an unseen surface is still on the surface).
  const detail::PointIndex truth_index(truth);
  std::vector<double> d(model.size());
  double sum = 0, sum_sq = 0;
  std::size_t within[3] = {0, 0, 0};
  for (std::size_t i = 0; i < model.size(); ++i) {
    const long j = truth_index.nearest(model[i], static_cast<float>(cap_m));
    double dist = cap_m;
    if (j >= 0) {
      const Eigen::Vector3f delta = model[i] - truth[static_cast<std::size_t>(j)];
      // Point-to-plane, but never more than point-to-point.
      dist = std::min<double>(std::abs(normals[static_cast<std::size_t>(j)].dot(delta)), delta.norm());
    }
    d[i] = dist;
    sum += dist;
    sum_sq += dist * dist;
    for (int k = 0; k < 3; ++k) within[k] += dist <= kThresholds[k];
  }
  m.accuracy_mean_m = sum / static_cast<double>(model.size());
  m.accuracy_rms_m = std::sqrt(sum_sq / static_cast<double>(model.size()));
  if (point_errors_m) point_errors_m->assign(d.begin(), d.end());
  m.accuracy_median_m = median(std::move(d));
  // Completeness / recall: counted truth -> model.
  const detail::PointIndex model_index(model);
  std::size_t covered[3] = {0, 0, 0};
  for (std::size_t c = 0; c < counted.size(); ++c) {
    float d2 = 0;
    if (model_index.nearest(counted[c], 0.05f, &d2) < 0) continue;
    const double dist = std::sqrt(static_cast<double>(d2));
    for (int k = 0; k < 3; ++k) covered[k] += dist <= kThresholds[k];
    if (truth_covered && dist <= kThresholds[1]) (*truth_covered)[counted_index[c]] = 1;
  }
  for (int k = 0; k < 3; ++k) {
    m.precision[k] = static_cast<double>(within[k]) / static_cast<double>(model.size());
    m.recall[k] = static_cast<double>(covered[k]) / static_cast<double>(counted.size());
    const double pr = m.precision[k] + m.recall[k];
    m.fscore[k] = pr > 0 ? 2 * m.precision[k] * m.recall[k] / pr : 0.0;
  }
  m.completeness_2cm = m.recall[1];
  return m;
}

SliceMetrics slice_vs_map(const std::vector<Eigen::Vector3f>& model, const hal::OccupancyGrid& map, double height_m, double slab_m) {
  SliceMetrics s;
  if (map.width <= 0 || map.height <= 0) {
    s.mean_sq_m2 = s.rms_m = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  // Distance (in cells) of every cell to the nearest occupied one.
  cv::Mat free_mask(map.height, map.width, CV_8U);
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c) free_mask.at<std::uint8_t>(r, c) = map.at(c, r) >= 65 ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double co = std::cos(map.origin.yaw_rad), so = std::sin(map.origin.yaw_rad);
  double sum = 0;
  for (const auto& p : model) {
    if (std::abs(p.z() - height_m) > slab_m) continue;
    // Map frame -> grid frame (the origin pose's inverse).
    const double dx = p.x() - map.origin.x_m, dy = p.y() - map.origin.y_m;
    const double gx = co * dx + so * dy, gy = -so * dx + co * dy;
    const int c = static_cast<int>(std::floor(gx / map.resolution_m)), r = static_cast<int>(std::floor(gy / map.resolution_m));
    if (c < 0 || r < 0 || c >= map.width || r >= map.height) continue;
    // Cell-centre distance, less half a cell: a point on a wall cell's face is on the wall.
    const double d = std::max(0.0, (dist.at<float>(r, c) - 0.5) * map.resolution_m);
    sum += d * d;
    ++s.points;
  }
  if (!s.points) {
    s.mean_sq_m2 = s.rms_m = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean_sq_m2 = sum / static_cast<double>(s.points);
  s.rms_m = std::sqrt(s.mean_sq_m2);
  return s;
}

}  // namespace aimbot::eval
