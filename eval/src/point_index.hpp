// Nearest-neighbour queries for the judge, on nanoflann (Debian's
// libnanoflann-dev): the evaluation shares no code with the stack it scores
// (the stack has its own kd-tree), so a bug in one cannot hide in the other.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nanoflann.hpp>

namespace aimbot::eval::detail {

class PointIndex {
 public:
  explicit PointIndex(const std::vector<Eigen::Vector3f>& points)
      : cloud_{&points}, tree_(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree_.buildIndex();
  }
  // The nearest point within max_distance_m: its index, or -1; *d2 its
  // squared distance.
  long nearest(const Eigen::Vector3f& q, float max_distance_m, float* d2 = nullptr) const {
    if (cloud_.points->empty()) return -1;
    std::size_t index = 0;
    float dist2 = 0.0f;
    nanoflann::KNNResultSet<float> result(1);
    result.init(&index, &dist2);
    tree_.findNeighbors(result, q.data(), nanoflann::SearchParams());
    if (dist2 > max_distance_m * max_distance_m) return -1;
    if (d2) *d2 = dist2;
    return static_cast<long>(index);
  }

 private:
  struct Cloud {
    const std::vector<Eigen::Vector3f>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][static_cast<Eigen::Index>(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud, 3>;
  Cloud cloud_;
  Tree tree_;
};

}  // namespace aimbot::eval::detail
