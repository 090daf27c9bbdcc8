// Multi-scan reconstruction: coloured RGB-D scans with pose estimates in, one
// coloured model and refined scan poses out. Steps (see reconstruction.cpp):
//  1. per scan: range crop, voxel grid, small-cluster removal, optional MLS;
//  2. sequential registration of each scan against the model so far (or the
//     previous scan), seeded by the robot's pose estimate; a registration that
//     fails its checks, or moves the estimate beyond max_correction_*, falls
//     back to the estimate and is reported;
//  3. multi-view refinement: a pose graph over every overlapping scan pair
//     (loop closures included), then the model rebuilt;
//  4. per-scan colour gains from the overlaps (colour_correction.hpp);
//  5. merge on a voxel grid (duplicates at overlaps averaged), optional MLS.
//
// Frames: a scan's points are in its camera's optical frame; poses are
// T_world_camera (world = the frame of the pose estimates). Never throws on
// data: bad scans (empty after filtering, no pose) are reported in `scans`.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/stack/cloud_filters.hpp"
#include "aimbot/stack/colour_correction.hpp"
#include "aimbot/stack/pose_graph3d.hpp"
#include "aimbot/stack/registration.hpp"

namespace aimbot::stack {

struct Scan {
  std::string name;
  double stamp_s = 0.0;
  hal::PointCloud cloud;  // optical frame
  Eigen::Isometry3d T_world_camera_estimate = Eigen::Isometry3d::Identity();
  bool has_pose = true;   // false: no estimate; the previous scan's pose seeds it
};

// What each scan is registered against: the model so far, or the previous
// scan (frame to frame).
enum class RegistrationTarget { kModel, kPrevious };
// How the pose estimates enter (see ReconstructionOptions::pose_prior).
enum class PosePrior { kRelative, kAbsolute };

struct ReconstructionOptions {
  // Method, voxel_m (registration scale), checks. No multi-start search: the
  // pose estimate seeds every pair, so a pair that fails from it has too
  // little overlap, and retrying from rotated starts only costs time.
  // A new view against the model overlaps it only in part: 20 % of its
  // points near the model is still a good registration.
  // Colour (coloured GICP) is off by default here, unlike pairwise: on the
  // scans' smoothed depth geometry alone meets every drive, and colour does
  // not help it. Paper's drives, frame to frame / refined (geometric;
  // colour_weight 0.99): forward 0.22 / 0.07; 0.26 / 0.10 %; lateral
  // 0.40 / 0.21; 0.33 / 0.21 %; circle 0.10 / 0.013; 0.16 / 0.014 % (model
  // RMS 3.6 against 5.7 mm). seed_lab_lateral sets 0.99 (CI runs the path).
  RegistrationOptions registration = [] {
    RegistrationOptions r;
    r.fast_search_deg = 0.0;
    r.min_inlier_ratio = 0.2;
    r.colour_weight = 0.0;
    return r;
  }();
  bool register_scans = true;        // false: the pose estimates as they are
  RegistrationTarget target = RegistrationTarget::kModel;
  int reregister_every = 0;          // >0: every k-th scan also against the scan k back (paper's remedy)
  // Depth noise grows as z^2 (1.35 cm at 3 m, 2.4 cm at 4 m for the Xtion):
  // registration uses everything up to max_range_m (more structure), the
  // model only what is nearer than model_max_range_m (more accuracy).
  double max_range_m = 4.0;
  double model_max_range_m = 3.0;
  double model_voxel_m = 0.01;
  bool cluster_filter = true;
  ClusterFilterOptions cluster;
  bool mls = false;
  MlsOptions mls_options;
  double max_correction_m = 0.30;    // a registration moving its seed more is rejected
  double max_correction_deg = 15.0;
  // How the pose estimates enter: "relative" (wheel odometry: only their
  // increments are trusted; each scan is seeded from the previous one) or
  // "absolute" (a SLAM pose in a consistent map: each scan is seeded by its
  // own estimate, and the pose graph keeps every scan near it within
  // prior_sigma_m / prior_sigma_deg, so no error of the first scan spreads).
  PosePrior pose_prior = PosePrior::kRelative;
  double prior_sigma_m = 0.02;
  double prior_sigma_deg = 1.0;
  bool refine = true;
  double min_overlap = 0.25;         // share of a scan's coarse points near the other scan
  double overlap_voxel_m = 0.05;
  int max_pair_gap = 0;              // >0: only pairs at most this many scans apart
  bool colour_correction = true;
  ColourCorrectionOptions colour;
  bool final_mls = false;
};

struct ScanReport {
  std::string name;
  std::size_t raw_points = 0, filtered_points = 0;
  RegistrationResult registration;   // sequential registration
  bool fell_back = false;            // the pose estimate was kept
  std::string note;                  // why it fell back, or other remarks
};

struct ReconstructionResult {
  hal::PointCloud model;                             // world frame
  std::vector<Eigen::Isometry3d> T_world_camera_sequential;  // after step 2
  std::vector<Eigen::Isometry3d> T_world_camera;     // final (after refinement)
  std::vector<ScanReport> scans;
  int fallbacks = 0;
  int pair_candidates = 0, pair_edges = 0, loop_edges = 0;
  PoseGraph3dResult refinement;
  ColourCorrectionResult colour;
  double seconds_filter = 0.0, seconds_register = 0.0, seconds_refine = 0.0, seconds_merge = 0.0;
};

ReconstructionResult reconstruct(const std::vector<Scan>& scans, const ReconstructionOptions& options);

}  // namespace aimbot::stack
