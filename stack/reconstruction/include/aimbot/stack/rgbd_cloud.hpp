// An RGB-D frame as a coloured point cloud in the camera's optical frame
// (z forward, x right, y down; pinhole back-projection with the frame's
// intrinsics). Invalid depth (0, NaN) is skipped; `step_px` > 1 keeps every
// step-th pixel in both directions.
#pragma once

#include "aimbot/hal/point_cloud.hpp"
#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

// Edge-preserving depth smoothing before back-projection (the bilateral
// filter of KinectFusion, Newcombe et al. 2011, sec. 3.1): each valid depth
// becomes the weighted mean of valid neighbours within radius_px whose depth
// is within range_sigmas * sigma(z) of it, sigma(z) = noise_k * z^2 (the
// structured-light noise model of Khoshelham & Elberink 2012). Weights are
// Gaussian in pixel distance (sigma radius_px / 2) and in depth difference.
struct DepthSmoothing {
  int radius_px = 2;         // 0 = off
  double noise_k = 0.0015;   // sigma_z = noise_k * z^2 (m^-1)
  double range_sigmas = 3.0;
};

hal::PointCloud rgbd_to_cloud(const hal::RgbdFrame& frame, int step_px = 1, const DepthSmoothing& smoothing = {});

// The smoothed depth image alone (same layout as frame.depth_m).
std::vector<float> smooth_depth(const hal::RgbdFrame& frame, const DepthSmoothing& smoothing);

}  // namespace aimbot::stack
