// Pairwise rigid registration of coloured point clouds. Three methods:
//  - ColorIcp: the colour-assisted ICP paper (uniform 1-in-N sampling, kd-tree
//    nearest neighbours, pair rejection by hue/saturation through a 2^24 RGB
//    lookup table, SVD closed form of Arun et al. 1987);
//  - PclGicp: voxel grid + PCL's GICP with the reconstruction robot's adaptive
//    maximum correspondence distance (start ~5 mm, grow until the result
//    passes the judgement below);
//  - Fast (default): our own registration (see registration.cpp for the
//    method and the papers it follows).
//
// Frames: the result T_target_source maps source points into the target
// frame (p_target = T * p_source). The initial guess has the same meaning.
// Failure: never throws on data. Empty/degenerate inputs or a result that
// fails the judgement come back with converged = false and a reason in
// `failure`; T_target_source is then the initial guess (the caller falls
// back to its pose estimate and reports it).
//
// The judgement (judge.cpp), the same for every method, uses only the two
// clouds at the registration's scale (voxel_m; the median point spacing when
// voxel_m = 0), never ground truth. A result is converged only when
//  - overlap: at least min_inlier_ratio of the source's points have a target
//    point within the inlier distance, and their RMS distance is at most
//    max_rmse_m;
//  - fit: the point-to-plane RMS of those pairs is at most
//    roughness_ratio times the target's own roughness (the RMS distance of
//    its neighbouring points from each other's tangent planes at the same
//    scale), clamped to [min_plane_rmse_ratio, max_plane_rmse_ratio] *
//    voxel: surfaces that lie on each other as well as the data allows. A
//    pose off by a degree or two on a small object slides them apart; noisy
//    depth raises the bar only up to the upper clamp;
//  - balance (min_direction_share > 0): in every pose direction the inliers
//    and the source within reach of the target constrain, the inliers carry
//    at least min_direction_share of the information their count would give
//    (a floor matched while the walls and furniture that fix the rest are
//    out of reach: a start too far off);
//  - constraint: unless accept_degenerate, no pose direction is unconstrained
//    by the inliers (a plane, a corridor, a sphere; colour counts for Fast
//    with colour);
//  - motion: the source moved from the initial guess by at most what the
//    method can recover (max_motion_ratio * max_correspondence_m, plus the
//    Fast search's rotations) and at most the source's extent (4 times its
//    RMS radius: a 15 cm bunny moved by more than its diagonal);
//  - consistency (verify_restart): the method, restarted near its result,
//    comes back to it.
#pragma once

#include <memory>
#include <string>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::stack {

using hal::PointCloud;

enum class RegistrationMethod { Fast, ColorIcp, PclGicp };

// Parses "fast" | "color_icp" | "gicp"; throws InputError naming `where` otherwise.
RegistrationMethod parse_registration_method(const std::string& name, const std::string& where);
const char* to_string(RegistrationMethod m);

struct RegistrationOptions {
  RegistrationMethod method = RegistrationMethod::Fast;
  double voxel_m = 0.02;               // downsampling (0 = none)
  double max_correspondence_m = 0.10;  // upper bound on pair distance
  int max_iterations = 50;
  // The judgement (see above; a result failing one check is not converged):
  double min_inlier_ratio = 0.3;       // share of source points with a partner
  double max_rmse_m = 0.05;            // RMS distance of the inlier pairs
  double roughness_ratio = 2.5;        // inlier point-to-plane RMS / target roughness
  double min_plane_rmse_ratio = 0.1;   // ... bounds of that limit, in voxels
  double max_plane_rmse_ratio = 0.5;
  // Balance: weakest direction's inlier information / inlier share. 0 (the
  // library default) turns it off: next to an occluder, surfaces one view
  // reveals lie within reach of the other's and make a right frame-to-frame
  // match look unbalanced; the reconstruction guards such results itself
  // (correction limits, its prior, the multi-view check). The command, with
  // nothing after it, uses 0.15.
  double min_direction_share = 0.0;
  // A direction whose information per inlier (rotations scaled by the
  // source's RMS radius, so a unit normal gives 1) is below this is
  // unconstrained.
  double degenerate_information = 1e-3;
  // true: a degenerate result still converges (reported in
  // degenerate_directions): for callers that combine it with a prior (the
  // reconstruction). false: it fails (the command, which has no prior).
  bool accept_degenerate = true;
  double max_motion_ratio = 2.0;       // RMS motion from the start / max_correspondence_m
  // Consistency: restart the method from the result pushed one inlier
  // distance along its least constrained direction and require it to come
  // back within half an inlier distance (RMS over the source). Catches what
  // no local measure sees: a flat direction with good local fit (a corridor
  // seen along its axis), a texture that pins a slide only to its period.
  // Costs one more run of the method; off by default (the reconstruction's
  // many calls), on in the command.
  bool verify_restart = false;

