// Pairwise registration: known poses recovered from perturbed starts on
// synthetic scenes (small_gicp's test style), the closed-form SVD fit, the
// real bunny pair, the scales chosen from the data, bad input reported as a
// fallback and wrong results judged not converged (never a crash, never a
// silent acceptance). The colour gate: test_colour_registration.cpp.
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
#include "aimbot/stack/registration.hpp"
#include "aimbot/stack/rigid_fit.hpp"
#include "registration_test_util.hpp"
#include "test_util.hpp"

namespace {

using aimbot::hal::PointCloud;
namespace st = aimbot::stack;

using aimbot::test::pose;
using aimbot::test::rot_err_deg;
using aimbot::test::trans_err_m;

using aimbot::test::corner_scene;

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


// The bunny from identity (34 deg off) and three starts 10 deg / 5 cm off,
// at the bunny's scale given (2 mm, 5 cm) and at the scales chosen from the
// data; and the methods that can stop in a wrong minimum there (point-to-
// point ICP, PCL GICP a few degrees off) are then not converged: converged
// means within 0.5 deg / 1 mm.
TEST(Registration, BunnyFromIdentityAndPerturbedStarts) {
  const auto reg = aimbot::test::data_dir() / "registration";
  if (!std::filesystem::exists(reg / "bun045.ply") || !std::filesystem::exists(reg / "bun.conf"))
    GTEST_SKIP() << "no bunny data in " << reg << " (set AIMBOT_DATA_DIR)";
  const auto target = aimbot::io::read_cloud((reg / "bun000.ply").string()).cloud;
  const auto source = aimbot::io::read_cloud((reg / "bun045.ply").string()).cloud;
  const auto conf = aimbot::io::read_stanford_conf((reg / "bun.conf").string());
  const Eigen::Isometry3d gt = conf.at("bun000.ply").inverse() * conf.at("bun045.ply");
  ASSERT_NEAR(Eigen::AngleAxisd(gt.linear()).angle() * 180 / M_PI, 34.28, 0.05);
  const auto scales = st::choose_registration_scales(source, target);
  EXPECT_GT(scales.voxel_m, 0.0005);  // about 1 mm: twice the scans' 0.5 mm spacing
  EXPECT_LT(scales.voxel_m, 0.003);
  EXPECT_GT(scales.max_correspondence_m, 0.07);  // half the 0.2 m bunny
  EXPECT_LT(scales.max_correspondence_m, 0.15);
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  std::vector<Eigen::Isometry3d> starts = {Eigen::Isometry3d::Identity()};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Vector3d dir = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    starts.push_back(Eigen::Translation3d(0.05 * dir) * Eigen::AngleAxisd(10.0 * M_PI / 180, axis) * gt);
  }
  struct Run {
    st::RegistrationMethod method;
    double voxel_m, max_correspondence_m;
    bool must_converge;
  };
  // PCL GICP at 2 mm: at 1 mm it takes seconds.
  const Run runs[] = {{st::RegistrationMethod::Fast, 0.002, 0.05, true},
                      {st::RegistrationMethod::Fast, scales.voxel_m, scales.max_correspondence_m, true},
                      {st::RegistrationMethod::ColorIcp, scales.voxel_m, scales.max_correspondence_m, false},
                      {st::RegistrationMethod::PclGicp, 0.002, scales.max_correspondence_m, false}};
  for (std::size_t s = 0; s < starts.size(); ++s)
    for (const auto& run : runs) {
      if (!run.must_converge && s > 2) continue;
      st::RegistrationOptions o;
      o.method = run.method;
      o.voxel_m = run.voxel_m;
      o.max_correspondence_m = run.max_correspondence_m;
      const auto r = st::register_clouds(source, target, starts[s], o);
      const std::string what = std::string(st::to_string(run.method)) + " at " + std::to_string(run.voxel_m) + " m, start " + std::to_string(s);
      if (run.must_converge) {
        EXPECT_TRUE(r.converged) << what << ": " << r.failure << " / " << r.note;
      }
      if (!r.converged) continue;
      EXPECT_LE(rot_err_deg(r.T_target_source, gt), 0.5) << what;
      EXPECT_LE(trans_err_m(r.T_target_source, gt), 0.001) << what;
    }
}

