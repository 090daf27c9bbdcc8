// The one file of the reconstruction module that includes PCL: its templates
// compile slowly and its types stay here (the interface speaks hal types).
#include "aimbot/stack/cloud_filters.hpp"

#include <algorithm>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/surface/mls.h>

namespace aimbot::stack {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const hal::PointCloud& cloud) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) (*out)[i].getVector3fMap() = cloud.points[i];
  return out;
}

}  // namespace

std::vector<std::uint8_t> kept_cluster_mask(const hal::PointCloud& cloud, const ClusterFilterOptions& o, FilterStats* stats) {
  FilterStats local;
  local.input_points = cloud.size();
  std::vector<std::uint8_t> keep(cloud.size(), 0);
  if (!cloud.empty()) {
    const auto pc = to_pcl(cloud);
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    tree->setInputCloud(pc);
    std::vector<pcl::PointIndices> clusters;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(o.tolerance_m);
    const int min_size = std::max(o.min_cluster_points, static_cast<int>(o.min_cluster_fraction * static_cast<double>(cloud.size())));
    ec.setMinClusterSize(1);
    ec.setMaxClusterSize(static_cast<int>(cloud.size()));
    ec.setSearchMethod(tree);
    ec.setInputCloud(pc);
    ec.extract(clusters);
    for (const auto& c : clusters) {
      if (static_cast<int>(c.indices.size()) < min_size) {
        ++local.clusters_dropped;
        continue;
      }
      ++local.clusters_kept;
      for (int i : c.indices) keep[static_cast<std::size_t>(i)] = 1;
      local.output_points += c.indices.size();
    }
  }
  if (stats) *stats = local;
  return keep;
}

hal::PointCloud remove_small_clusters(const hal::PointCloud& cloud, const ClusterFilterOptions& o, FilterStats* stats) {
  const std::vector<std::uint8_t> keep = kept_cluster_mask(cloud, o, stats);
  hal::PointCloud out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!keep[i]) continue;
    out.points.push_back(cloud.points[i]);
    if (cloud.has_colors()) out.colors.push_back(cloud.colors[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

hal::PointCloud mls_smooth(const hal::PointCloud& cloud, const MlsOptions& o, bool orient_to_origin) {
  hal::PointCloud out;
  if (cloud.size() < 10) return cloud;
  auto pc = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  pc->resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = (*pc)[i];
    p.getVector3fMap() = cloud.points[i];
    if (cloud.has_colors()) {
      p.r = cloud.colors[i][0];
      p.g = cloud.colors[i][1];
      p.b = cloud.colors[i][2];
    }
  }
  pcl::MovingLeastSquares<pcl::PointXYZRGB, pcl::PointXYZRGBNormal> mls;
  mls.setInputCloud(pc);
  mls.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>());
  mls.setSearchRadius(o.search_radius_m);
  mls.setPolynomialOrder(o.polynomial_order);
  mls.setComputeNormals(true);
  pcl::PointCloud<pcl::PointXYZRGBNormal> result;
  mls.process(result);
  for (const auto& p : result) {
    const Eigen::Vector3f x = p.getVector3fMap();
    Eigen::Vector3f n = p.getNormalVector3fMap();
    if (!x.allFinite() || !n.allFinite()) continue;
    if (orient_to_origin && n.dot(-x) < 0) n = -n;  // the sensor sits at the origin
    out.points.push_back(x);
    out.normals.push_back(n.normalized());
    if (cloud.has_colors()) out.colors.push_back(hal::Rgb8(p.r, p.g, p.b));
  }
  return out;
}

}  // namespace aimbot::stack