  // --- added: knobs of the individual methods ---
  // Distance under which a pair counts as an inlier in the checks above
  // (0 = automatic: 2 * voxel_m, at most max_correspondence_m; with
  // voxel_m = 0, 2 * the target's median point spacing, at least 5 mm).
  double inlier_distance_m = 0.0;
  // Fast (multi-scale GICP): scales voxel_m * 2^(levels-1) .. voxel_m; the
  // coarsest level searches pairs up to max_correspondence_m, the finest up to
  // the inlier distance. fast_levels = 0: automatic, the coarsest voxel near
  // max_correspondence_m / 2.5 (1 + floor(log2(max_corr / (2.5 voxel_m))),
  // 1..6). Covariances: voxel Gaussians (moments of the raw points of each
  // cell's 3x3x3 neighbourhood, no search); with voxel_m = 0, or at the
  // target's finest level of a geometric registration whose cloud has fewer
  // than knn_fine_max_points_per_cell raw points per occupied cell, from
  // the covariance_neighbours nearest centroids instead: on sparse clouds the
  // neighbourhood cube is a coarse support (synthetic-room test: 4.5 vs
  // 6.4 cm after refinement; the reconstruction's 2 cm scans have 1 point a
  // cell). On dense ones the search only costs time: bunny at 2 mm (5.6 a
  // cell) 0.09 deg / 0.12 mm either way in 17 instead of 26 ms; smoothed
  // RGB-D at 2 cm (17 a cell) 0.010 vs 0.011 deg. A huge value forces the
  // search (raw noisy depth, geometric: 0.097 vs 0.145 deg), 0 turns it off.
  int fast_levels = 0;
  int covariance_neighbours = 8;
  double knn_fine_max_points_per_cell = 3.0;
  // Fast: raw depth's noise at the finest level. When the median thickness
  // of the voxel neighbourhoods (cloud_ops.hpp) exceeds this fraction of
  // voxel_m, each voxel's point is put on its neighbourhood's plane and its
  // intensity is the neighbourhood's weighted mean (cloud_ops.hpp). Why:
  // structured light's disparity steps leave raw depth in terraces fixed in
  // the camera, so a voxel centroid sits up to half a step off the surface,
  // differently in each view (a bias, not noise), and the colour samples of
  // a voxel are the pixels that noise put there. The threshold lies between
  // raw depth and smoothed depth or laser scans at their usual voxels (the
  // README's "RGB-D pairs with another simulator's noise" gives the
  // medians). Negative: off.
  double fast_denoise_thickness_ratio = 0.15;
  // Fast: extra starts at the coarsest level (rotations of +-fast_search_deg
  // about the source centroid, each axis), tried only when the plain start
  // fails its checks; the start with the best inlier ratio wins. 0 = off.
  double fast_search_deg = 30.0;
  // Fast: coloured GICP (Park, Zhou & Koltun 2017). The objective per level is
  //   (1 - colour_weight) * sum r_geometric^2 + colour_weight * sum r_colour^2
  // (the paper's eq. 17), both residuals in metres: r_geometric the GICP
  // Mahalanobis distance scaled so a plane's normal direction weighs 1 (the
  // point-to-plane distance); r_colour the intensity residual
  // C_target(projected) - B(C_source) (0..1, colour_gradient.hpp) over
  // sqrt(|d|^2 + colour_gradient_floor^2), d the target's intensity gradient
  // (1/m): the offset along a strong edge, the paper's intensity residual
  // scaled by 1/floor on faint texture. B is an affine brightness model
  // (exposure, white balance) refitted every iteration. Applied only when
  // both clouds have colours and the target's are not constant; otherwise,
  // or with colour_weight = 0, the method is geometric GICP unchanged.
  // 0 <= colour_weight < 1; colour_gradient_floor > 0. Why 0.9 and not
  // the 0.99 chosen while raw depth's terraces still biased the geometric
  // term: with the finest level denoised (fast_denoise_thickness_ratio) the
  // point-to-plane residuals are trustworthy, and at 99:1 a few noisy colour
  // edges decided directions geometry measures better (README, "RGB-D pairs
  // with another simulator's noise"); a lower floor saturates sharp edges
  // sooner.
  double colour_weight = 0.9;
  double colour_gradient_floor = 100.0;  // 1/m
  // ColorIcp (the paper): keep 1 source point in sampling_step; reject a pair
  // when the circular hue difference exceeds hue_threshold_deg or the
  // saturation difference exceeds saturation_threshold (0..1). Hue is not
  // compared when both saturations are below min_saturation_for_hue (greys have
  // no stable hue). use_color = false, or a cloud without colours, gives
  // geometry-only ICP (reported in `note`). Stops when the pose update is
  // below 1e-6 m / 1e-6 rad.
  int sampling_step = 10;
  bool use_color = true;
  double hue_threshold_deg = 20.0;
  double saturation_threshold = 0.2;
  double min_saturation_for_hue = 0.15;
  // PclGicp (the reconstruction robot): start at gicp_start_correspondence_m,
  // multiply by gicp_growth_factor until an attempt converges (PCL stopped
  // before gicp_max_iterations and the inlier ratio passes min_inlier_ratio),
  // up to max_correspondence_m; each attempt starts from the initial guess.
  double gicp_start_correspondence_m = 0.005;
  double gicp_growth_factor = 1.5;
  int gicp_max_iterations = 1000;
};

