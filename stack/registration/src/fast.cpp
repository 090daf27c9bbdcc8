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
  Judgement judged;
};

// `judged` is filled only when it can choose among starts (fast_search_deg
// > 0): a run without extra starts (the restart of registration.cpp) is
// judged by its caller, or compared, never chosen here.
PyramidRun run_pyramid(const std::vector<GicpLevel>& src, const std::vector<GicpLevel>& tgt, const Eigen::Isometry3d& init,
                       const RegistrationOptions& o, const Judge& judge, double search_rad) {
  PyramidRun r;
  r.T = init;
  const int n = static_cast<int>(src.size());
  const double d_fine = judge.inlier_distance_m(), d_coarse = std::max(o.max_correspondence_m, d_fine);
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
  if (o.fast_search_deg > 0) r.judged = judge(r.T, search_rad);
  return r;
}

bool passes(const PyramidRun& r) { return r.converged && !r.degenerate && r.judged.failure.empty(); }

}  // namespace

RegistrationResult register_fast(const std::vector<GicpLevel>& src, const std::vector<GicpLevel>& target,
                                 const Eigen::Isometry3d& init, const RegistrationOptions& o, const Judge& judge,
                                 double& search_rad) {
  search_rad = 0.0;
  RegistrationResult res;
  if (src.back().points.size() < 6 || target.back().points.size() < 6) {
    res.failure = "too few points after downsampling (" + std::to_string(src.back().points.size()) + " source, " +
                  std::to_string(target.back().points.size()) + " target)";
    return res;
  }
  PyramidRun best = run_pyramid(src, target, init, o, judge, 0.0);
  int total_iterations = best.iterations;
  if (o.fast_search_deg > 0 && !passes(best)) {
    const std::string plain = best.judged.failure.empty() ? "did not converge" : best.judged.failure;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : src.front().points) c += p.cast<double>();
    c = init * (c / static_cast<double>(src.front().points.size()));
    const double a = o.fast_search_deg * M_PI / 180.0;
    int starts = 0;
    bool rotated_won = false;
    for (int axis = 0; axis < 3; ++axis)
      for (const double s : {-1.0, 1.0}) {
        const Eigen::Isometry3d Rc = Eigen::Translation3d(c) * Eigen::AngleAxisd(s * a, Eigen::Vector3d::Unit(axis)) *
                                     Eigen::Translation3d(-c);
        const PyramidRun r = run_pyramid(src, target, Rc * init, o, judge, a);
        total_iterations += r.iterations;
        ++starts;
        const bool better = (passes(r) && !passes(best)) ||
                            (passes(r) == passes(best) && r.judged.inlier_ratio > best.judged.inlier_ratio);
        if (better) {
          best = r;
          rotated_won = true;
        }
      }
    if (rotated_won) search_rad = a;
    res.note = "plain start failed (" + plain + "); best of it and " + std::to_string(starts) + " rotated starts";
  }
  res.T_target_source = best.T;
  res.iterations = total_iterations;
  res.converged = best.converged && !best.degenerate;
  if (best.degenerate) res.failure = "degenerate GICP system (too few pairs or singular)";
  else if (!best.converged) res.failure = "GICP did not converge in " + std::to_string(o.max_iterations) + " iterations";
  return res;
}

}  // namespace aimbot::stack::detail
