// Generalized-ICP core of the Fast method (Segal, Haehnel & Thrun 2009,
// "Generalized-ICP"), in the Gauss-Newton form of Koide's small_gicp / fast_gicp:
// residual e = q - T p, weight (C_q + R C_p R^T)^-1, left perturbation on SE(3).
// A Geman-McClure kernel (as KISS-ICP, Vizzo et al. 2023) on the Euclidean
// pair distance damps the far pairs the wide coarse search lets in.
// Coloured GICP adds the photometric term of Park, Zhou & Koltun 2017 (eq. 17
// with GICP in place of point-to-plane): geometry alone cannot see a slide
// along a flat wall; the texture's intensity gradient on the wall can.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/colour_gradient.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {

std::vector<GicpLevel> make_pyramid(const PointCloud& cloud, const RegistrationOptions& o, bool knn_fine, bool build_trees) {
  int n = 1;
  if (o.voxel_m > 0 && o.fast_levels > 0) n = o.fast_levels;
  if (o.voxel_m > 0 && o.fast_levels <= 0)
    n = std::clamp(1 + static_cast<int>(std::floor(std::log2(o.max_correspondence_m / (2.5 * o.voxel_m)))), 1, 6);
  std::vector<GicpLevel> levels(static_cast<std::size_t>(n));
  std::vector<float> intensity;
  if (o.colour_weight > 0 && cloud.has_colors()) intensity = intensities(cloud);
  if (!has_texture(intensity)) intensity.clear();  // constant colour: nothing to align
  // k-nearest covariances at the finest level: geometric only, on sparse
  // clouds (registration.hpp says when they pay).
  const bool knn_allowed = knn_fine && intensity.empty();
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
      // Intensity gradients on a target only (a source needs just its intensities).
      // The finest level of noisy depth is denoised (registration.hpp); a
      // coarser one sees that noise at a smaller share of its voxel.
      VoxelGaussians g = l == n - 1 ? voxel_gaussians(cloud.points, L.voxel_m, intensity, build_trees, o.fast_denoise_thickness_ratio)
                                    : voxel_gaussians(levels.back().points, L.voxel_m, levels.back().intensity, build_trees);
      const bool knn_covariances = knn_allowed && static_cast<double>(cloud.size()) <
                                                      o.knn_fine_max_points_per_cell * static_cast<double>(g.points.size());
      L.points = std::move(g.points);
      L.covs = std::move(g.covs);
      L.intensity = std::move(g.intensities);
      L.gradient = std::move(g.gradients);
      // Only the target is searched; a source level needs no tree.
      if (build_trees || (knn_covariances && l == n - 1)) L.tree = KdTree(L.points);
      if (knn_covariances && l == n - 1)
        L.covs = plane_covariances(L.points, L.tree, o.covariance_neighbours, static_cast<float>(4.0 * L.voxel_m));
    } else {
      L.points = cloud.points;
      L.tree = KdTree(L.points);
      L.covs = plane_covariances(L.points, L.tree, o.covariance_neighbours);
      L.intensity = intensity;
      if (build_trees && !intensity.empty())
        L.gradient = colour_gradients_from_covariances(L.points, L.intensity, L.covs, L.tree, o.covariance_neighbours, 1e30f);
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
                      ColourState& colour_state, Eigen::Isometry3d& T) {
  AlignStats st;
  const double colour_weight = colour_state.weight;
  const bool colour = colour_weight > 0 && source.intensity.size() == source.points.size() &&
                      target.gradient.size() == target.points.size() && !target.gradient.empty();
  // (1 - lambda) and lambda of the paper's joint objective; the GICP weight
  // of a plane pair's normal direction is 1 / (2 * 1e-3) (two plane
  // covariances), so 2e-3 turns it into a point-to-plane residual in metres.
  const double geometric_weight = colour ? (1.0 - colour_weight) * 2e-3 : 1.0;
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
    const bool photometric = colour && colour_state.brightness_known;
    const BrightnessModel brightness = colour_state.brightness;
    BrightnessFit brightness_fit;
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
      const Eigen::Matrix<double, 6, 3> JtW = (w * geometric_weight) * J.transpose() * W;
      H.noalias() += JtW * J;
      b.noalias() += JtW * e;
      if (colour) {
        // r = C_q + d_q . (p - q) - B(C_p): the target's intensity at p's
        // projection on q's tangent plane (d_q lies in it) against p's own
        // through the brightness model B; with p' = exp(w) p + v,
        // dr/d[w; v] = [(p x d_q)^T, d_q^T].
        const Eigen::Vector3d g = target.gradient[static_cast<std::size_t>(j)].cast<double>();
        const double predicted = target.intensity[static_cast<std::size_t>(j)] - g.dot(e);
        brightness_fit.add(source.intensity[i], predicted, w);
        if (!photometric) continue;
        const double r = predicted - brightness.apply(source.intensity[i]);
        Eigen::Matrix<double, 6, 1> Jc;
        Jc.head<3>() = p.cast<double>().cross(g);
        Jc.tail<3>() = g;
        // In metres (photometric_weight in colour_gradient.hpp).
        const double pw = w * colour_weight * photometric_weight(g, colour_state.gradient_floor);
        H.noalias() += pw * Jc * Jc.transpose();
        b.noalias() += (pw * r) * Jc;
      }
    }
    if (pairs < 6) {
      st.degenerate = true;
      return st;
    }
    if (colour) {
      colour_state.brightness = brightness_fit.solve();
      colour_state.brightness_known = true;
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

}  // namespace aimbot::stack::detail
