// The reconstruction with coloured registration on the case it is for: a
// camera sliding along a flat, textured wall (the colour-ICP paper's lateral
// drive). Geometry cannot see the slide, so the degeneracy step keeps the
// odometry's (biased) increment there; with the photometric information the
// slide is observed and the registration's result stands.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/stack/reconstruction.hpp"

namespace {

using aimbot::hal::PointCloud;
using Eigen::Isometry3d;
using Eigen::Vector3d;

// Smooth waves and the sharp edges of printed shapes.
std::uint8_t poster(double x, double y) {
  const double edges = std::sin(2 * M_PI * x / 0.23) * std::sin(2 * M_PI * (y + 0.3 * x) / 0.17) > 0.2 ? 0.15 : -0.15;
  const double v = 0.5 + edges + 0.12 * std::sin(2 * M_PI * x / 0.29 + 0.3) * std::cos(2 * M_PI * y / 0.21) +
                   0.08 * std::sin(2 * M_PI * (x + 0.6 * y) / 0.15) + 0.06 * std::cos(2 * M_PI * (y - 0.5 * x) / 0.11);
  return static_cast<std::uint8_t>(std::clamp(255.0 * v, 0.0, 255.0));
}

// What a camera at (x_m, 0, 0), looking along +z, sees of the wall z = 2.5 m
// (58 x 45 deg field of view), with an Xtion's depth noise there
// (0.0015 z^2 = 9.4 mm).
PointCloud wall_view(double x_m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.38, 1.38), v(-1.03, 1.03);
  std::normal_distribution<double> noise(0.0, 0.0094);
  PointCloud c;
  for (int k = 0; k < 120000; ++k) {
    const double x = u(rng), y = v(rng);
    c.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(2.5 + noise(rng)));
    const std::uint8_t t = poster(x + x_m, y);
    c.colors.emplace_back(t, static_cast<std::uint8_t>(0.8 * t), static_cast<std::uint8_t>(0.6 * t + 40));
  }
  return c;
}

double final_error_m(const std::vector<Isometry3d>& T, double step_m) {
  return (T.back().translation() - T.front().translation() - Vector3d(step_m * static_cast<double>(T.size() - 1), 0, 0)).norm();
}

TEST(ColourReconstruction, ColourSeesTheSlideAlongAFlatWallTheOdometryGetsWrong) {
  std::mt19937 rng(11);
  constexpr int kScans = 12;
  constexpr double kStep = 0.05, kOdometryStep = 0.06;  // wheel odometry 20 % long
  std::vector<aimbot::stack::Scan> scans(kScans);
  for (int k = 0; k < kScans; ++k) {
    scans[static_cast<std::size_t>(k)].name = "wall" + std::to_string(k);
    scans[static_cast<std::size_t>(k)].cloud = wall_view(k * kStep, rng);
    scans[static_cast<std::size_t>(k)].T_world_camera_estimate = Isometry3d(Eigen::Translation3d(k * kOdometryStep, 0, 0));
  }
  aimbot::stack::ReconstructionOptions o;
  o.target = aimbot::stack::RegistrationTarget::kPrevious;
  o.refine = false;
  o.cluster_filter = false;
  o.colour_correction = false;
  o.registration.colour_weight = 0.0;
  const auto geometric = aimbot::stack::reconstruct(scans, o);
  o.registration.colour_weight = 0.99;
  o.registration.colour_gradient_floor = 100.0;
  const auto coloured = aimbot::stack::reconstruct(scans, o);
  const double odometry_error = (kOdometryStep - kStep) * (kScans - 1);
  // Geometry only: the slide is degenerate, the odometry's increment stays.
  EXPECT_GT(final_error_m(geometric.T_world_camera_sequential, kStep), 0.7 * odometry_error);
  // The note starts with the number of degenerate directions (0 = none).
  auto degenerate = [](const aimbot::stack::ScanReport& s) { return s.note.empty() ? 0 : std::atoi(s.note.c_str()); };
  for (std::size_t k = 1; k < coloured.scans.size(); ++k) {
    EXPECT_FALSE(coloured.scans[k].fell_back) << coloured.scans[k].name << ": " << coloured.scans[k].note;
    EXPECT_GE(degenerate(geometric.scans[k]), 2) << geometric.scans[k].note;  // the slide and the other in-plane axis
    EXPECT_LT(degenerate(coloured.scans[k]), degenerate(geometric.scans[k])) << coloured.scans[k].note;
  }
  EXPECT_LT(final_error_m(coloured.T_world_camera_sequential, kStep), 0.1 * odometry_error);
}

}  // namespace
