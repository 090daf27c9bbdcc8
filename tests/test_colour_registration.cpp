// Colour in registration. Coloured GICP (Park, Zhou & Koltun 2017) in the
// Fast method: the tangent-plane intensity gradient, a textured plane slid
// along itself (geometry cannot see the slide, colour can), known poses from
// perturbed starts, and the graceful fall back to geometry without usable
// colour. The colour-ICP paper's hue/saturation gate and its lookup table.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/stack/color_gate.hpp"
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
using aimbot::test::add_point;
using aimbot::test::corner_scene;
using aimbot::test::textured_plane;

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

TEST(ColorGate, RejectsHueOrSaturationMismatchIgnoresIntensity) {
  const st::ColorGate gate;  // 20 deg, 0.2, greys below 0.15
  auto hs = [](int r, int g, int b) { return st::hue_saturation(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b)); };
  EXPECT_TRUE(gate.compatible(hs(200, 20, 20), hs(100, 10, 10)));   // same red, half the intensity
  EXPECT_FALSE(gate.compatible(hs(200, 20, 20), hs(20, 200, 20)));  // red vs green
  EXPECT_FALSE(gate.compatible(hs(200, 20, 20), hs(200, 150, 150)));  // red vs pink: saturation 0.9 vs 0.25
  EXPECT_TRUE(gate.compatible(hs(250, 5, 20), hs(250, 20, 5)));     // hue wraps at 0/360 deg
  EXPECT_TRUE(gate.compatible(hs(128, 128, 128), hs(30, 31, 30)));   // greys: hue not compared
}

TEST(ColorGate, TableMatchesAnIndependentHsvComputation) {
  // Float HSV by the textbook formula (not the table's integer code path).
  int worst_hue = 0, worst_sat = 0;
  for (std::uint32_t rgb = 0; rgb < (1u << 24); rgb += 7) {
    const int r = static_cast<int>(rgb >> 16), g = static_cast<int>((rgb >> 8) & 255), b = static_cast<int>(rgb & 255);
    const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
    double h = 0;
    if (c > 0) {
      if (mx == r) h = 60.0 * std::fmod((g - b) / c + 6.0, 6.0);
      else if (mx == g) h = 60.0 * ((b - r) / c + 2.0);
      else h = 60.0 * ((r - g) / c + 4.0);
    }
    const double s = mx > 0 ? c / mx : 0.0;
    const st::HueSat t = st::hue_saturation(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b));
    EXPECT_EQ(t, st::hue_saturation_direct(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b)));
    int dh = std::abs(t.hue - static_cast<int>(std::lround(h * 256.0 / 360.0)) % 256);
    if (c > 0) worst_hue = std::max(worst_hue, std::min(dh, 256 - dh));
    worst_sat = std::max(worst_sat, std::abs(t.saturation - static_cast<int>(std::lround(s * 255.0))));
  }
  EXPECT_LE(worst_hue, 1);
  EXPECT_LE(worst_sat, 1);
}

TEST(ColorIcp, MismatchedColoursAreRejectedNotMatched) {
  // Same geometry, every target point green, every source point red: with
  // colour every pair is rejected and the method reports it; without colour
  // it registers. So the gate provably acts on the pairs.
  PointCloud target = corner_scene(0.02, 6), source = aimbot::hal::transformed(target, pose(0, 0, 2, 0.01, 0, 0));
  for (auto& c : target.colors) c = Rgb8(20, 200, 20);
  for (auto& c : source.colors) c = Rgb8(200, 20, 20);
  st::RegistrationOptions o;
  o.method = st::RegistrationMethod::ColorIcp;
  const auto r = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("rejected by colour"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.T_target_source.isApprox(Eigen::Isometry3d::Identity()));
  o.use_color = false;
  const auto g = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  EXPECT_TRUE(g.converged) << g.failure;
  EXPECT_NE(g.note.find("geometry only"), std::string::npos);
}

}  // namespace
