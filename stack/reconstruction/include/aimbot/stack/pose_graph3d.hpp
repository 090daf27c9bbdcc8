// SE(3) pose-graph optimization for multi-view refinement of scan poses:
// sparse Levenberg-Marquardt on Eigen with a Huber kernel on robust edges
// (the 3D sibling of stack/slam's SE(2) PoseGraph; Grisetti et al., "A
// tutorial on graph-based SLAM", 2010; Choi, Zhou & Koltun, "Robust
// reconstruction of indoor scenes", CVPR 2015 for the scan-pair graph).
//
// Frames: node i is T_world_i. An edge (i, j) measures Z_ij = T_i^-1 * T_j
// (node j in node i's frame) with a 6x6 information over the residual
// [translation (m); rotation vector (rad)] of Z_ij^-1 * T_i^-1 * T_j.
// Nodes marked fixed anchor the gauge; when none is, node 0 does.
// Failure: never throws on data; a singular system ends with converged = false
// and the best poses so far kept.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimbot::stack {

struct PoseGraph3dEdge {
  int from = 0;
  int to = 0;
  Eigen::Isometry3d measurement = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Identity();
  bool robust = false;  // Huber kernel (loop closures between non-consecutive scans)
};

struct PoseGraph3dOptions {
  int max_iterations = 50;
  double huber_delta = 1.0;  // on the whitened residual norm (sigmas)
  double initial_lambda = 1e-4;
  double relative_decrease = 1e-8;
};

struct PoseGraph3dResult {
  bool converged = false;
  int iterations = 0;
  double initial_chi2 = 0.0;
  double final_chi2 = 0.0;
};

class PoseGraph3d {
 public:
  int add_node(const Eigen::Isometry3d& T_world_node, bool fixed = false);
  void add_edge(const PoseGraph3dEdge& edge);  // AIMBOT_CHECKs node indices
  PoseGraph3dResult optimize(const PoseGraph3dOptions& options = {});

  const std::vector<Eigen::Isometry3d>& poses() const { return poses_; }
  const std::vector<PoseGraph3dEdge>& edges() const { return edges_; }

  // Residual [t; rotvec] of an edge at the given poses (exposed for tests).
  static Eigen::Matrix<double, 6, 1> residual(const Eigen::Isometry3d& T_i, const Eigen::Isometry3d& T_j,
                                              const Eigen::Isometry3d& Z_ij);

 private:
  double chi2(const std::vector<Eigen::Isometry3d>& poses, double huber_delta) const;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<bool> fixed_;
  std::vector<PoseGraph3dEdge> edges_;
};

}  // namespace aimbot::stack
