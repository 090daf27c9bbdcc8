// GraphSlam's submap record and a helper, shared by its source files (not an
// interface).
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/branch_and_bound.hpp"
#include "aimbot/stack/graph_slam.hpp"
#include "aimbot/stack/probability_grid.hpp"
#include "aimbot/stack/submap_field.hpp"

namespace aimbot::stack {

namespace graph_slam_detail {
// p (metres, in T's child frame) in T's parent frame.
inline Eigen::Vector2d apply(const hal::Pose2& T, const Eigen::Vector2d& p) {
  const double c = std::cos(T.yaw_rad), s = std::sin(T.yaw_rad);
  return {c * p.x() - s * p.y() + T.x_m, s * p.x() + c * p.y() + T.y_m};
}
}  // namespace graph_slam_detail

struct GraphSlam::Submap {
  int anchor = 0;  // node whose frame the grid lives in
  // The log-odds grid, while scans are inserted; a finished submap keeps its
  // matching fields only (loop closure needs nothing else), so memory grows
  // with the surfaces mapped rather than with the area every submap swept.
  std::unique_ptr<ProbabilityGrid> grid;
  int keyframes = 0;
  bool finished = false;
  std::vector<int> nodes;
  Eigen::Vector2d centre_sum = Eigen::Vector2d::Zero();  // of node positions in the anchor frame
  std::unique_ptr<SubmapField> fine, coarse;
  std::unique_ptr<PrecomputedField> precomputed;  // for wide searches, built when first needed
  bool dirty = true;
  explicit Submap(double res) : grid(std::make_unique<ProbabilityGrid>(res)) {}
  // Mean of its nodes' positions, in the anchor frame (nodes not empty).
  Eigen::Vector2d centre() const { return centre_sum / static_cast<double>(nodes.size()); }
  // Fine and max-pooled fields, rebuilt after the grid changed.
  void update_fields(double sigma) {
    if (!dirty && fine) return;
    fine = std::make_unique<SubmapField>(*grid, sigma);
    coarse = std::make_unique<SubmapField>(fine->max_pooled(4));
    dirty = false;
  }
};

}  // namespace aimbot::stack
