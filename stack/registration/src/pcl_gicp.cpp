// The reconstruction robot's registration: PCL VoxelGrid on both clouds, then
// pcl::GeneralizedIterativeClosestPoint (Segal et al. 2009) with a maximum
// correspondence distance that starts small (~5 mm) and grows until GICP
// converges, up to max_correspondence_m. The only file that includes PCL.
//
// "Converges": PCL sets hasConverged() also when it merely ran out of
// iterations (gicp.hpp: `nr_iterations_ >= max_iterations_ || delta < 1`), so
// we count an attempt as converged only when it stopped before the limit.
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include "aimbot/stack/kdtree.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack::detail {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

class CountingGicp : public pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  int iterations() const { return nr_iterations_; }
};

Cloud::Ptr to_pcl(const PointCloud& c, double voxel_m) {
  Cloud::Ptr raw(new Cloud);
  raw->reserve(c.size());
  for (const auto& p : c.points) raw->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  if (voxel_m <= 0) return raw;
  Cloud::Ptr out(new Cloud);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  const float v = static_cast<float>(voxel_m);
  grid.setLeafSize(v, v, v);
  grid.setInputCloud(raw);
  grid.filter(*out);
  return out;
}

}  // namespace

RegistrationResult register_pcl_gicp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& init,
                                     const RegistrationOptions& o) {
  RegistrationResult res;
  const Cloud::Ptr src = to_pcl(source, o.voxel_m), tgt = to_pcl(target, o.voxel_m);
  // GICP needs k = 20 neighbours for its covariances.
  if (src->size() < 20 || tgt->size() < 20) {
    res.failure = "too few points after the voxel grid for PCL GICP (" + std::to_string(src->size()) + " source, " +
                  std::to_string(tgt->size()) + " target)";
    return res;
  }
  CountingGicp gicp;
  gicp.setInputSource(src);
  gicp.setInputTarget(tgt);
  gicp.setMaximumIterations(o.gicp_max_iterations);
  // The same checks as the other methods, on the voxelised clouds. An attempt
  // whose result fails the inlier check also counts as not converged, so the
  // distance keeps growing: kinder to the baseline than hasConverged() alone.
  std::vector<Eigen::Vector3f> sp, tp;
  for (const auto& p : *src) sp.emplace_back(p.x, p.y, p.z);
  for (const auto& p : *tgt) tp.emplace_back(p.x, p.y, p.z);
  const KdTree tree(tp);
  Cloud aligned;
  double d = std::min(o.gicp_start_correspondence_m, o.max_correspondence_m);
  int attempts = 0;
  Fit fit;
  for (;;) {
    ++attempts;
    gicp.setMaxCorrespondenceDistance(d);
    gicp.align(aligned, init.matrix().cast<float>());
    res.iterations += gicp.iterations();
    res.T_target_source.matrix() = gicp.getFinalTransformation().cast<double>();
    // The rotation block of a float matrix drifts from orthonormal: re-project.
    res.T_target_source.linear() = Eigen::Quaterniond(res.T_target_source.linear()).normalized().toRotationMatrix();
    fit = evaluate_fit(sp, tree, res.T_target_source, inlier_distance(o));
    res.converged = gicp.hasConverged() && gicp.iterations() < o.gicp_max_iterations && fit.inlier_ratio >= o.min_inlier_ratio;
    if (res.converged || d >= o.max_correspondence_m) break;
    d = std::min(d * o.gicp_growth_factor, o.max_correspondence_m);
  }
  res.note = "final max correspondence distance " + std::to_string(d) + " m after " + std::to_string(attempts) + " attempt(s)";
  if (!res.converged) res.failure = "PCL GICP did not converge up to " + std::to_string(o.max_correspondence_m) + " m";
  res.inlier_ratio = fit.inlier_ratio;
  res.rmse_m = fit.rmse_m;
  return res;
}

}  // namespace aimbot::stack::detail
