// Sensor models against geometry: LiDAR ranges in a known room, the camera's
// point cloud on the true surfaces, and the noise statistics.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/sim/simulator.hpp"
#include "test_util.hpp"

namespace aimbot::sim {
namespace {

World room_world() {
  const std::string dir = test::temp_dir("world");
  return load_world(test::write_file(dir + "/room.sdf", test::sdf_world(test::room_models())));
}

// Distance from a 2D point inside the 10 x 8 room along a direction to its walls.
double room_range(double x, double y, double a) {
  const double c = std::cos(a), s = std::sin(a);
  double t = 1e30;
  if (c > 1e-12) t = std::min(t, (10.0 - x) / c);
  if (c < -1e-12) t = std::min(t, -x / c);
  if (s > 1e-12) t = std::min(t, (8.0 - y) / s);
  if (s < -1e-12) t = std::min(t, -y / s);
  return t;
}

TEST(Lidar, NoiseFreeRangesMatchTheRoom) {
  const World w = room_world();
  const Scene scene(w, {});
  LidarConfig cfg;
  cfg.noise_std_m = 0.0;
  cfg.dropout_prob = 0.0;
  cfg.max_range_prob = 0.0;
  const LidarModel lidar(cfg);
  ASSERT_EQ(lidar.beam_count(), 541);
  Rng rng(3);
  for (const double yaw : {0.0, 0.7, -2.0, 3.1}) {
    const double x = 3.3, y = 2.1;
    const Eigen::Isometry3d T = Eigen::Translation3d(x, y, 0.3) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    const hal::LaserScan s = lidar.scan(scene, T, 0.0, rng);
    ASSERT_EQ(s.ranges_m.size(), 541u);
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      const double a = yaw + s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad;
      ASSERT_NEAR(s.ranges_m[i], room_range(x, y, a), 1e-4) << "beam " << i << " yaw " << yaw;
    }
  }
}

TEST(Lidar, NoiseHasTheConfiguredSpreadAndDropoutsAreNaN) {
  const World w = room_world();
  const Scene scene(w, {});
  LidarConfig cfg;
  cfg.noise_std_m = 0.02;
  cfg.dropout_prob = 0.05;
  cfg.max_range_prob = 0.0;
  const LidarModel lidar(cfg);
  Rng rng(5);
  const Eigen::Isometry3d T(Eigen::Translation3d(5, 4, 0.3));
  double sum2 = 0.0;
  int n = 0, nan = 0, total = 0;
  for (int k = 0; k < 40; ++k) {
    const hal::LaserScan s = lidar.scan(scene, T, 0.0, rng);
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i, ++total) {
      if (std::isnan(s.ranges_m[i])) { ++nan; continue; }
      const double e = s.ranges_m[i] - room_range(5, 4, s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad);
      sum2 += e * e;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.001);
  EXPECT_NEAR(static_cast<double>(nan) / total, 0.05, 0.005);
}

TEST(Rgbd, NoiseFreePointCloudLiesOnTheWalls) {
  const World w = room_world();
  const Scene scene(w, {});
  CameraConfig cfg;
  cfg.depth_noise_k = 0.0;
  cfg.disparity_subpixel = 0.0;
  cfg.range_max_m = 20.0;
  const RgbdModel cam(cfg);
  Rng rng(1);
  // Optical frame looking along world +x from (6, 4, 1.1), pitched down 20 degrees.
  Eigen::Matrix3d R_world_camlink = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                    Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d R_camlink_optical;
  R_camlink_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_world_camlink * R_camlink_optical;
  T.translation() = Eigen::Vector3d(6, 4, 1.1);
  const hal::RgbdFrame f = cam.render(scene, T, 0.0, rng);
  const auto& k = f.intrinsics;
  EXPECT_NEAR(k.fx_px, 320.0 / std::tan(29.0 * M_PI / 180.0), 1e-9);
  int valid = 0, on_floor = 0;
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      const float z = f.depth_m[static_cast<std::size_t>(v) * k.width_px + u];
      if (z <= 0.0f) continue;
      ++valid;
      const Eigen::Vector3d p = T * Eigen::Vector3d((u - k.cx_px) / k.fx_px * z, (v - k.cy_px) / k.fy_px * z, z);
      // Inside the room every visible point is on a wall plane or the floor.
      const double d = std::min({std::abs(p.x()), std::abs(p.x() - 10), std::abs(p.y()), std::abs(p.y() - 8), std::abs(p.z())});
      ASSERT_LT(d, 2e-4) << "pixel " << u << "," << v << " at " << p.transpose();
      if (std::abs(p.z()) < 2e-4) ++on_floor;
    }
  EXPECT_GT(valid, 200000);
  EXPECT_GT(on_floor, 1000);
}

TEST(Rgbd, DepthNoiseGrowsWithTheSquareOfRange) {
  const World w = room_world();
  const Scene scene(w, {});
  CameraConfig cfg;
  cfg.disparity_subpixel = 0.0;
  cfg.edge_jump_m = 0.0;
  const RgbdModel cam(cfg);
  Rng rng(2);
  auto spread_at = [&](double range_m) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;  // optical z along world +x
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    T.linear() = R;
    T.translation() = Eigen::Vector3d(10.0 - range_m, 4, 1.25);
    const hal::RgbdFrame f = cam.render(scene, T, 0.0, rng);
    // The central 40 x 40 pixels see the wall x = 10 head-on: true z = range.
    double s2 = 0;
    int n = 0;
    for (int v = 220; v < 260; ++v)
      for (int u = 300; u < 340; ++u) {
        const float z = f.depth_m[static_cast<std::size_t>(v) * 640 + u];
        if (z > 0) { s2 += (z - range_m) * (z - range_m); ++n; }
      }
    return std::sqrt(s2 / n);
  };
  const double s1 = spread_at(1.0), s3 = spread_at(3.0);
  EXPECT_NEAR(s1, cfg.depth_noise_k * 1.0, 0.2 * cfg.depth_noise_k);
  EXPECT_NEAR(s3 / s1, 9.0, 1.5);
}

TEST(Simulator, SameSeedSameReadingsOtherSeedOtherNoise) {
  const World w = room_world();
  const auto robot = hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  auto run = [&](std::uint64_t seed) {
    SimConfig cfg;
    cfg.seed = seed;
    Simulator s(w, robot, cfg, hal::Pose2{3, 3, 0.2});
    s.drive_base().command({0.3, 0.2});
    std::vector<float> ranges;
    for (int i = 0; i < 500; ++i) {
      s.step();
      if (auto scan = s.laser().take_scan()) ranges.insert(ranges.end(), scan->ranges_m.begin(), scan->ranges_m.end());
    }
    return std::make_pair(ranges, s.true_pose().x_m);
  };
  const auto a = run(42), b = run(42), c = run(43);
  ASSERT_EQ(a.first.size(), b.first.size());
  EXPECT_EQ(0, std::memcmp(a.first.data(), b.first.data(), a.first.size() * sizeof(float)));  // NaN-safe
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(0, std::memcmp(a.first.data(), c.first.data(), a.first.size() * sizeof(float)));
}

}  // namespace
}  // namespace aimbot::sim
