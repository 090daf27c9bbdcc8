// Pairwise registration: known poses recovered from perturbed starts on
// synthetic scenes (small_gicp's test style), the colour gate and its table,
// the closed-form SVD fit, the real bunny pair, and bad input reported as a
// fallback (never a crash, never a silent acceptance).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/stanford_conf.hpp"
#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/color_gate.hpp"
#include "aimbot/stack/registration.hpp"
#include "aimbot/stack/rigid_fit.hpp"
#include "registration_test_util.hpp"
#include "test_util.hpp"

namespace {

using aimbot::hal::PointCloud;
using aimbot::hal::Rgb8;
namespace st = aimbot::stack;

using aimbot::test::pose;
using aimbot::test::rot_err_deg;
using aimbot::test::trans_err_m;

// A room corner (floor + two walls, 2 x 2 m) with a box and a ball on the
// floor: constrains all six degrees of freedom. Colour varies with position.
PointCloud corner_scene(double spacing_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  PointCloud c;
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

TEST(Registration, FastRecoversKnownPosesFromPerturbedStarts) {
  const PointCloud target = corner_scene(0.01, 1);
  const Eigen::Isometry3d T_true = pose(3, -2, 12, 0.12, -0.08, 0.05);
  // The source sees the same scene (other noise) in its own frame.
  const PointCloud source = aimbot::hal::transformed(corner_scene(0.01, 2), T_true.inverse());
  // Fast, 2 cm voxels; the identity start is 12 deg off, which moves the far
  // end of the 2 m scene by 0.4 m: the coarse search must reach that far.
  st::RegistrationOptions o;
  o.max_correspondence_m = 0.5;
  const st::PreparedTarget prepared(target, o);
  for (const auto& init : aimbot::test::perturbed_starts(T_true)) {
    const auto r = st::register_clouds(source, prepared, init, o);
    EXPECT_TRUE(r.converged) << r.failure;
    EXPECT_LT(rot_err_deg(r.T_target_source, T_true), 0.2) << init.matrix();
    EXPECT_LT(trans_err_m(r.T_target_source, T_true), 0.003) << r.T_target_source.matrix() << "\n" << r.note;
    EXPECT_GT(r.inlier_ratio, 0.8);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(Registration, PreparedTargetGivesTheSameResultAndChecksItsOptions) {
  const PointCloud target = corner_scene(0.02, 3);
  const PointCloud source = aimbot::hal::transformed(target, pose(0, 0, 5, 0.05, 0, 0));
  st::RegistrationOptions o;
  const auto a = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
  const auto b = st::register_clouds(source, st::PreparedTarget(target, o), Eigen::Isometry3d::Identity(), o);
  EXPECT_TRUE(a.T_target_source.isApprox(b.T_target_source, 1e-9));
  st::RegistrationOptions other = o;
  other.voxel_m = 0.05;
  EXPECT_THROW(st::register_clouds(source, st::PreparedTarget(target, o), Eigen::Isometry3d::Identity(), other),
               aimbot::LogicError);
}

TEST(Registration, PclGicpAndColorIcpRecoverASmallOffset) {
  const PointCloud target = corner_scene(0.01, 4);
  const Eigen::Isometry3d T_true = pose(1, 0, 3, 0.02, -0.01, 0.0);
  const PointCloud source = aimbot::hal::transformed(corner_scene(0.01, 5), T_true.inverse());
  for (const auto m : {st::RegistrationMethod::PclGicp, st::RegistrationMethod::ColorIcp}) {
    st::RegistrationOptions o;
    o.method = m;
    o.max_iterations = 200;
    const auto r = st::register_clouds(source, target, Eigen::Isometry3d::Identity(), o);
    EXPECT_TRUE(r.converged) << st::to_string(m) << ": " << r.failure;
    EXPECT_LT(rot_err_deg(r.T_target_source, T_true), 0.5) << st::to_string(m);
    EXPECT_LT(trans_err_m(r.T_target_source, T_true), 0.01) << st::to_string(m);
  }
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

TEST(RigidFit, SvdMatchesTheTruthAndBeatsEveryNearbyPose) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  const Eigen::Isometry3d T = pose(20, -35, 140, 1, -2, 0.5);
  std::vector<Eigen::Vector3d> p, q, qn;
  for (int i = 0; i < 100; ++i) {
    p.emplace_back(n01(rng), n01(rng), n01(rng));
    q.push_back(T * p.back());
    qn.push_back(q.back() + 0.05 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)));
  }
  bool ok = false;
  EXPECT_TRUE(st::fit_rigid_svd(p, q, &ok).isApprox(T, 1e-9));
  EXPECT_TRUE(ok);
  // With noise: brute force over small perturbations never finds a lower cost.
  const Eigen::Isometry3d F = st::fit_rigid_svd(p, qn);
  auto cost = [&](const Eigen::Isometry3d& X) {
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) s += (qn[i] - X * p[i]).squaredNorm();
    return s;
  };
  const double best = cost(F);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d w(n01(rng), n01(rng), n01(rng)), v(n01(rng), n01(rng), n01(rng));
    const Eigen::Isometry3d D = Eigen::Translation3d(1e-3 * v) * Eigen::AngleAxisd(1e-3 * w.norm(), w.normalized());
    EXPECT_GE(cost(D * F), best - 1e-12);
  }
  EXPECT_GT(F.linear().determinant(), 0.0);
  // Collinear points: the rotation about the line is undetermined.
  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  st::fit_rigid_svd(line, line, &ok);
  EXPECT_FALSE(ok);
}

