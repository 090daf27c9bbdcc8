// Laser scan matching for incremental motion: point-to-line ICP after
// A. Censi, "An ICP variant using a point-to-line metric", ICRA 2008 (PLICP),
// with trimmed outlier rejection (Chetverikov et al., "The Trimmed Iterative
// Closest Point algorithm", ICPR 2002) and degeneracy handling after
// J. Zhang, M. Kaess, S. Singh, "On degeneracy of optimization-based state
// estimation problems", ICRA 2016 (keep the prior in unobservable directions).
//
// Frames and units: both scans are hal::LaserScan in their own laser frame
// (REP-103, x along angle 0, angles CCW). `delta` is the pose of the current
// scan's laser frame in the reference scan's laser frame: a point p seen in the
// current scan lies at R(delta.yaw) p + (delta.x, delta.y) in the reference
// frame. The initial guess (usually odometry) is in the same convention; a
// caller whose odometry is in base_link converts with the laser mount pose.
// Metres and radians throughout.
//
// Correspondences: each current point is paired with its closest reference
// point j1 and the closer of j1's neighbours in scan order j2 (Censi's two
// closest points); the residual is the distance to the reference line through
// that pair. By default the line's direction is fitted over the neighbouring
// reference points within `line_fit_radius_m` (0 gives Censi's line through
// exactly the two points), which tames the normal noise of closely spaced
// beams. The closest point comes from Censi's exact search over the scan order
// with jump tables; `CorrespondenceSearch::kExhaustive` is the O(N*M) oracle.
//
// Solver: each iteration re-associates at the current estimate, drops the
// worst `trim_fraction` of residuals and takes one Gauss-Newton step (yaw
// linearized), until the step is below the convergence thresholds.
// Degeneracy: J^T J is eigen-decomposed with yaw scaled to metres by the RMS
// range; a direction whose eigenvalue is below `degeneracy_eigenvalue_ratio`
// times the largest is snapped to pure translation (or pure rotation), left
// out of the step and held at the initial guess, and reported. In a straight
// featureless corridor this is the corridor axis: the matcher keeps the
// odometry advance instead of inventing (or zeroing) motion along it.
//
// Failure: never throws on data. Scans with too few valid beams (NaN, inf,
// outside [range_min, range_max], zero beams, inconsistent fields), too few
// inliers or no convergence give converged = false and delta = initial guess.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

enum class CorrespondenceSearch { kFast, kExhaustive };

struct ScanMatcherConfig {
  // A pair whose current point is farther than this from its closest
  // reference point is no correspondence. Bounds the odometry error handled.
  double max_correspondence_dist_m = 0.5;
  // Fraction of the valid current points whose residuals are dropped as
  // outliers each iteration (worst first): occlusions, clutter, new views.
  double trim_fraction = 0.2;
  int max_iterations = 50;
  // Converged when one Gauss-Newton step moves less than both of these.
  double converge_translation_m = 5e-5;
  double converge_rotation_rad = 5e-5;
  // A direction of the information matrix J^T J (rotation scaled to metres by
  // the RMS range) is unobservable when its eigenvalue is below this fraction
  // of the largest one; the estimate keeps the initial guess along it.
  double degeneracy_eigenvalue_ratio = 0.02;
  // Variance (m^2, or rad^2 for a rotation) reported along a degenerate
  // direction: the scan says nothing there, fuse with odometry instead.
  double degenerate_variance = 1e4;
  // Adjacent reference points farther apart than this are not on one surface.
  double max_segment_length_m = 0.4;
  // Reference points within this distance of a segment's midpoint (and
  // connected to it) define its line; 0 uses only the segment's two points.
  double line_fit_radius_m = 0.15;
  // Below these the match is reported as failed.
  int min_valid_points = 20;
  double min_inlier_ratio = 0.3;
  CorrespondenceSearch search = CorrespondenceSearch::kFast;
};

struct ScanMatchResult {
  bool converged = false;
  int iterations = 0;
  double inlier_ratio = 0.0;  // kept correspondences / valid current points
  double rmse_m = 0.0;        // RMS point-to-line residual of the kept pairs
  hal::Pose2 delta;           // current laser frame in the reference laser frame
  // Covariance of (x, y, yaw): sigma^2 (J^T J)^-1 on the observable subspace
  // (sigma from the residuals), `degenerate_variance` along degenerate ones.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  bool degenerate = false;
  // Unit translation direction (reference frame) that the scans cannot
  // observe; zero when not degenerate or when the weak direction is a rotation.
  Eigen::Vector2d degenerate_direction = Eigen::Vector2d::Zero();
};

// The valid beams of a scan as points in its laser frame, sorted by bearing
// in [-pi, pi] (a negative increment or a span across the seam is reordered).
struct ScanPoints {
  std::vector<Eigen::Vector2d> xy_m;
  std::vector<double> bearing_rad;
  std::vector<double> range_m;
};
ScanPoints scan_to_points(const hal::LaserScan& scan);

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherConfig& config = {});

  // Prepares the reference (points, lines, search tables) for many matches.
  void set_reference(const hal::LaserScan& reference);
  // Matches `current` against the reference from `initial_guess`.
  ScanMatchResult match(const hal::LaserScan& current, const hal::Pose2& initial_guess) const;
  // The cost ICP minimizes, at `delta` with correspondences found there: mean
  // squared point-to-line residual of the kept (trimmed) pairs; +inf when
  // there are none or a scan has too few valid points. Exposed so tests can
  // compare with a brute-force search.
  double cost(const hal::LaserScan& current, const hal::Pose2& delta) const;

  // Index into reference_points() of the point closest to q (reference
  // frame) if within max_correspondence_dist_m, else -1.
  int closest_reference(const Eigen::Vector2d& q) const;
  const ScanPoints& reference_points() const { return ref_; }
  const ScanMatcherConfig& config() const { return config_; }

 private:
  struct Pair {
    Eigen::Vector2d p_cur;   // current point, current frame
    Eigen::Vector2d normal;  // unit normal of the reference line
    double offset_m;         // line: normal . x = offset
    double residual_m;
  };
  // Fills `pairs` with the kept (trimmed) correspondences at `delta`.
  void associate(const ScanPoints& cur, const hal::Pose2& delta, std::vector<Pair>& pairs) const;

  ScanMatcherConfig config_;
  ScanPoints ref_;
  // Line of segment (i, i+1): normal . x = offset; seg_valid_ is 0 when the
  // two points are too far apart to lie on one surface.
  std::vector<Eigen::Vector2d> seg_normal_;
  std::vector<double> seg_offset_m_;
  std::vector<char> seg_valid_;
  std::vector<double> ref_pseudo_angle_;  // increasing, orders the walk's start
  // Censi's jump tables: next index up/down with a larger/smaller range.
  std::vector<int> up_bigger_, up_smaller_, down_bigger_, down_smaller_;
};

// Convenience: one match without keeping the prepared reference.
ScanMatchResult match_scans(const hal::LaserScan& reference, const hal::LaserScan& current,
                            const hal::Pose2& initial_guess, const ScanMatcherConfig& config = {});

// Converts a scan-matcher result (current laser frame in the reference laser
// frame, covariance of (x, y, yaw) in that frame) to base_footprint, given the
// laser's mount pose in base_footprint (planar part).
struct BaseIncrement {
  hal::Pose2 delta_base;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};
BaseIncrement laser_increment_to_base(const hal::Pose2& delta_laser, const Eigen::Matrix3d& covariance_laser,
                                      const hal::Pose2& base_T_laser);

}  // namespace aimbot::stack
