// A compact static kd-tree over 3D points (split on the widest dimension of
// each node's bounding box at the median, as the ANN library the colour-ICP
// paper used). Built once, queried read-only (thread-safe for queries).
//
// Contract: the points are copied; indices returned refer to the input order.
// Queries with a radius return only neighbours within it (squared distances).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aimbot::stack {

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size = 12);

  std::size_t size() const { return points_.size(); }
  // Input indices in tree (leaf) order: querying in this order keeps the
  // visited nodes in cache (used for the all-points neighbour passes).
  const std::vector<std::int32_t>& tree_order() const { return order_; }

  // Nearest neighbour within max_distance_m: its index, or -1 when none.
  // sq_distance_m2 receives the squared distance when found.
  int nearest(const Eigen::Vector3f& q, float max_distance_m, float* sq_distance_m2 = nullptr) const;

  // Up to k nearest neighbours (k <= 64), closest first, within max_distance_m.
  // Returns the number found; indices/sq_distances must hold k entries.
  int knn(const Eigen::Vector3f& q, int k, float max_distance_m, int* indices, float* sq_distances_m2) const;

 private:
  struct Node {
    float split = 0;
    std::int32_t dim = -1;           // -1 = leaf
    std::int32_t left = -1, right = -1;
    std::int32_t begin = 0, end = 0;  // leaf range in order_
  };
  int build(int begin, int end, int leaf_size);

  std::vector<Eigen::Vector3f> points_;  // in the tree's order
  std::vector<std::int32_t> order_;      // tree position -> input index
  std::vector<Node> nodes_;
};

}  // namespace aimbot::stack
