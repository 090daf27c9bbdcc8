// Per-scan exposure / white-balance correction from overlapping points.
//
// Model: a camera with auto exposure and auto white balance records
// c = g_scan (per channel) * c_true. Two scans seeing the same surface point
// give log g_i - log g_j = log c_j - log c_i per channel. One robust
// measurement per overlapping scan pair (the median log ratio of its matched
// points, so edges and small misalignments do not bias it), then linear least
// squares over all scans with the gauge "mean log gain = 0" (the model keeps
// the average exposure). This is the multi-view form of gain compensation in
// image stitching (Brown & Lowe, "Automatic panoramic image stitching", IJCV
// 2007, sec. 6), applied per RGB channel; unlike the hue/value normalizations
// the original robot tried, it needs no stable hue, so greys and whites work.
//
// Input clouds are in one common (world) frame, already registered.
// Saturated or near-black samples (either end of the 8-bit range) are not
// used: their ratio says nothing about gain.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::stack {

struct ColourCorrectionOptions {
  double match_radius_m = 0.01;   // same-surface test for a point pair
  int min_pairs = 30;             // matched points for a scan pair to count
  int sample_step = 4;            // use every n-th point of the first scan
  int dark_level = 10;            // channel values outside [dark, bright] are skipped
  int bright_level = 245;
};

struct ColourCorrectionResult {
  std::vector<Eigen::Vector3d> gains;   // multiply scan i's colours by gains[i]
  int scan_pairs_used = 0;
  long matched_points = 0;
  double mean_abs_diff_before = 0.0;    // mean |c_i - c_j| per channel (0..255) over matched points
  double mean_abs_diff_after = 0.0;     // the same after applying the gains
};

// `pairs` lists candidate overlapping scans (i < j). Scans without a usable
// pair keep gain 1. Never throws on data.
ColourCorrectionResult estimate_colour_gains(const std::vector<hal::PointCloud>& clouds_world,
                                             const std::vector<std::pair<int, int>>& pairs,
                                             const ColourCorrectionOptions& options = {});

// Multiplies colours by per-channel gains, clamped to 0..255.
void apply_colour_gains(hal::PointCloud& cloud, const Eigen::Vector3d& gains);

}  // namespace aimbot::stack
