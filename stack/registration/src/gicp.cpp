// Generalized-ICP core of the Fast method (Segal, Haehnel & Thrun 2009,
// "Generalized-ICP"), in the Gauss-Newton form of Koide's small_gicp / fast_gicp:
// residual e = q - T p, weight (C_q + R C_p R^T)^-1, left perturbation on SE(3).
// A Geman-McClure kernel (as KISS-ICP, Vizzo et al. 2023) on the Euclidean
// pair distance damps the far pairs the wide coarse search lets in.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "aimbot/stack/cloud_ops.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {

std::vector<GicpLevel> make_pyramid(const PointCloud& cloud, const RegistrationOptions& o, bool knn_fine, bool build_trees) {
  int n = 1;
  if (o.voxel_m > 0 && o.fast_levels > 0) n = o.fast_levels;
  if (o.voxel_m > 0 && o.fast_levels <= 0)
    n = std::clamp(1 + static_cast<int>(std::floor(std::log2(o.max_correspondence_m / (2.5 * o.voxel_m)))), 1, 6);
  std::vector<GicpLevel> levels(static_cast<std::size_t>(n));
  for (int l = 0; l < n; ++l) {
    GicpLevel& L = levels[static_cast<std::size_t>(l)];
    L.voxel_m = o.voxel_m > 0 ? o.voxel_m * std::ldexp(1.0, n - 1 - l) : 0.0;
  }
  // The finest level from the raw cloud; each coarser one from the finest
  // (centroids of centroids: a slight bias at coarse scales, where only the
  // basin matters; it saves a pass over the raw cloud per level).
  for (int l = n - 1; l >= 0; --l) {
    GicpLevel& L = levels[static_cast<std::size_t>(l)];
    if (L.voxel_m > 0) {
      // Centroids and covariances from the raw moments per cell: no
      // neighbour search (the largest cost of GICP otherwise).
      VoxelGaussians g = voxel_gaussians(l == n - 1 ? cloud.points : levels.back().points, L.voxel_m);
      L.points = std::move(g.points);
      L.covs = std::move(g.covs);
      // Only the target is searched; a source level needs no tree.
      if (build_trees || (knn_fine && l == n - 1)) L.tree = KdTree(L.points);
      if (knn_fine && l == n - 1)
        L.covs = plane_covariances(L.points, L.tree, o.covariance_neighbours, static_cast<float>(4.0 * L.voxel_m));
    } else {
      L.points = cloud.points;
      L.tree = KdTree(L.points);
      L.covs = plane_covariances(L.points, L.tree, o.covariance_neighbours);
    }
  }
  return levels;
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

AlignStats gicp_align(const GicpLevel& source, const GicpLevel& target, double max_correspondence_m, int max_iterations,
                      Eigen::Isometry3d& T) {
  AlignStats st;
  const float max_d = static_cast<float>(max_correspondence_m);
  // Kernel scale: a third of the search radius, so pairs at the radius weigh ~1 %.
  const double sigma2 = std::pow(max_correspondence_m / 3.0, 2);
  // Stop when the update is a small fraction of the voxel (and 0.03 deg):
  // tighter thresholds only chase the limit cycles of switching pairs.
  const double trans_eps = 0.05 * (source.voxel_m > 0 ? source.voxel_m : 1e-3);
  const double rot_eps = 5e-4;
  Eigen::Matrix<double, 6, 1> previous = Eigen::Matrix<double, 6, 1>::Zero();
  double damping = 1.0;
  for (int it = 0; it < max_iterations; ++it) {
    ++st.iterations;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    int pairs = 0;
    for (std::size_t i = 0; i < source.points.size(); ++i) {
      const Eigen::Vector3f p = R * source.points[i] + t;
      float d2 = 0;
      const int j = target.tree.nearest(p, max_d, &d2);
      if (j < 0) continue;
      ++pairs;
      const Eigen::Matrix3f C = target.covs[static_cast<std::size_t>(j)] + R * source.covs[i] * R.transpose();
      const Eigen::Matrix3d W = C.cast<double>().inverse();
      const double k = sigma2 / (sigma2 + d2);
      const double w = k * k;
      const Eigen::Vector3d e = (target.points[static_cast<std::size_t>(j)] - p).cast<double>();
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>() = skew(p.cast<double>());
      J.rightCols<3>() = -Eigen::Matrix3d::Identity();
      const Eigen::Matrix<double, 6, 3> JtW = w * J.transpose() * W;
      H.noalias() += JtW * J;
      b.noalias() += JtW * e;
    }
    if (pairs < 6) {
      st.degenerate = true;
      return st;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(H);
    if (ldlt.info() != Eigen::Success) {
      st.degenerate = true;
      return st;
    }
    Eigen::Matrix<double, 6, 1> delta = -ldlt.solve(b);
    // A step that reverses the previous one is a limit cycle of switching
    // pairs: shrink the steps from then on (a crude trust region).
    if (delta.dot(previous) < 0) damping *= 0.5;
    previous = delta;
    delta *= damping;
    if (!delta.allFinite()) {
      st.degenerate = true;
      return st;
    }
    const Eigen::Vector3d w = delta.head<3>();
    Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
    if (w.norm() > 0) D.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    D.translation() = delta.tail<3>();
    T = D * T;
    if (w.norm() < rot_eps && delta.tail<3>().norm() < trans_eps) {
      st.converged = true;
      break;
    }
  }
  return st;
}

Fit evaluate_fit(const std::vector<Eigen::Vector3f>& source, const KdTree& target, const Eigen::Isometry3d& T,
                 double inlier_m) {
  Fit f;
  if (source.empty()) return f;
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  std::size_t n = 0;
  double sum = 0;
  for (const auto& p : source) {
    float d2 = 0;
    if (target.nearest(R * p + t, static_cast<float>(inlier_m), &d2) < 0) continue;
    ++n;
    sum += d2;
  }
  f.inlier_ratio = static_cast<double>(n) / static_cast<double>(source.size());
  f.rmse_m = n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  return f;
}

double inlier_distance(const RegistrationOptions& o) {
  if (o.inlier_distance_m > 0) return o.inlier_distance_m;
  return std::min(o.max_correspondence_m, std::max(0.005, 2.0 * o.voxel_m));
}

}  // namespace aimbot::stack::detail
