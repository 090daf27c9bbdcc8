// SE(2) pose-graph optimization: sparse Levenberg-Marquardt on Eigen with a
// robust (Huber) kernel on loop-closure edges, as in g2o/Karto-style back ends
// (Kümmerle et al., "g2o", ICRA 2011; Grisetti et al., "A tutorial on graph-
// based SLAM", 2010).
//
// Frames: node i is T_map_i (a Pose2 in the map frame). An edge (i, j)
// measures z_ij = T_i^-1 * T_j, i.e. node j expressed in node i's frame, with
// a 3x3 information matrix over (x, y, yaw). Node 0 (or any node marked fixed)
// anchors the gauge.
// Failure: never throws on data; a singular system or no improvement ends the
// iterations with converged = false and the best poses found kept.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/pose2.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  hal::Pose2 measurement;  // T_from^-1 * T_to
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool robust = false;     // Huber kernel (loop closures)
};

// Information of independent (x, y) and yaw errors with these sigmas.
inline Eigen::Matrix3d diagonal_information(double sigma_xy_m, double sigma_yaw_rad) {
  const double ixy = 1.0 / (sigma_xy_m * sigma_xy_m);
  return Eigen::Vector3d(ixy, ixy, 1.0 / (sigma_yaw_rad * sigma_yaw_rad)).asDiagonal();
}

struct PoseGraphOptions {
  int max_iterations = 30;
  double huber_delta = 1.0;     // on the whitened residual norm (sigmas)
  double initial_lambda = 1e-4;
  double relative_decrease = 1e-6;  // stop when chi2 improves less than this fraction
};

struct PoseGraphResult {
  bool converged = false;
  int iterations = 0;
  double initial_chi2 = 0.0;
  double final_chi2 = 0.0;
};

// Planar pose algebra (hal/pose2.hpp), used throughout the stack.
using hal::between;
using hal::compose;
using hal::inverse;
using hal::wrap_angle;

class PoseGraph {
 public:
  int add_node(const hal::Pose2& T_map_node, bool fixed = false);
  void add_edge(const PoseGraphEdge& edge);
  PoseGraphResult optimize(const PoseGraphOptions& options = {});

  const std::vector<hal::Pose2>& poses() const { return poses_; }
  hal::Pose2& pose(int i) { return poses_[static_cast<std::size_t>(i)]; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  std::size_t size() const { return poses_.size(); }
  // Sum of robustified squared whitened residuals at the current poses.
  double chi2(const PoseGraphOptions& options = {}) const;

 private:
  std::vector<hal::Pose2> poses_;
  std::vector<bool> fixed_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace aimbot::stack
