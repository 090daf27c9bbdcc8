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
// With colour (the registration was coloured GICP, Park et al. 2017) the
// photometric term's information is added, normalised by its own measured
// RMS the same way: the texture on a wall is what pins a slide along it, so
// leaving it out would call that direction degenerate and throw the colour
// registration's result away there.
#pragma once

#include <vector>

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
  std::vector<float> intensity;           // 0..1 per point; empty without colour
  std::vector<Eigen::Vector3f> gradient;  // tangent-plane intensity gradient (1/m); empty without colour
};
// colour: also intensities and their gradients, when the cloud has textured
// colours (colour_gradient.hpp).
TargetWithNormals prepare_normals(const hal::PointCloud& cloud, bool colour = false);

// Information of the pose T_target_source (see above), its geometric and
// photometric parts; zero when no pairs. The photometric part is non-zero
// when the target has gradients and the source colours; its residuals are
// in metres as the registration weighs them
// (RegistrationOptions::colour_gradient_floor, 1/m).
struct RegistrationInformation {
  Mat6 geometric = Mat6::Zero();
  Mat6 photometric = Mat6::Zero();
  Mat6 total() const { return geometric + photometric; }
};
RegistrationInformation registration_information(const hal::PointCloud& source, const TargetWithNormals& target,
                                                 const Eigen::Isometry3d& T, double inlier_m, double colour_gradient_floor,
                                                 double effective_pairs = 1.0);

// Information over [t; rotvec] of the pose-graph residual of an edge whose
// measurement is Z (from the left-perturbation information H of Z).
Mat6 edge_information(const Mat6& H_left, const Eigen::Isometry3d& Z);

// Degeneracy-aware combination (Zhang, Kaess & Singh, "On degeneracy of
// optimization-based state estimation problems", ICRA 2016): in the
// eigen-directions of H weaker than `ratio` times its strongest translation
// direction, the registration result is replaced by the prior (the
// odometry's increment); elsewhere the registration stands. H is the total
// information (geometric + photometric): a slide along a textured wall is
// observed by the colour term alone. Judging each term on its own scale
// (a direction is kept when either term pins it relative to its own
// strongest direction) drifted more on the lateral drive (1.15 % vs 0.42 %
// frame to frame): per pair, colour pins a slide 30-50x less tightly than
// the wall pins its normal, and weaker than the odometry there. Returns the
// combined T_target_source and how many directions were degenerate.
Eigen::Isometry3d combine_with_prior(const Eigen::Isometry3d& registered, const Mat6& H_left, const Eigen::Isometry3d& prior,
                                     double ratio, int* degenerate_directions = nullptr);

}  // namespace aimbot::stack::detail
