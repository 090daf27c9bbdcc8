// Internals of the registration methods (not part of the public API): the
// GICP pyramid levels, the judgement every method's result goes through and
// the per-method entry points called by register_clouds.
#pragma once

#include <string>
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

// The inlier distance of the checks (see RegistrationOptions::inlier_distance_m);
// spacing_m: the target's median point spacing, used when voxel_m = 0.
double inlier_distance(const RegistrationOptions& options, double spacing_m = 0.0);

// One cloud as the judgement sees it (judge.cpp): at the registration's
// scale (voxel_m; the raw points when 0), unit normals (zero where the
// neighbourhood has no shape); on a target its kd-tree, median spacing,
// roughness (RMS distance of neighbours from a point's tangent plane) and,
// for coloured Fast, intensity gradients; on a source its intensities.
struct JudgeCloud {
  double spacing_m = 0, roughness_m = 0;
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<float> intensity;
  std::vector<Eigen::Vector3f> gradient;
  KdTree tree;
};
// Median distance to the nearest other point over a sample of at most 2000
// points (0 for fewer than two).
double median_spacing(const std::vector<Eigen::Vector3f>& points, const KdTree& tree);
JudgeCloud judge_cloud(const PointCloud& cloud, const RegistrationOptions& options, bool target);
// From Fast's finest target level (no second pass over the raw cloud).
JudgeCloud judge_cloud(const GicpLevel& finest_target_level);
// A source's from its finest Fast level at voxel_m > 0, the same points,
// normals and intensities judge_cloud(source, options, false) makes from the
// raw cloud, without that second pass.
JudgeCloud judge_source_cloud(const GicpLevel& finest_source_level);

struct Judgement {
  double inlier_ratio = 0, rmse_m = 0, plane_rmse_m = 0, direction_share = 0, motion_m = 0, allowed_motion_m = 0;
  int degenerate_directions = 0;
  std::string failure;  // empty: the result passes
  // The inliers' least constrained pose direction, [rotation * radius_m;
  // translation] (unit), about `centroid` (target frame): where a restart
  // probes the result (registration.cpp).
  Eigen::Matrix<double, 6, 1> weakest_direction = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double radius_m = 1.0;
};

// The judgement of registration.hpp for results of one registration call.
class Judge {
 public:
  Judge(const JudgeCloud& source, const JudgeCloud& target, const Eigen::Isometry3d& init, const RegistrationOptions& options);
  // search_rad: rotations the method tried beyond its local basin (Fast's
  // rotated starts), added to the allowed motion as an arc of the source.
  Judgement operator()(const Eigen::Isometry3d& T, double search_rad = 0.0) const;
  double inlier_distance_m() const { return inlier_m_; }

 private:
  const JudgeCloud& source_;
  const JudgeCloud& target_;
  Eigen::Isometry3d init_;
  const RegistrationOptions& o_;
  double inlier_m_ = 0, source_radius_m_ = 0;
  bool colour_ = false;
};

// Method entry points: inputs already validated non-empty. They fill T,
// iterations, converged (method-level), inlier_ratio, rmse_m, failure, note;
// register_clouds applies the judgement and the fallback. `judge` is the
// call's judgement, for the methods' own choices (Fast's extra starts, PCL
// GICP's growing distance); search_rad receives Fast's search rotation.
// register_fast's `source`: make_pyramid(source cloud, options, false, false),
// built once by register_clouds for the first run and its restart.
RegistrationResult register_fast(const std::vector<GicpLevel>& source, const std::vector<GicpLevel>& target,
                                 const Eigen::Isometry3d& init, const RegistrationOptions& options, const Judge& judge,
                                 double& search_rad);
RegistrationResult register_color_icp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& init,
                                      const RegistrationOptions& options);
RegistrationResult register_pcl_gicp(const PointCloud& source, const PointCloud& target, const Eigen::Isometry3d& init,
                                     const RegistrationOptions& options, const Judge& judge);

}  // namespace detail

struct PreparedTarget::Impl {
  PointCloud cloud;
  RegistrationOptions options;  // voxel_m, fast_levels, covariance_neighbours used
  std::vector<detail::GicpLevel> levels;
  detail::JudgeCloud judge;     // every method's results are judged on it
};

}  // namespace aimbot::stack
