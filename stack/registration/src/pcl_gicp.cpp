// The reconstruction robot's registration: PCL VoxelGrid on both clouds, then
// pcl::GeneralizedIterativeClosestPoint (Segal et al. 2009) with a maximum
// correspondence distance that starts small (~5 mm) and grows until GICP
// converges, up to max_correspondence_m. The only file that includes PCL.
// "Converges" for an attempt also means its result passes the judgement
// (judge.cpp): the robot's rule took the first attempt PCL stopped on, which
// on RGB-D pairs is the 5 mm one that has not moved.
//
// "Converges": PCL sets hasConverged() also when it merely ran out of
// iterations (gicp.hpp: `nr_iterations_ >= max_iterations_ || delta < 1`), so
// we count an attempt as converged only when it stopped before the limit.
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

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
                                     const RegistrationOptions& o, const Judge& judge) {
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
  Cloud aligned;
  double d = std::min(o.gicp_start_correspondence_m, o.max_correspondence_m);
  int attempts = 0;
  std::string last_failure;
  for (;;) {
    ++attempts;
    gicp.setMaxCorrespondenceDistance(d);
    gicp.align(aligned, init.matrix().cast<float>());
    res.iterations += gicp.iterations();
    res.T_target_source.matrix() = gicp.getFinalTransformation().cast<double>();
    // The rotation block of a float matrix drifts from orthonormal: re-project.
    res.T_target_source.linear() = Eigen::Quaterniond(res.T_target_source.linear()).normalized().toRotationMatrix();
    const bool stopped = gicp.hasConverged() && gicp.iterations() < o.gicp_max_iterations;
    last_failure = stopped ? judge(res.T_target_source).failure : "PCL ran out of iterations";
    res.converged = last_failure.empty();
    if (res.converged || d >= o.max_correspondence_m) break;
    d = std::min(d * o.gicp_growth_factor, o.max_correspondence_m);
  }
  res.note = "final max correspondence distance " + std::to_string(d) + " m after " + std::to_string(attempts) + " attempt(s)";
  if (!res.converged)
    res.failure = "PCL GICP found no result that passes up to " + std::to_string(o.max_correspondence_m) + " m (last: " + last_failure + ")";
  return res;
}

}  // namespace aimbot::stack::detail
