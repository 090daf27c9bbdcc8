// The Fast (default) method: coarse-to-fine GICP over voxel pyramids.
// Why it has a wide basin: the coarsest level (voxel_m * 4 by default) sees
// pairs up to max_correspondence_m under a Geman-McClure kernel, so a start tens
// of degrees off still pulls the right way (the multi-resolution idea of
// Magnusson's NDT and of small_gicp's examples); later levels shrink the search
// radius geometrically to the inlier distance for accuracy. When the result
// fails its checks, extra starts rotated about the source centroid are tried
// and the best inlier ratio wins (a cheap rotation search; no ground truth).
// Covariances: voxel Gaussians (raw moments per cell, no neighbour search) at
// every level, but the target's finest level of sparse clouds from the k
// nearest voxel centroids (registration.hpp: when the search pays).
#include <cmath>

#include "registration_internal.hpp"

namespace aimbot::stack::detail {
namespace {

struct PyramidRun {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  int iterations = 0;
  bool converged = false;
  bool degenerate = false;
  Fit fit;
};

PyramidRun run_pyramid(const std::vector<GicpLevel>& src, const std::vector<GicpLevel>& tgt, const Eigen::Isometry3d& init,
                       const RegistrationOptions& o) {
  PyramidRun r;
  r.T = init;
  const int n = static_cast<int>(src.size());
  const double d_fine = inlier_distance(o), d_coarse = std::max(o.max_correspondence_m, d_fine);
  ColourState colour;  // the brightness model carries over from level to level
  colour.weight = o.colour_weight;
  colour.gradient_floor = o.colour_gradient_floor;
  for (int l = 0; l < n; ++l) {
    const double a = n > 1 ? static_cast<double>(l) / (n - 1) : 1.0;
    const double d = d_coarse * std::pow(d_fine / d_coarse, a);  // geometric schedule
    const AlignStats st = gicp_align(src[static_cast<std::size_t>(l)], tgt[static_cast<std::size_t>(l)], d, o.max_iterations, colour, r.T);
    r.iterations += st.iterations;
    r.degenerate = r.degenerate || st.degenerate;
    r.converged = st.converged;  // the finest level decides
  }
  r.fit = evaluate_fit(src.back().points, tgt.back().tree, r.T, d_fine);
  return r;
}

bool passes(const PyramidRun& r, const RegistrationOptions& o) {
  return r.converged && !r.degenerate && r.fit.inlier_ratio >= o.min_inlier_ratio && r.fit.rmse_m <= o.max_rmse_m;
}

}  // namespace

RegistrationResult register_fast(const PointCloud& source, const std::vector<GicpLevel>& target,
                                 const Eigen::Isometry3d& init, const RegistrationOptions& o) {
  const std::vector<GicpLevel> src = make_pyramid(source, o, /*knn_fine=*/false, /*build_trees=*/false);
  RegistrationResult res;
  if (src.back().points.size() < 6 || target.back().points.size() < 6) {
    res.failure = "too few points after downsampling (" + std::to_string(src.back().points.size()) + " source, " +
                  std::to_string(target.back().points.size()) + " target)";
    return res;
  }
  PyramidRun best = run_pyramid(src, target, init, o);
  int total_iterations = best.iterations;
  if (!passes(best, o) && o.fast_search_deg > 0) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : src.front().points) c += p.cast<double>();
    c = init * (c / static_cast<double>(src.front().points.size()));
    const double a = o.fast_search_deg * M_PI / 180.0;
    int starts = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (const double s : {-1.0, 1.0}) {
        const Eigen::Isometry3d Rc = Eigen::Translation3d(c) * Eigen::AngleAxisd(s * a, Eigen::Vector3d::Unit(axis)) *
                                     Eigen::Translation3d(-c);
        const PyramidRun r = run_pyramid(src, target, Rc * init, o);
        total_iterations += r.iterations;
        ++starts;
        const bool better = (passes(r, o) && !passes(best, o)) ||
                            (passes(r, o) == passes(best, o) && r.fit.inlier_ratio > best.fit.inlier_ratio);
        if (better) best = r;
      }
    res.note = "plain start failed its checks; best of " + std::to_string(starts) + " rotated starts";
  }
  res.T_target_source = best.T;
  res.iterations = total_iterations;
  res.converged = best.converged && !best.degenerate;
  res.inlier_ratio = best.fit.inlier_ratio;
  res.rmse_m = best.fit.rmse_m;
  if (best.degenerate) res.failure = "degenerate GICP system (too few pairs or singular)";
  else if (!best.converged) res.failure = "GICP did not converge in " + std::to_string(o.max_iterations) + " iterations";
  return res;
}

}  // namespace aimbot::stack::detail
