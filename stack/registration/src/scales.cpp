// Registration scales from the data (registration.hpp states the rule).
// Why a point budget and not a fixed share of the extent: the cost of every
// method grows with the points kept, and the number of occupied voxels of a
// surface falls as 1/voxel^2, so one count at a trial size gives the size
// for the budget (a second count corrects for the surface not being flat).
// The floor of twice the spacing keeps a few raw points per cell, which the
// voxel Gaussians need for their covariances.
#include <algorithm>
#include <cmath>

#include "aimbot/stack/kdtree.hpp"
#include "aimbot/stack/registration.hpp"
#include "registration_internal.hpp"
#include "voxel_hash.hpp"

namespace aimbot::stack {
namespace {

double median_spacing(const std::vector<Eigen::Vector3f>& points) {
  if (points.size() < 2) return 0.0;
  return detail::median_spacing(points, KdTree(points));
}

// Diagonal of the box from the 2nd to the 98th percentile per axis (a few
// stray points do not make a room out of a bunny).
double robust_extent(const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return 0.0;
  const std::size_t step = std::max<std::size_t>(1, points.size() / 20000);
  Eigen::Vector3d lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float> v;
    for (std::size_t i = 0; i < points.size(); i += step) v.push_back(points[i][axis]);
    const auto at = [&](double q) {
      const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
      std::nth_element(v.begin(), v.begin() + k, v.end());
      return static_cast<double>(v[static_cast<std::size_t>(k)]);
    };
    lo[axis] = at(0.02);
    hi[axis] = at(0.98);
  }
  return (hi - lo).norm();
}

std::size_t occupied_cells(const std::vector<Eigen::Vector3f>& points, double voxel_m) {
  const float inv = static_cast<float>(1.0 / voxel_m);
  detail::VoxelHash cells(points.size() / 4);
  std::size_t n = 0;
  for (const auto& p : points) {
    const Eigen::Vector3i c = detail::cell_of(p, inv);
    bool fresh = false;
    cells.find_or_insert(detail::cell_key(c.x(), c.y(), c.z()), 0, fresh);
    n += fresh;
  }
  return n;
}

}  // namespace

RegistrationScales choose_registration_scales(const PointCloud& source, const PointCloud& target, std::size_t point_budget) {
  RegistrationScales s;
  if (source.empty() || target.empty()) return s;
  s.spacing_m = std::max(median_spacing(source.points), median_spacing(target.points));
  s.extent_m = std::max(robust_extent(source.points), robust_extent(target.points));
  const auto& larger = source.size() > target.size() ? source.points : target.points;
  const double budget = static_cast<double>(std::max<std::size_t>(point_budget, 100));
  double v = std::max(2.0 * s.spacing_m, 1e-6 * std::max(s.extent_m, 1.0));
  for (int pass = 0; pass < 2; ++pass) {
    const double n = static_cast<double>(occupied_cells(larger, v));
    if (n <= budget) break;
    v *= std::sqrt(n / budget);
  }
  if (s.extent_m > 0) v = std::min(v, s.extent_m / 20.0);
  s.voxel_m = v;
  s.max_correspondence_m = std::max(s.extent_m / 2.0, 2.5 * v);
  return s;
}

RegistrationScales registration_scales_for_voxel(const PointCloud& source, const PointCloud& target, double voxel_m) {
  RegistrationScales s;
  if (source.empty() || target.empty()) return s;
  s.extent_m = std::max(robust_extent(source.points), robust_extent(target.points));
  s.voxel_m = voxel_m;
  s.max_correspondence_m = std::max(s.extent_m / 2.0, 2.5 * voxel_m);
  return s;
}

}  // namespace aimbot::stack