struct RegistrationResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  bool converged = false;
  int iterations = 0;
  double inlier_ratio = 0.0;  // 0..1
  double rmse_m = 0.0;        // final error over inlier pairs
  double seconds = 0.0;       // wall time of this call
  std::string failure;        // empty when converged
  std::string note;           // added: remarks that are not failures (e.g. "no colour: geometry only")
  // The judgement's measures of the returned pose (before a fallback: of the
  // method's own result), see the top of this file:
  double plane_rmse_m = 0.0;        // point-to-plane RMS of the inlier pairs
  double direction_share = 0.0;     // weakest constrained direction's share (1 = balanced)
  int degenerate_directions = 0;    // 0..6 pose directions the inliers leave unconstrained
  double motion_m = 0.0;            // RMS displacement of the source points from the initial guess
  double allowed_motion_m = 0.0;    // the bound on motion_m
};

RegistrationResult register_clouds(const PointCloud& source, const PointCloud& target,
                                   const Eigen::Isometry3d& T_target_source_init,
                                   const RegistrationOptions& options = {});

// --- added: a target prepared once (downsampled levels, kd-trees,
// covariances) for registering many sources to one model. Cheap to copy
// (shared, immutable). The preparation uses options.voxel_m, fast_levels,
// covariance_neighbours, knn_fine_max_points_per_cell and whether colour_weight > 0 (colour gradients);
// register_clouds below must get the same (checked: LogicError otherwise). Only the Fast method gains speed; the
// other methods use the stored target cloud as register_clouds(cloud) would.
class PreparedTarget {
 public:
  PreparedTarget(const PointCloud& target, const RegistrationOptions& options = {});
  const PointCloud& cloud() const;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

RegistrationResult register_clouds(const PointCloud& source, const PreparedTarget& target,
                                   const Eigen::Isometry3d& T_target_source_init,
                                   const RegistrationOptions& options = {});

// Scales for a pair of clouds when the caller has none (the command without
// --voxel / --max-distance), from the data only, in metres. spacing_m: the
// median nearest-neighbour distance of the sparser cloud (over a sample of
// its points); extent_m: the diagonal of the 2nd..98th percentile box of the
// larger one. voxel_m: the scale at which the cloud with more points keeps
// about `point_budget` occupied voxels, never finer than twice the spacing
// (a cell holds a few points) nor coarser than extent / 20;
// max_correspondence_m: extent / 2 (a start half the scene off is still in
// reach; the judgement, not a short search, keeps wrong results out), at
// least 2.5 voxels. Zeros for an empty cloud.
struct RegistrationScales {
  double spacing_m = 0.0, extent_m = 0.0;
  double voxel_m = 0.0, max_correspondence_m = 0.0;
};
RegistrationScales choose_registration_scales(const PointCloud& source, const PointCloud& target,
                                              std::size_t point_budget = 25000);
// The same rule for a caller who gives the voxel: extent_m and
// max_correspondence_m = max(extent / 2, 2.5 * voxel_m), voxel_m as given;
// spacing_m is not measured (0): only the voxel's choice needs it, and
// measuring it builds a k-d tree over every point of both clouds.
RegistrationScales registration_scales_for_voxel(const PointCloud& source, const PointCloud& target, double voxel_m);

}  // namespace aimbot::stack
