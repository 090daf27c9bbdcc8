// The clouds the judgement looks at (registration_internal.hpp: JudgeCloud):
// points at the registration's scale with normals read off the GICP
// plane-regularised covariances (Segal et al. 2009, as cloud_ops.cpp makes
// them), a target's median spacing and roughness. The roughness is the
// yardstick of the fit check: two samplings of one surface cannot lie on
// each other's tangent planes closer than noise and curvature allow.
#include <algorithm>
#include <cmath>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/colour_gradient.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {
namespace {

// A plane-regularised covariance is U diag(eps, 1, 1) U^T (cloud_ops.hpp),
// so I - C = (1 - eps) n n^T: the normal without an eigen solve. The
// identity (a cell without shape) gives zero.
Eigen::Vector3f normal_of(const Eigen::Matrix3f& C) {
  const Eigen::Matrix3f N = Eigen::Matrix3f::Identity() - C;
  if (N.trace() < 0.5f) return Eigen::Vector3f::Zero();
  int k = 0;
  N.diagonal().maxCoeff(&k);
  return N.col(k).normalized();
}

std::vector<Eigen::Vector3f> normals_of(const std::vector<Eigen::Matrix3f>& covs) {
  std::vector<Eigen::Vector3f> n(covs.size());
  for (std::size_t i = 0; i < covs.size(); ++i) n[i] = normal_of(covs[i]);
  return n;
}

// RMS distance of up to 8 neighbours within 3 * scale from a point's
// tangent plane, over a sample of at most 2000 points with a normal: what
// noise and curvature leave between two samplings of one surface.
double roughness(const JudgeCloud& c, double scale_m) {
  const std::size_t step = std::max<std::size_t>(1, c.points.size() / 2000);
  int idx[9];
  float d2[9];
  double sum = 0, n = 0;
  for (std::size_t i = 0; i < c.points.size(); i += step) {
    if (c.normals[i].isZero()) continue;
    const int k = c.tree.knn(c.points[i], 9, static_cast<float>(3.0 * scale_m), idx, d2);
    for (int a = 1; a < k; ++a) {
      const double d = c.normals[i].dot(c.points[static_cast<std::size_t>(idx[a])] - c.points[i]);
      sum += d * d;
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

}  // namespace

// Median distance to the nearest other point over a sample of at most 2000.
double median_spacing(const std::vector<Eigen::Vector3f>& points, const KdTree& tree) {
  std::vector<float> d;
  const std::size_t step = std::max<std::size_t>(1, points.size() / 2000);
  int idx[2];
  float d2[2];
  for (std::size_t i = 0; i < points.size(); i += step)
    if (tree.knn(points[i], 2, 1e30f, idx, d2) == 2) d.push_back(std::sqrt(d2[1]));
  if (d.empty()) return 0.0;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

double inlier_distance(const RegistrationOptions& o, double spacing_m) {
  if (o.inlier_distance_m > 0) return o.inlier_distance_m;
  if (o.voxel_m > 0) return std::min(o.max_correspondence_m, 2.0 * o.voxel_m);
  return std::min(o.max_correspondence_m, std::max(0.005, 2.0 * spacing_m));
}

JudgeCloud judge_cloud(const PointCloud& cloud, const RegistrationOptions& o, bool target) {
  JudgeCloud j;
  std::vector<float> intensity;
  if (o.method == RegistrationMethod::Fast && o.colour_weight > 0 && cloud.has_colors()) intensity = intensities(cloud);
  if (!has_texture(intensity)) intensity.clear();
  if (o.voxel_m > 0) {
    VoxelGaussians g = voxel_gaussians(cloud.points, o.voxel_m, intensity, target);
    j.points = std::move(g.points);
    j.normals = normals_of(g.covs);
    j.intensity = std::move(g.intensities);
    j.gradient = std::move(g.gradients);
    if (target) j.tree = KdTree(j.points);
  } else {
    j.points = cloud.points;
    j.tree = KdTree(j.points);
    const auto covs = plane_covariances(j.points, j.tree, o.covariance_neighbours);
    j.normals = normals_of(covs);
    j.intensity = intensity;
    if (target && !intensity.empty())
      j.gradient = colour_gradients_from_covariances(j.points, intensity, covs, j.tree, o.covariance_neighbours, 1e30f);
  }
  if (target) {
    j.spacing_m = median_spacing(j.points, j.tree);
    j.roughness_m = roughness(j, o.voxel_m > 0 ? o.voxel_m : j.spacing_m);
  } else {
    j.tree = KdTree();
  }
  return j;
}

JudgeCloud judge_cloud(const GicpLevel& level) {
  JudgeCloud j;
  j.points = level.points;
  j.normals = normals_of(level.covs);
  j.intensity = level.intensity;
  j.gradient = level.gradient;
  j.tree = level.tree;
  j.spacing_m = median_spacing(j.points, j.tree);
  j.roughness_m = roughness(j, level.voxel_m > 0 ? level.voxel_m : j.spacing_m);
  return j;
}

JudgeCloud judge_source_cloud(const GicpLevel& level) {
  JudgeCloud j;
  j.points = level.points;
  j.normals = normals_of(level.covs);
  j.intensity = level.intensity;
  return j;
}

}  // namespace aimbot::stack::detail
