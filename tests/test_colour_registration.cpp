// Coloured GICP (Park, Zhou & Koltun 2017) in the Fast method: the
// tangent-plane intensity gradient, a textured plane slid along itself
// (geometry cannot see the slide, colour can), known poses from perturbed
// starts, and the graceful fall back to geometry without usable colour.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/stack/colour_gradient.hpp"
#include "aimbot/stack/kdtree.hpp"
#include "aimbot/stack/registration.hpp"
#include "registration_test_util.hpp"

namespace {

using aimbot::hal::PointCloud;
using aimbot::hal::Rgb8;
namespace st = aimbot::stack;

using aimbot::test::pose;
using aimbot::test::rot_err_deg;
using aimbot::test::trans_err_m;

// A poster-like texture fixed to the world: a few incommensurate waves, so
// no shift of a few centimetres looks like another.
std::uint8_t texture(const Eigen::Vector3f& p) {
  const double v = 0.5 + 0.16 * std::sin(2 * M_PI * p.x() / 0.31 + 0.4) * std::cos(2 * M_PI * p.y() / 0.23) +
                   0.12 * std::sin(2 * M_PI * (p.x() + 0.7 * p.y()) / 0.17) + 0.1 * std::cos(2 * M_PI * (p.y() - 0.4 * p.x()) / 0.13 + 1.0) +
                   0.08 * std::sin(2 * M_PI * p.z() / 0.19);
  return static_cast<std::uint8_t>(std::clamp(255.0 * v, 0.0, 255.0));
}

void add_point(PointCloud& c, const Eigen::Vector3f& p, std::mt19937& rng) {
  std::normal_distribution<float> noise(0.0f, 0.001f);
  c.points.push_back(p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
  const std::uint8_t t = texture(p);
  c.colors.emplace_back(t, static_cast<std::uint8_t>(t * 0.9), static_cast<std::uint8_t>(t * 0.8));
}

// The plane z = 0 over [x0, x1] x [y0, y1], textured, 5 mm spacing.
PointCloud textured_plane(float x0, float x1, float y0, float y1, std::uint32_t seed) {
  std::mt19937 rng(seed);
  PointCloud c;
  for (float x = x0; x < x1; x += 0.005f)
    for (float y = y0; y < y1; y += 0.005f) add_point(c, {x, y, 0.0f}, rng);
  return c;
}

// Floor and two walls (2 x 2 m), textured: all six degrees of freedom seen.
PointCloud textured_corner(std::uint32_t seed) {
  std::mt19937 rng(seed);
  PointCloud c;
  for (float u = 0; u < 2.0f; u += 0.01f)
    for (float v = 0; v < 2.0f; v += 0.01f) {
      add_point(c, {u, v, 0.0f}, rng);
      add_point(c, {0.0f, u, v}, rng);
      add_point(c, {u, 0.0f, v}, rng);
    }
  return c;
}

TEST(ColourRegistration, TangentGradientOfALinearRamp) {
  // Intensity rising 0.5 per metre along x on a tilted plane: the fitted
  // gradient is that slope projected onto the plane, nothing along the normal.
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  std::vector<Eigen::Vector3f> pts, normals;
  std::vector<float> c;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const Eigen::Vector3d p = 0.01 * (i * u + j * w);
      pts.push_back(p.cast<float>());
      normals.push_back(n.cast<float>());
      c.push_back(static_cast<float>(0.2 + 0.5 * p.x()));
    }
  const st::KdTree tree(pts);
  const auto g = st::colour_gradients_from_normals(pts, c, normals, tree, 10, 0.05f);
  const Eigen::Vector3d expected = (Eigen::Matrix3d::Identity() - n * n.transpose()) * Eigen::Vector3d(0.5, 0, 0);
  for (std::size_t i : {0ul, 450ul, 899ul}) {
    EXPECT_LT((g[i].cast<double>() - expected).norm(), 0.01 * expected.norm()) << g[i].transpose();
    EXPECT_NEAR(g[i].cast<double>().dot(n), 0.0, 1e-4);
  }
}

TEST(ColourRegistration, ColourRecoversASlideAlongATexturedPlaneGeometryCannot) {
  // The source sees the middle of the plane, 4 cm and 2.5 cm along it and
  // 1.5 deg about its normal from the target: nothing in the geometry moves.
  const PointCloud target = textured_plane(-1.0f, 1.0f, -1.0f, 1.0f, 1);
  const Eigen::Isometry3d T_true = pose(0, 0, 1.5, 0.04, -0.025, 0.0);
  const PointCloud source = aimbot::hal::transformed(textured_plane(-0.6f, 0.6f, -0.5f, 0.5f, 2), T_true.inverse());
  st::RegistrationOptions o;
  o.colour_weight = 0.0;
  const auto geometric = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_GT(trans_err_m(geometric.T_target_source, T_true), 0.03) << "geometry alone should not see the slide";
  o.colour_weight = st::RegistrationOptions{}.colour_weight;  // the default
  const auto coloured = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_TRUE(coloured.converged) << coloured.failure;
  EXPECT_LT(trans_err_m(coloured.T_target_source, T_true), 0.003) << coloured.T_target_source.matrix();
  EXPECT_LT(rot_err_deg(coloured.T_target_source, T_true), 0.2);
}

TEST(ColourRegistration, RecoversKnownPosesFromPerturbedStarts) {
  const PointCloud target = textured_corner(3);
  const Eigen::Isometry3d T_true = pose(3, -2, 12, 0.12, -0.08, 0.05);
  const PointCloud source = aimbot::hal::transformed(textured_corner(4), T_true.inverse());
  st::RegistrationOptions o;
  o.max_correspondence_m = 0.5;  // colour on by default
  const st::PreparedTarget prepared(target, o);
  for (const auto& init : aimbot::test::perturbed_starts(T_true)) {
    const auto r = st::register_clouds(source, prepared, init, o);
    EXPECT_TRUE(r.converged) << r.failure;
    EXPECT_LT(rot_err_deg(r.T_target_source, T_true), 0.2) << init.matrix();
    EXPECT_LT(trans_err_m(r.T_target_source, T_true), 0.003) << r.T_target_source.matrix();
  }
}

TEST(ColourRegistration, WithoutUsableColourItIsGeometricGicp) {
  // No colours, one constant colour, or a coloured source on a bare target:
  // exactly the geometric result, with or without colour_weight.
  const PointCloud target = textured_corner(5);
  const Eigen::Isometry3d T_true = pose(1, 0, 4, 0.05, 0.02, 0);
  const PointCloud source = aimbot::hal::transformed(textured_corner(6), T_true.inverse());
  st::RegistrationOptions geometric, coloured;
  geometric.colour_weight = 0.0;
  coloured.colour_weight = 0.99;
  PointCloud grey_t = target, grey_s = source, bare_t = target, bare_s = source;
  for (auto& c : grey_t.colors) c = Rgb8(90, 90, 90);
  for (auto& c : grey_s.colors) c = Rgb8(120, 120, 120);
  bare_t.colors.clear();
  bare_s.colors.clear();
  const std::pair<const PointCloud*, const PointCloud*> cases[] = {{&bare_s, &bare_t}, {&grey_s, &grey_t}, {&source, &bare_t}};
  for (const auto& [s, t] : cases) {
    const auto a = st::register_clouds(*s, *t, Eigen::Isometry3d::Identity(), geometric);
    const auto b = st::register_clouds(*s, *t, Eigen::Isometry3d::Identity(), coloured);
    EXPECT_TRUE(a.converged && b.converged) << a.failure << " / " << b.failure;
    EXPECT_TRUE(a.T_target_source.isApprox(b.T_target_source, 1e-12));
  }
  // A bare source on a textured target: geometric GICP (on the target's
  // voxel covariances, prepared for colour before the source was known).
  const auto c = st::register_clouds(bare_s, target, Eigen::Isometry3d::Identity(), coloured);
  EXPECT_TRUE(c.converged) << c.failure;
  EXPECT_LT(rot_err_deg(c.T_target_source, T_true), 0.2);
  EXPECT_LT(trans_err_m(c.T_target_source, T_true), 0.003);
  st::RegistrationOptions bad = coloured;
  bad.colour_weight = 1.0;
  EXPECT_FALSE(st::register_clouds(source, target, Eigen::Isometry3d::Identity(), bad).converged);
}

}  // namespace
