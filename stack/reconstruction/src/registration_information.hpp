// Internal: how well a registration pins each direction of the pose, and
// what to do in the directions it does not (a camera sliding along a flat
// wall, a floor-only view).
//
// The information is the point-to-plane Gauss-Newton Hessian at the result
// (Censi, "An accurate closed-form estimate of ICP's covariance", ICRA 2007),
// over the source points with a target partner within inlier_m, in the
// ordering [rotation; translation] of a left perturbation in the target
// frame. Neighbouring depth pixels share their errors (quantization,
// calibration), so the pair count overstates the evidence: it is scaled to
// `effective_pairs` independent pairs of the measured point-to-plane RMS.
// One pair (the mean per-pair information over the RMS) gave the lowest
// drift on the paper's forward and lateral drives (25 and 5 were worse:
// 1.16/1.07 % vs 0.89 % forward, 3.53/3.57 % vs 3.19 % lateral).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/stack/kdtree.hpp"

namespace aimbot::stack::detail {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct TargetWithNormals {
  hal::PointCloud cloud;  // with normals
  KdTree tree;
};
TargetWithNormals prepare_normals(const hal::PointCloud& cloud);

// Information of the pose T_target_source (see above); zero when no pairs.
Mat6 registration_information(const hal::PointCloud& source, const TargetWithNormals& target, const Eigen::Isometry3d& T,
                              double inlier_m, double effective_pairs = 1.0);

// Information over [t; rotvec] of the pose-graph residual of an edge whose
// measurement is Z (from the left-perturbation information H of Z).
Mat6 edge_information(const Mat6& H_left, const Eigen::Isometry3d& Z);

// Degeneracy-aware combination (Zhang, Kaess & Singh, "On degeneracy of
// optimization-based state estimation problems", ICRA 2016): in the
// eigen-directions of H weaker than `ratio` times its strongest translation
// direction, the registration result is replaced by the prior (the
// odometry's increment); elsewhere the registration stands. Returns the
// combined T_target_source and how many directions were degenerate.
Eigen::Isometry3d combine_with_prior(const Eigen::Isometry3d& registered, const Mat6& H_left, const Eigen::Isometry3d& prior,
                                     double ratio, int* degenerate_directions = nullptr);

}  // namespace aimbot::stack::detail
