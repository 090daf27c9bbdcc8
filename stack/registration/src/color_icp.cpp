// The colour-ICP paper's method, stage by stage (Rusinkiewicz & Levoy's
// taxonomy): selection = uniform 1-in-N sampling of the source; matching =
// nearest neighbour in a kd-tree of the target (split on the widest
// dimension, as ANN); rejection = pairs farther than max_correspondence_m or
// whose hue/saturation disagree (2^24-entry table, intensity ignored);
// minimisation = point-to-point, closed form by SVD (Arun et al. 1987).
// The voxel grid (when voxel_m > 0) is ours, so the methods see the same data.
#include <cmath>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/color_gate.hpp"
#include "aimbot/stack/rigid_fit.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {

RegistrationResult register_color_icp(const PointCloud& source_in, const PointCloud& target_in,
                                      const Eigen::Isometry3d& init, const RegistrationOptions& o) {
  RegistrationResult res;
  const PointCloud source = voxel_downsample(source_in, o.voxel_m);
  const PointCloud target = voxel_downsample(target_in, o.voxel_m);
  const bool colour = o.use_color && source.has_colors() && target.has_colors();
  if (!colour) res.note = o.use_color ? "no colour in one of the clouds: geometry only" : "use_color off: geometry only";
  const KdTree tree(target.points);
  const ColorGate gate{o.hue_threshold_deg, o.saturation_threshold, o.min_saturation_for_hue};
  std::vector<std::size_t> sample;
  for (std::size_t i = 0; i < source.size(); i += static_cast<std::size_t>(o.sampling_step)) sample.push_back(i);
  // Target hue/saturation once per point (table look-ups).
  std::vector<HueSat> target_hs;
  if (colour) {
    target_hs.reserve(target.size());
    for (const auto& c : target.colors) target_hs.push_back(hue_saturation(c));
  }
  Eigen::Isometry3d T = init;
  std::vector<Eigen::Vector3d> P, Q;
  std::size_t colour_rejected = 0;
  for (int it = 0; it < o.max_iterations; ++it) {
    ++res.iterations;
    P.clear();
    Q.clear();
    colour_rejected = 0;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    for (const std::size_t i : sample) {
      const Eigen::Vector3f p = R * source.points[i] + t;
      const int j = tree.nearest(p, static_cast<float>(o.max_correspondence_m));
      if (j < 0) continue;
      if (colour && !gate.compatible(hue_saturation(source.colors[i]), target_hs[static_cast<std::size_t>(j)])) {
        ++colour_rejected;
        continue;
      }
      P.push_back(p.cast<double>());
      Q.push_back(target.points[static_cast<std::size_t>(j)].cast<double>());
    }
    bool ok = false;
    const Eigen::Isometry3d D = fit_rigid_svd(P, Q, &ok);
    if (!ok) {
      res.failure = "too few or degenerate pairs (" + std::to_string(P.size()) + " kept, " +
                    std::to_string(colour_rejected) + " rejected by colour)";
      return res;
    }
    T = D * T;
    if (Eigen::AngleAxisd(D.linear()).angle() < 1e-6 && D.translation().norm() < 1e-6) {
      res.converged = true;
      break;
    }
  }
  res.T_target_source = T;  // judged by register_clouds
  if (colour) res.note = std::to_string(colour_rejected) + " of " + std::to_string(sample.size()) + " sampled pairs rejected by colour";
  if (!res.converged) res.failure = "ICP did not converge in " + std::to_string(o.max_iterations) + " iterations";
  return res;
}

}  // namespace aimbot::stack::detail
