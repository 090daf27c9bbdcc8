// Per-scan clean-up, as the reconstruction robot did it (PCL):
//  - Euclidean cluster extraction: points are grouped by distance
//    (tolerance_m); clusters smaller than min_cluster_fraction of the scan
//    (or min_cluster_points) are detached fragments, typically reflections
//    and mixed pixels at depth edges, and are dropped;
//  - Moving Least Squares (Alexa et al. 2003, PCL's MovingLeastSquares):
//    each point is projected onto a local polynomial fit within search_radius_m,
//    which removes depth noise and yields normals.
// Contract: input and output in the same frame; colours (and normals, for
// the cluster filter) follow their points. Never throws on data; an empty
// input gives an empty output.
#pragma once

#include <cstdint>
#include <vector>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::stack {

struct ClusterFilterOptions {
  double tolerance_m = 0.03;
  int min_cluster_points = 200;
  double min_cluster_fraction = 0.01;
};

struct MlsOptions {
  double search_radius_m = 0.03;
  int polynomial_order = 2;
};

struct FilterStats {
  std::size_t input_points = 0;
  std::size_t output_points = 0;
  int clusters_kept = 0;
  int clusters_dropped = 0;
};

hal::PointCloud remove_small_clusters(const hal::PointCloud& cloud, const ClusterFilterOptions& options,
                                      FilterStats* stats = nullptr);
// The same decision as a mask (1 = in a kept cluster), for callers that
// cluster a coarse copy and carry the decision over to a finer cloud.
std::vector<std::uint8_t> kept_cluster_mask(const hal::PointCloud& cloud, const ClusterFilterOptions& options,
                                            FilterStats* stats = nullptr);

// Output points carry MLS normals (oriented toward the sensor at the origin
// of the cloud's frame when orient_to_origin).
hal::PointCloud mls_smooth(const hal::PointCloud& cloud, const MlsOptions& options, bool orient_to_origin = true);

}  // namespace aimbot::stack