TEST(Registration, BadInputIsAReportedFallback) {
  const PointCloud scene = corner_scene(0.02, 8);
  const Eigen::Isometry3d init = pose(0, 0, 3, 0.1, 0.2, 0.0);
  for (const auto m : {st::RegistrationMethod::Fast, st::RegistrationMethod::ColorIcp, st::RegistrationMethod::PclGicp}) {
    st::RegistrationOptions o;
    o.method = m;
    const auto empty = st::register_clouds(PointCloud{}, scene, init, o);
    EXPECT_FALSE(empty.converged);
    EXPECT_NE(empty.failure.find("empty source"), std::string::npos) << empty.failure;
    EXPECT_TRUE(empty.T_target_source.isApprox(init));
    EXPECT_NE(st::register_clouds(scene, PointCloud{}, init, o).failure.find("empty target"), std::string::npos);
    // No overlap: the source 50 m away.
    const auto far = st::register_clouds(aimbot::hal::transformed(scene, pose(0, 0, 0, 50, 0, 0)), scene, init, o);
    EXPECT_FALSE(far.converged) << st::to_string(m);
    EXPECT_FALSE(far.failure.empty());
    EXPECT_TRUE(far.T_target_source.isApprox(init));
    // Three points only.
    PointCloud tiny;
    tiny.points = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}};
    const auto t = st::register_clouds(tiny, scene, init, o);
    EXPECT_FALSE(t.converged);
    EXPECT_FALSE(t.failure.empty());
  }
  // An all-NaN file gives an empty cloud (points dropped and counted): a fallback.
  const std::string dir = aimbot::test::temp_dir("nan");
  aimbot::test::write_file(dir + "/nan.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\nnan nan nan\nnan 1 1\n");
  const auto f = aimbot::io::read_cloud(dir + "/nan.pcd");
  EXPECT_EQ(f.dropped_non_finite, 2u);
  EXPECT_FALSE(st::register_clouds(f.cloud, scene, init).converged);
  // A non-finite initial guess.
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad(0, 3) = NAN;
  EXPECT_NE(st::register_clouds(scene, scene, bad).failure.find("non-finite"), std::string::npos);
}

TEST(Registration, ParsesMethodNames) {
  EXPECT_EQ(st::parse_registration_method("fast", "x"), st::RegistrationMethod::Fast);
  EXPECT_EQ(st::parse_registration_method("color_icp", "x"), st::RegistrationMethod::ColorIcp);
  EXPECT_EQ(st::parse_registration_method("gicp", "x"), st::RegistrationMethod::PclGicp);
  try {
    st::parse_registration_method("icp", "cfg.yaml: registration.method");
    FAIL();
  } catch (const aimbot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.yaml: registration.method"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("icp"), std::string::npos);
  }
}

TEST(CloudOps, VoxelGridAndNormals) {
  PointCloud c;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      c.points.emplace_back(0.001f * i, 0.001f * j, 0.5f);
      c.colors.emplace_back(static_cast<std::uint8_t>(i), 0, 0);
    }
  const PointCloud d = st::voxel_downsample(c, 0.01);
  EXPECT_EQ(d.size(), 100u);  // 10 x 10 cells of 10 x 10 points
  ASSERT_TRUE(d.has_colors());
  PointCloud n = d;
  st::estimate_normals(n, 8, Eigen::Vector3f(0, 0, 2));
  for (const auto& v : n.normals) EXPECT_GT(v.z(), 0.999f);  // the plane z = 0.5, facing the viewpoint
}


TEST(Registration, BunnyFromIdentityAndPerturbedStarts) {
  const auto reg = aimbot::test::data_dir() / "registration";
  if (!std::filesystem::exists(reg / "bun045.ply") || !std::filesystem::exists(reg / "bun.conf"))
    GTEST_SKIP() << "no bunny data in " << reg << " (set AIMBOT_DATA_DIR)";
  const auto target = aimbot::io::read_cloud((reg / "bun000.ply").string()).cloud;
  const auto source = aimbot::io::read_cloud((reg / "bun045.ply").string()).cloud;
  const auto conf = aimbot::io::read_stanford_conf((reg / "bun.conf").string());
  const Eigen::Isometry3d gt = conf.at("bun000.ply").inverse() * conf.at("bun045.ply");
  ASSERT_NEAR(Eigen::AngleAxisd(gt.linear()).angle() * 180 / M_PI, 34.28, 0.05);
  st::RegistrationOptions o;
  o.voxel_m = 0.002;
  o.max_correspondence_m = 0.05;
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  std::vector<Eigen::Isometry3d> starts = {Eigen::Isometry3d::Identity()};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Vector3d dir = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    starts.push_back(Eigen::Translation3d(0.05 * dir) * Eigen::AngleAxisd(10.0 * M_PI / 180, axis) * gt);
  }
  for (const auto& init : starts) {
    const auto r = st::register_clouds(source, target, init, o);
    EXPECT_TRUE(r.converged) << r.failure;
    EXPECT_LE(rot_err_deg(r.T_target_source, gt), 0.5);
    EXPECT_LE(trans_err_m(r.T_target_source, gt), 0.001);
  }
}

}  // namespace
