// Depth smoothing before back-projection: it must remove the structured-light
// sensor's disparity terraces (the cause of the forward drive's drift) while
// keeping depth edges and invalid pixels as they are.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/stack/rgbd_cloud.hpp"

namespace aimbot::stack {
namespace {

hal::RgbdFrame empty_frame() {
  hal::RgbdFrame f;
  f.intrinsics.width_px = 640;
  f.intrinsics.height_px = 480;
  f.intrinsics.fx_px = f.intrinsics.fy_px = 577.3;  // the Xtion's 58 deg
  f.intrinsics.cx_px = 319.5;
  f.intrinsics.cy_px = 239.5;
  f.depth_m.assign(640 * 480, 0.0f);
  return f;
}

// The Xtion's reading of a true depth: noise 0.0015 z^2 (Khoshelham &
// Elberink 2012), then disparity in 1/8 pixel steps over a 7.5 cm baseline.
float xtion_reading(double z, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double fb = 577.3 * 0.075 * 8.0;
  const double noisy = z + n(rng) * 0.0015 * z * z;
  return static_cast<float>(fb / std::round(fb / noisy));
}

// A wall 3 m ahead turned 40 deg about the vertical axis: depth varies
// across the image (2.1-4 m), so quantization cuts it into terraces.
struct SlantedWall {
  hal::RgbdFrame truth = empty_frame(), reading = empty_frame();
  explicit SlantedWall(unsigned seed) {
    std::mt19937 rng(seed);
    const double slope = std::tan(40.0 * M_PI / 180.0);
    const auto& k = truth.intrinsics;
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u) {
        // Plane z = 3 + slope * x; along the ray x = z (u - cx) / fx.
        const double z = 3.0 / (1.0 - slope * (u - k.cx_px) / k.fx_px);
        const std::size_t i = static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u);
        if (z > 4.0) continue;  // beyond the sensor's range: invalid (0)
        truth.depth_m[i] = static_cast<float>(z);
        reading.depth_m[i] = xtion_reading(z, rng);
      }
  }
};

struct DepthError {
  double mean_m = 0, rms_m = 0;
};

// Over columns [u0, u1) of rows 10..469 where the true depth is in
// [z0, z1] (by default away from the 4 m cut, where the window is one-sided).
DepthError error(const std::vector<float>& depth, const hal::RgbdFrame& truth, int u0 = 10, int u1 = 630, float z0 = 0.0f,
                 float z1 = 3.95f) {
  DepthError e;
  int n = 0;
  for (int v = 10; v < 470; ++v)
    for (int u = u0; u < u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u);
      if (truth.depth_m[i] <= z0 || truth.depth_m[i] > z1) continue;
      const double d = depth[i] - truth.depth_m[i];
      e.mean_m += d;
      e.rms_m += d * d;
      ++n;
    }
  e.mean_m /= n;
  e.rms_m = std::sqrt(e.rms_m / n);
  return e;
}

TEST(DepthSmoothing, RemovesDisparityTerracesWithoutBias) {
  const SlantedWall wall(7);
  const DepthError raw = error(wall.reading.depth_m, wall.truth);
  // The kernel as wide as the noise only (the earlier default): terraces stay.
  const DepthError narrow = error(smooth_depth(wall.reading, DepthSmoothing{2, 0.0015, 3.0}), wall.truth);
  const DepthError smoothed = error(smooth_depth(wall.reading, DepthSmoothing{}), wall.truth);
  EXPECT_GT(raw.rms_m, 0.008);  // the test's sensor is as bad as the real one (1.4 cm at 3 m)
  // Measured: raw 15 mm RMS, narrow 12 mm, smoothed 2.9 mm, mean 4 um.
  EXPECT_LT(smoothed.rms_m, 0.5 * narrow.rms_m) << "raw " << raw.rms_m << ", narrow " << narrow.rms_m << ", smoothed " << smoothed.rms_m
                                                << " (mean " << smoothed.mean_m << ")";
  EXPECT_LT(smoothed.rms_m, 0.004);
  EXPECT_LT(std::abs(smoothed.mean_m), 0.001);
}

// Where the window is one-sided: at the image's left border (depth grows
// 2 mm a pixel across it) and where the wall leaves the 4 m range (8 mm a
// pixel, invalid beyond). Measured: a plain mean of the window moves them
// by 1.7 and 4.3 mm on average, the plane fit in inverse depth by 0.07 and
// 0.22 mm.
TEST(DepthSmoothing, UnbiasedWhereTheWindowIsCut) {
  const SlantedWall wall(9);
  const std::vector<float> smoothed = smooth_depth(wall.reading, DepthSmoothing{});
  const DepthError border = error(smoothed, wall.truth, 0, 2);
  const DepthError range_cut = error(smoothed, wall.truth, 0, 640, 3.97f, 4.0f);
  EXPECT_LT(std::abs(border.mean_m), 0.0007) << "rms " << border.rms_m;
  EXPECT_LT(std::abs(range_cut.mean_m), 0.0015) << "rms " << range_cut.rms_m;
}

TEST(DepthSmoothing, KeepsDepthEdgesAndInvalidPixels) {
  hal::RgbdFrame f = empty_frame();
  // Left: 2.0 m; right: 2.5 m; a hole of invalid pixels; one lone valid pixel.
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) f.depth_m[static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u)] = u < 320 ? 2.0f : 2.5f;
  for (int v = 100; v < 140; ++v)
    for (int u = 100; u < 140; ++u) f.depth_m[static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u)] = 0.0f;
  f.depth_m[120 * 640 + 120] = 2.2f;
  const std::vector<float> out = smooth_depth(f, DepthSmoothing{});
  for (int v = 200; v < 280; ++v) {
    EXPECT_FLOAT_EQ(out[static_cast<std::size_t>(v) * 640 + 319], 2.0f);  // beside the edge, own side only
    EXPECT_FLOAT_EQ(out[static_cast<std::size_t>(v) * 640 + 320], 2.5f);
  }
  EXPECT_EQ(out[110 * 640 + 110], 0.0f);        // invalid stays invalid
  EXPECT_FLOAT_EQ(out[120 * 640 + 120], 2.2f);  // no valid neighbour within the gate: itself
  EXPECT_EQ(smooth_depth(f, DepthSmoothing{0}), f.depth_m);  // radius 0: off
}

TEST(DepthSmoothing, CloudOfSmoothedDepth) {
  const SlantedWall wall(8);
  const hal::PointCloud raw = rgbd_to_cloud(wall.reading, 4, DepthSmoothing{0});
  const hal::PointCloud smoothed = rgbd_to_cloud(wall.reading, 4);
  ASSERT_EQ(raw.size(), smoothed.size());
  ASSERT_GT(raw.size(), 10000u);  // of 160 x 120 (the far side is beyond 4 m)
  // Points stay on their pixel's ray (x / z and y / z unchanged).
  for (std::size_t i = 0; i < raw.size(); i += 97) {
    EXPECT_NEAR(raw.points[i].x() / raw.points[i].z(), smoothed.points[i].x() / smoothed.points[i].z(), 1e-6);
    EXPECT_NEAR(raw.points[i].y() / raw.points[i].z(), smoothed.points[i].y() / smoothed.points[i].z(), 1e-6);
  }
}

}  // namespace
}  // namespace aimbot::stack
