// Helpers shared by the registration tests (test_registration.cpp,
// test_colour_registration.cpp, test_register_cli.cpp): poses from degrees
// and metres, pose errors, the starts a known pose is recovered from, a
// synthetic room corner and a textured plane.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/point_cloud.hpp"

namespace aimbot::test {

// Rotation yaw (z) * pitch (y) * roll (x), then the translation (m).
inline Eigen::Isometry3d pose(double roll_deg, double pitch_deg, double yaw_deg, double x, double y, double z) {
  const double k = M_PI / 180.0;
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll_deg * k, Eigen::Vector3d::UnitX());
}
inline double rot_err_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd((a.inverse() * b).linear()).angle() * 180.0 / M_PI;
}
inline double trans_err_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Identity and two starts 8-10 deg and 10-12 cm from the truth.
inline std::vector<Eigen::Isometry3d> perturbed_starts(const Eigen::Isometry3d& T_true) {
  return {Eigen::Isometry3d::Identity(), T_true * pose(4, 4, -8, 0.1, 0.05, -0.05), T_true * pose(-5, 3, 10, -0.1, 0.1, 0.05)};
}

// A room corner (floor + two walls, 2 x 2 m) with a box and a ball on the
// floor: constrains all six degrees of freedom. Colour varies with position.
inline aimbot::hal::PointCloud corner_scene(double spacing_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  aimbot::hal::PointCloud c;
  auto add = [&](const Eigen::Vector3f& p) {
    c.points.push_back(p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
    c.colors.emplace_back(static_cast<std::uint8_t>(100 + 60 * p.x()), static_cast<std::uint8_t>(80 + 70 * p.y()),
                          static_cast<std::uint8_t>(60 + 80 * p.z()));
  };
  const int n = static_cast<int>(2.0 / spacing_m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float u = static_cast<float>(i * spacing_m), v = static_cast<float>(j * spacing_m);
      add({u, v, 0.0f});          // floor
      add({0.0f, u, v});          // wall x = 0
      add({u, 0.0f, v});          // wall y = 0
    }
  for (int i = 0; i < n / 4; ++i)  // box 0.5 m at (1, 1): its top and two sides
    for (int j = 0; j < n / 4; ++j) {
      const float u = static_cast<float>(i * spacing_m), v = static_cast<float>(j * spacing_m);
      add({1.0f + u, 1.0f + v, 0.5f});
      add({1.0f, 1.0f + u, v});
      add({1.0f + u, 1.0f, v});
    }
  for (int k = 0; k < 2000; ++k) {  // ball r = 0.2 m at (0.5, 1.5, 0.2)
    Eigen::Vector3f d(noise(rng), noise(rng), noise(rng));
    d = d.normalized() * 0.2f;
    add(Eigen::Vector3f(0.5f, 1.5f, 0.2f) + d);
  }
  return c;
}

// A poster-like texture fixed to the world: a few incommensurate waves, so
// no shift of a few centimetres looks like another.
inline std::uint8_t texture(const Eigen::Vector3f& p) {
  const double v = 0.5 + 0.16 * std::sin(2 * M_PI * p.x() / 0.31 + 0.4) * std::cos(2 * M_PI * p.y() / 0.23) +
                   0.12 * std::sin(2 * M_PI * (p.x() + 0.7 * p.y()) / 0.17) + 0.1 * std::cos(2 * M_PI * (p.y() - 0.4 * p.x()) / 0.13 + 1.0) +
                   0.08 * std::sin(2 * M_PI * p.z() / 0.19);
  return static_cast<std::uint8_t>(std::clamp(255.0 * v, 0.0, 255.0));
}

inline void add_point(aimbot::hal::PointCloud& c, const Eigen::Vector3f& p, std::mt19937& rng) {
  std::normal_distribution<float> noise(0.0f, 0.001f);
  c.points.push_back(p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
  const std::uint8_t t = texture(p);
  c.colors.emplace_back(t, static_cast<std::uint8_t>(t * 0.9), static_cast<std::uint8_t>(t * 0.8));
}

// The plane z = 0 over [x0, x1] x [y0, y1], textured, 5 mm spacing.
inline aimbot::hal::PointCloud textured_plane(float x0, float x1, float y0, float y1, std::uint32_t seed) {
  std::mt19937 rng(seed);
  aimbot::hal::PointCloud c;
  for (float x = x0; x < x1; x += 0.005f)
    for (float y = y0; y < y1; y += 0.005f) add_point(c, {x, y, 0.0f}, rng);
  return c;
}

}  // namespace aimbot::test
