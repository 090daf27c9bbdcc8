// Static kd-tree (Friedman, Bentley & Finkel 1977; median split on the
// widest bounding-box dimension as in Arya & Mount's ANN). Points are stored
// in tree order so a leaf scan reads contiguous memory.
#include "aimbot/stack/kdtree.hpp"

#include <algorithm>
#include <numeric>

namespace aimbot::stack {

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size) {
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  points_ = points;
  if (points.empty()) return;
  nodes_.reserve(2 * points.size() / static_cast<std::size_t>(std::max(1, leaf_size / 2)) + 1);
  build(0, static_cast<int>(points.size()), std::max(1, leaf_size));
  // Reorder the points to tree order.
  std::vector<Eigen::Vector3f> sorted(points.size());
  for (std::size_t i = 0; i < order_.size(); ++i) sorted[i] = points[static_cast<std::size_t>(order_[i])];
  points_.swap(sorted);
}

int KdTree::build(int begin, int end, int leaf_size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  for (int i = begin; i < end; ++i) {
    lo = lo.cwiseMin(points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])]);
    hi = hi.cwiseMax(points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])]);
  }
  int dim = 0;
  (hi - lo).maxCoeff(&dim);
  if (end - begin <= leaf_size || hi[dim] - lo[dim] <= 0.0f) {
    nodes_[static_cast<std::size_t>(id)].begin = begin;
    nodes_[static_cast<std::size_t>(id)].end = end;
    return id;
  }
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return points_[static_cast<std::size_t>(a)][dim] < points_[static_cast<std::size_t>(b)][dim]; });
  const float split = points_[static_cast<std::size_t>(order_[static_cast<std::size_t>(mid)])][dim];
  const int left = build(begin, mid, leaf_size);
  const int right = build(mid, end, leaf_size);
  Node& n = nodes_[static_cast<std::size_t>(id)];
  n.dim = dim;
  n.split = split;
  n.left = left;
  n.right = right;
  return id;
}

int KdTree::nearest(const Eigen::Vector3f& q, float max_distance_m, float* sq_distance_m2) const {
  int idx = -1;
  float d2 = 0;
  if (knn(q, 1, max_distance_m, &idx, &d2) == 0) return -1;
  if (sq_distance_m2) *sq_distance_m2 = d2;
  return idx;
}

int KdTree::knn(const Eigen::Vector3f& q, int k, float max_distance_m, int* indices, float* sq_distances_m2) const {
  if (nodes_.empty() || k <= 0) return 0;
  k = std::min(k, 64);
  int found = 0;
  float worst = max_distance_m * max_distance_m;  // prune radius (squared)
  // Iterative descent with an explicit stack; each entry carries the
  // per-axis offsets from the query to the node's cell, so its bound is the
  // exact squared distance to that cell (Arya & Mount's incremental distance).
  struct Item { int node; float bound; float off[3]; };
  Item stack[64];
  int top = 0;
  stack[top++] = {0, 0.0f, {0.0f, 0.0f, 0.0f}};
  while (top > 0) {
    Item it = stack[--top];
    if (it.bound > worst) continue;
    const Node* n = &nodes_[static_cast<std::size_t>(it.node)];
    while (n->dim >= 0) {
      const float diff = q[n->dim] - n->split;
      const int near = diff < 0 ? n->left : n->right;
      const int far = diff < 0 ? n->right : n->left;
      const float b = it.bound - it.off[n->dim] * it.off[n->dim] + diff * diff;
      if (b <= worst && top < 64) {
        stack[top] = {far, b, {it.off[0], it.off[1], it.off[2]}};
        stack[top].off[n->dim] = diff;
        ++top;
      }
      n = &nodes_[static_cast<std::size_t>(near)];
    }
    for (int i = n->begin; i < n->end; ++i) {
      const float d2 = (points_[static_cast<std::size_t>(i)] - q).squaredNorm();
      if (d2 > worst || (found == k && d2 >= sq_distances_m2[k - 1])) continue;
      // Insert into the sorted list.
      int j = found < k ? found++ : k - 1;
      while (j > 0 && sq_distances_m2[j - 1] > d2) {
        sq_distances_m2[j] = sq_distances_m2[j - 1];
        indices[j] = indices[j - 1];
        --j;
      }
      sq_distances_m2[j] = d2;
      indices[j] = order_[static_cast<std::size_t>(i)];
      if (found == k) worst = std::min(worst, sq_distances_m2[k - 1]);
    }
  }
  return found;
}

}  // namespace aimbot::stack