// The scales follow the data: a cloud ten times smaller gets ten times
// smaller scales; a 2 m room corner at 1 cm gets centimetres.
TEST(Registration, ScalesComeFromTheData) {
  const PointCloud room = corner_scene(0.01, 9);
  PointCloud small = room;
  for (auto& p : small.points) p *= 0.1f;
  const auto a = st::choose_registration_scales(room, room), b = st::choose_registration_scales(small, small);
  EXPECT_NEAR(a.spacing_m, 0.01, 0.003);
  EXPECT_GT(a.voxel_m, 0.015);
  EXPECT_LT(a.voxel_m, 0.04);
  EXPECT_NEAR(a.max_correspondence_m, a.extent_m / 2, 1e-9);
  EXPECT_NEAR(b.voxel_m / a.voxel_m, 0.1, 0.002);
  EXPECT_NEAR(b.max_correspondence_m / a.max_correspondence_m, 0.1, 0.002);
  EXPECT_EQ(st::choose_registration_scales(PointCloud{}, room).voxel_m, 0.0);
}

// What the data cannot support is not converged, whatever the residuals: a
// plane slid along itself (degenerate; accepted only for a caller that
// fills the free directions from its prior, as the reconstruction does) and
// a start whose walls are out of reach (the floor alone matches).
TEST(Registration, JudgementRejectsWhatTheDataCannotSupport) {
  PointCloud floor;
  for (int i = 0; i < 150; ++i)
    for (int j = 0; j < 150; ++j) floor.points.emplace_back(0.01f * i, 0.01f * j, 0.0f);
  const Eigen::Isometry3d slide = pose(0, 0, 3, 0.05, 0.02, 0);
  st::RegistrationOptions o;
  o.accept_degenerate = false;
  const auto plane = st::register_clouds(aimbot::hal::transformed(floor, slide.inverse()), floor, Eigen::Isometry3d::Identity(), o);
  EXPECT_FALSE(plane.converged);
  EXPECT_NE(plane.failure.find("degenerate"), std::string::npos) << plane.failure;
  EXPECT_EQ(plane.degenerate_directions, 3);
  EXPECT_TRUE(plane.T_target_source.isApprox(Eigen::Isometry3d::Identity()));
  o.accept_degenerate = true;
  const auto prior = st::register_clouds(aimbot::hal::transformed(floor, slide.inverse()), floor, Eigen::Isometry3d::Identity(), o);
  EXPECT_TRUE(prior.converged) << prior.failure;
  EXPECT_EQ(prior.degenerate_directions, 3);
  // 35 deg about the corner and 0.4 m: with a 10 cm search and no extra
  // starts only the floor can match.
  const PointCloud scene = corner_scene(0.02, 10);
  const Eigen::Isometry3d far = pose(0, 0, 35, 0.4, -0.3, 0);
  st::RegistrationOptions strict;
  strict.fast_search_deg = 0;
  strict.min_direction_share = 0.15;
  strict.accept_degenerate = false;
  for (const auto m : {st::RegistrationMethod::Fast, st::RegistrationMethod::ColorIcp, st::RegistrationMethod::PclGicp}) {
    strict.method = m;
    const auto r = st::register_clouds(aimbot::hal::transformed(scene, far.inverse()), scene, Eigen::Isometry3d::Identity(), strict);
    EXPECT_TRUE(!r.converged || (rot_err_deg(r.T_target_source, far) < 0.5 && trans_err_m(r.T_target_source, far) < 0.01))
        << st::to_string(m) << ": converged " << rot_err_deg(r.T_target_source, far) << " deg off";
    if (!r.converged) {
      EXPECT_TRUE(r.T_target_source.isApprox(Eigen::Isometry3d::Identity())) << st::to_string(m);
    }
  }
}

}  // namespace
