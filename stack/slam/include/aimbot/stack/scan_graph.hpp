// Scan-level pose-graph refinement: the back end of Lu & Milios ("Globally
// consistent range scan alignment", Autonomous Robots 1997) and Karto-style
// graph mapping, run after submap SLAM.
//
// Submap SLAM is globally consistent but locally blurred: a scan matched
// against a 5 cm grid inherits the grid's discretisation and the submap's own
// small misalignments (about 2-3 cm between consecutive scans on the MIT and
// Intel logs). Here every scan becomes a node and raw scans are matched
// pairwise with point-to-line ICP (stack/scan_matching, Censi 2008): each scan
// against the next few, and against scans of earlier visits to the same place
// (found from the SLAM estimate, so the ICP starts inside its basin). The
// graph of these measurements, with each match's own information matrix, is
// optimized from the SLAM poses. Pairwise raw-scan constraints are what the
// Kümmerle et al. (2009) reference relations themselves measure.
//
// Frames: poses are T_map_base (input and output, one per scan, same order).
// The laser's mount pose in base is shared by all scans. Metres, radians.
// Failure: never throws on data. Matches that fail their checks (no
// convergence, few inliers, a large residual, a correction beyond what the
// SLAM estimate's error can explain) are dropped and counted. Consecutive
// scans are also tied by a weak prior at their SLAM-relative pose, so the
// graph stays connected and directions no match observes (a corridor's axis)
// keep the SLAM solution.
#pragma once

#include <cstddef>
#include <vector>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/scan_matcher.hpp"

namespace aimbot::stack {

struct ScanGraphOptions {
  // Edges from scan i to the first later scans spacing x 1, 2, 4 ... away
  // (travel or turn, whichever comes first), up to `sequential_partners`.
  int sequential_partners = 3;
  double sequential_spacing_m = 0.1;
  double sequential_spacing_rad = 0.05;
  // Earlier visits: scans within this distance and heading of the scan,
  // at least `loop_min_index_gap` scans back, one per separate visit.
  double loop_radius_m = 1.0;
  double loop_max_yaw_rad = 0.8;
  int loop_min_index_gap = 50;
  int loop_partners = 3;            // visits matched per scan (nearest first)
  // Acceptance of a pairwise match.
  double min_inlier_ratio = 0.6;
  double max_rmse_m = 0.05;
  double max_correction_m = 0.3;    // from the SLAM estimate's relative pose
  double max_correction_rad = 0.1;
  // Added to each match's covariance: its sigma from residuals alone is far
  // below the errors that correlate across beams (mixed pixels, clutter).
  double sigma_floor_m = 0.005;
  double sigma_floor_rad = 0.002;
  // Prior between consecutive scans at their SLAM-relative pose:
  // sigma = floor + slope * motion. Weak next to a match, it decides only
  // directions no match observes.
  double motion_prior_sigma_m = 0.02, motion_prior_sigma_per_m = 0.05;
  double motion_prior_sigma_rad = 0.005, motion_prior_sigma_per_rad = 0.05;
  // Each scan also keeps a weak absolute prior at its SLAM pose (0: none):
  // submap SLAM's closures hold the building's shape at scales no pairwise
  // match reaches (a corridor passed in opposite directions).
  double absolute_prior_sigma_m = 0.1, absolute_prior_sigma_rad = 0.02;
  double huber_delta = 2.0;         // sigmas
  int rounds = 1;                   // match-optimize passes
  ScanMatcherConfig matcher = [] {
    ScanMatcherConfig c;
    c.max_correspondence_dist_m = 0.3;
    c.trim_fraction = 0.15;
    return c;
  }();
};

struct ScanGraphStats {
  std::size_t scans = 0;
  std::size_t sequential_edges = 0, loop_edges = 0, rejected = 0;
  std::size_t unmatched = 0;  // scans with no accepted match to a predecessor
  int rounds = 0;
  bool converged = false;
  double seconds = 0.0;
};

// `scans[k]` is the k-th scan (laser frame), `T_map_base[k]` its SLAM pose.
// Returns the refined poses; `stats` (optional) counts what was matched.
std::vector<hal::Pose2> refine_scan_graph(const std::vector<const hal::LaserScan*>& scans,
                                          const hal::Pose2& T_base_laser, const std::vector<hal::Pose2>& T_map_base,
                                          const ScanGraphOptions& options = {}, ScanGraphStats* stats = nullptr);

}  // namespace aimbot::stack
