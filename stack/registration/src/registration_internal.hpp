// Internals of the registration methods (not part of the public API): the
// GICP pyramid levels, the fit evaluation used by every method's checks and
// the per-method entry points called by register_clouds.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "aimbot/stack/colour_gradient.hpp"
#include "aimbot/stack/kdtree.hpp"
#include "aimbot/stack/registration.hpp"

namespace aimbot::stack {

namespace detail {

// One scale of a cloud: voxel-downsampled points, their kd-tree and their
// plane-regularised covariances; for coloured GICP the mean intensity per
// point (0..1) and, on a target, its tangent-plane gradient (1/m). Either
// colour array is empty when the level carries no colour.
struct GicpLevel {
  double voxel_m = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Matrix3f> covs;
  KdTree tree;
  std::vector<float> intensity;
  std::vector<Eigen::Vector3f> gradient;
};

// Levels coarse -> fine (scales voxel_m * 2^(levels-1) .. voxel_m; one level
// without downsampling when voxel_m <= 0). Covariances from voxel Gaussians;
// knn_fine: the finest level's from the k nearest centroids instead (not
// when the level carries colour: see gicp.cpp).
// build_trees: kd-trees on every level (the target's); without it (a source)
// only where the covariances need one. Colour (options.colour_weight > 0 and
// a cloud with textured colours): intensities on every level, and on a
// target (build_trees) their gradients.
std::vector<GicpLevel> make_pyramid(const PointCloud& cloud, const RegistrationOptions& options, bool knn_fine,
                                    bool build_trees);

struct AlignStats {
  int iterations = 0;
  bool converged = false;   // the update fell below the thresholds
  bool degenerate = false;  // too few pairs or a singular system
};

// The photometric term's state across iterations and levels: its weight
// and gradient floor (RegistrationOptions::colour_*) and the brightness model between the
// views, refitted from every iteration's pairs (the first iteration of a
// run only fits it, so an exposure change never drives a step).
struct ColourState {
  double weight = 0.0;
  double gradient_floor = 30.0;  // 1/m
  BrightnessModel brightness;
  bool brightness_known = false;
};

// Gauss-Newton GICP at one level; T is the current estimate, updated in place.
// colour.weight > 0 with intensities on the source and gradients on the
// target: coloured GICP; colour.brightness is updated in place.
AlignStats gicp_align(const GicpLevel& source, const GicpLevel& target, double max_correspondence_m, int max_iterations,
                      ColourState& colour, Eigen::Isometry3d& T);

struct Fit {
  double inlier_ratio = 0;
  double rmse_m = 0;
};
// Share of `source` points (mapped by T) whose nearest target point lies
// within inlier_m, and the RMS distance of those pairs.
Fit evaluate_fit(const std::vector<Eigen::Vector3f>& source, const KdTree& target, const Eigen::Isometry3d& T,
                 double inlier_m);

// The inlier distance the checks use (see RegistrationOptions::inlier_distance_m).
double inlier_distance(const RegistrationOptions& options);

// Method entry points: inputs already validated non-empty. They fill T,
// iterations, converged (method-level), inlier_ratio, rmse_m, failure, note;
// register_clouds applies the acceptance checks and the fallback.
RegistrationResult register_fast(const PointCloud& source, const std::vector<GicpLevel>& target,
                                 const Eigen::Isometry3d& init, const RegistrationOptions& options);
RegistrationResult register_color_icp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& init,
                                      const RegistrationOptions& options);
RegistrationResult register_pcl_gicp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& init,
                                     const RegistrationOptions& options);

}  // namespace detail

struct PreparedTarget::Impl {
  PointCloud cloud;
  RegistrationOptions options;  // voxel_m, fast_levels, covariance_neighbours used
  std::vector<detail::GicpLevel> levels;
};

}  // namespace aimbot::stack
