// Reconstruction pieces: the SE(3) pose graph, colour gains, the scan folder,
// ground-truth model metrics, and the whole pipeline on a synthetic room seen
// from known camera poses with perturbed estimates.
#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "aimbot/eval/model_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "aimbot/stack/colour_correction.hpp"
#include "aimbot/stack/pose_graph3d.hpp"
#include "aimbot/stack/reconstruction.hpp"
#include "test_util.hpp"

namespace {

using aimbot::hal::PointCloud;
using aimbot::hal::Rgb8;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::Vector3f;

Isometry3d pose(double x, double y, double z, double yaw, double pitch = 0.0, double roll = 0.0) {
  Isometry3d T = Isometry3d::Identity();
  T.translation() = Vector3d(x, y, z);
  T.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

double translation_error(const Isometry3d& a, const Isometry3d& b) { return (a.translation() - b.translation()).norm(); }

TEST(PoseGraph3d, ResidualIsZeroAtTheMeasurement) {
  const Isometry3d Ti = pose(1, 2, 0.5, 0.3, 0.1), Tj = pose(2, 1, 0.7, -0.4, 0.05, 0.2);
  EXPECT_LT(aimbot::stack::PoseGraph3d::residual(Ti, Tj, Ti.inverse() * Tj).norm(), 1e-12);
  EXPECT_GT(aimbot::stack::PoseGraph3d::residual(Ti, Tj, Isometry3d::Identity()).norm(), 0.5);
}

TEST(PoseGraph3d, LoopClosureRemovesChainDrift) {
  // A square loop of 12 poses; odometry edges carry a small yaw bias, one
  // accurate loop edge closes it. The optimized chain must end closer.
  std::vector<Isometry3d> truth;
  for (int k = 0; k < 12; ++k) truth.push_back(pose(2 * std::cos(k * M_PI / 6), 2 * std::sin(k * M_PI / 6), 0.0, k * M_PI / 6 + M_PI / 2));
  aimbot::stack::PoseGraph3d graph;
  Isometry3d chained = truth[0];
  graph.add_node(chained);
  const Isometry3d bias = pose(0.01, -0.02, 0.005, 0.02);
  Eigen::Matrix<double, 6, 6> odo = Eigen::Matrix<double, 6, 6>::Identity() * 100.0;
  for (int k = 1; k < 12; ++k) {
    const Isometry3d z = truth[k - 1].inverse() * truth[k] * bias;
    chained = chained * z;
    graph.add_node(chained);
    graph.add_edge({k - 1, k, z, odo, false});
  }
  const double before = translation_error(chained, truth[11]);
  graph.add_edge({0, 11, truth[0].inverse() * truth[11], Eigen::Matrix<double, 6, 6>::Identity() * 1e4, true});
  const auto r = graph.optimize();
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.final_chi2, r.initial_chi2);
  const double after = translation_error(graph.poses()[11], truth[11]);
  EXPECT_GT(before, 0.2);
  EXPECT_LT(after, 0.25 * before);
}

TEST(PoseGraph3d, RobustKernelLimitsAWrongLoop) {
  // Two identical chains, one with a grossly wrong loop edge: with the Huber
  // kernel the chain moves much less than without it.
  auto solve = [](bool robust) {
    aimbot::stack::PoseGraph3d g;
    for (int k = 0; k < 6; ++k) g.add_node(pose(k, 0, 0, 0));
    for (int k = 1; k < 6; ++k) g.add_edge({k - 1, k, pose(1, 0, 0, 0), Eigen::Matrix<double, 6, 6>::Identity() * 100.0, false});
    g.add_edge({0, 5, pose(3, 1, 0, 0.3), Eigen::Matrix<double, 6, 6>::Identity() * 100.0, robust});
    g.optimize();
    return translation_error(g.poses()[5], pose(5, 0, 0, 0));
  };
  EXPECT_LT(solve(true), 0.7 * solve(false));
}

PointCloud coloured_patch(std::mt19937& rng, int n) {
  PointCloud c;
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    c.points.emplace_back(u(rng), u(rng), 0.0f);
    // Albedo from position: the same point has the same true colour in every scan.
    const Vector3f p = c.points.back();
    c.colors.emplace_back(static_cast<std::uint8_t>(40 + 150 * p.x()), static_cast<std::uint8_t>(60 + 120 * p.y()),
                          static_cast<std::uint8_t>(100 + 50 * (p.x() + p.y())));
  }
  return c;
}

TEST(ColourCorrection, RecoversRelativeGainsAndShrinksSeams) {
  std::mt19937 rng(3);
  const PointCloud base = coloured_patch(rng, 20000);
  const std::vector<Vector3d> true_gains = {{1.0, 1.0, 1.0}, {1.2, 1.1, 0.9}, {0.85, 0.95, 1.05}};
  std::vector<PointCloud> scans;
  for (const auto& g : true_gains) {
    PointCloud s = base;
    aimbot::stack::apply_colour_gains(s, g);
    scans.push_back(s);
  }
  const auto r = aimbot::stack::estimate_colour_gains(scans, {{0, 1}, {1, 2}});
  ASSERT_EQ(r.scan_pairs_used, 2);
  for (int i = 1; i < 3; ++i)
    for (int ch = 0; ch < 3; ++ch) {
      // Corrected colour = g_est * g_true * albedo must agree between scans.
      const double a = r.gains[0][ch] * true_gains[0][ch], b = r.gains[static_cast<std::size_t>(i)][ch] * true_gains[static_cast<std::size_t>(i)][ch];
      EXPECT_NEAR(a / b, 1.0, 0.02) << "scan " << i << " channel " << ch;
    }
  EXPECT_GT(r.mean_abs_diff_before, 8.0);
  EXPECT_LT(r.mean_abs_diff_after, 0.25 * r.mean_abs_diff_before);
}

TEST(ColourCorrection, NoOverlapKeepsUnitGains) {
  std::mt19937 rng(4);
  PointCloud a = coloured_patch(rng, 500), b = coloured_patch(rng, 500);
  for (auto& p : b.points) p.z() += 5.0f;
  const auto r = aimbot::stack::estimate_colour_gains({a, b}, {{0, 1}});
  EXPECT_EQ(r.scan_pairs_used, 0);
  EXPECT_EQ(r.gains[1], Vector3d::Ones());
}

TEST(ScanFolder, NamesRoundTripAndSortInTime) {
  const double t = 1797175390.25;
  const std::string name = aimbot::io::scan_file_name(t);
  EXPECT_EQ(name, "pc_20261213T152310.250000Z.pcd");  // date -u -d @1797175390
  EXPECT_NEAR(aimbot::io::parse_scan_file_name(name), t, 1e-6);
  EXPECT_LT(aimbot::io::scan_file_name(t), aimbot::io::scan_file_name(t + 0.001));
  EXPECT_THROW(aimbot::io::parse_scan_file_name("pc_2026.pcd"), aimbot::InputError);
  EXPECT_THROW(aimbot::io::scan_file_name(std::nan("")), aimbot::InputError);
}

TEST(ScanFolder, WritesAndReadsScansWithPoses) {
  const std::string dir = aimbot::test::temp_dir("scans");
  std::mt19937 rng(5);
  const PointCloud c = coloured_patch(rng, 100);
  const Isometry3d T = pose(1, 2, 1.2, 0.4, 0.2);
  aimbot::io::write_scan(dir, 1767225600.5, c, T);
  aimbot::io::write_scan(dir, 1767225600.5, c, T);  // same stamp: a second file, not an overwrite
  aimbot::io::write_scan(dir, 1767225601.0, c, Isometry3d::Identity());
  const auto scans = aimbot::io::read_scan_folder(dir);
  ASSERT_EQ(scans.size(), 3u);
  EXPECT_TRUE(scans[0].has_pose);
  EXPECT_LT((scans[0].T_world_camera.matrix() - T.matrix()).norm(), 1e-6);
  EXPECT_EQ(scans[0].cloud.size(), 100u);
  EXPECT_NEAR(scans[2].stamp_unix_s, 1767225601.0, 1e-6);
  EXPECT_FALSE(scans[2].has_pose);  // PCL's identity VIEWPOINT means "none"
}

TEST(ScanFolder, BadFoldersAreInputErrors) {
  const std::string dir = aimbot::test::temp_dir("bad");
  EXPECT_THROW(aimbot::io::read_scan_folder(dir + "/missing"), aimbot::InputError);
  EXPECT_THROW(aimbot::io::read_scan_folder(dir), aimbot::InputError);  // no scans
  aimbot::test::write_file(dir + "/pc_20260101T000000.000000Z.pcd", "VERSION 0.7\nFIELDS x y\n");
  try {
    aimbot::io::read_scan_folder(dir);
    FAIL() << "a malformed PCD was read";
  } catch (const aimbot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pc_20260101T000000.000000Z.pcd"), std::string::npos) << e.what();
  }
}

TEST(ModelMetrics, OffsetModelHasThatAccuracy) {
  std::vector<Vector3f> truth, normals, model;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) {
      truth.emplace_back(0.01f * i, 0.01f * j, 0.0f);
      normals.emplace_back(0.0f, 0.0f, 1.0f);
      if (i < 50) model.emplace_back(0.01f * i + 0.003f, 0.01f * j + 0.004f, 0.008f);  // 8 mm off the plane, half the surface
    }
  const auto m = aimbot::eval::evaluate_model(model, truth, normals);
  EXPECT_NEAR(m.accuracy_mean_m, 0.008, 1e-4);
  EXPECT_NEAR(m.accuracy_rms_m, 0.008, 1e-4);
  EXPECT_NEAR(m.completeness_2cm, 0.52, 0.005);  // columns x = 0.50, 0.51 are within 2 cm of x = 0.493
  EXPECT_NEAR(m.precision[0], 1.0, 1e-9);
  // Only the modelled half counted: complete.
  std::vector<std::uint8_t> mask(truth.size(), 0);
  for (std::size_t k = 0; k < truth.size(); ++k) mask[k] = truth[k].x() < 0.49f;
  EXPECT_GT(aimbot::eval::evaluate_model(model, truth, normals, &mask).completeness_2cm, 0.99);
  EXPECT_TRUE(std::isnan(aimbot::eval::evaluate_model({}, truth, normals).accuracy_rms_m));
}

TEST(ModelMetrics, SliceAgainstAMap) {
  aimbot::hal::OccupancyGrid map;
  map.width = 40;
  map.height = 40;
  map.resolution_m = 0.05;
  map.cells.assign(1600, 0);
  for (int r = 0; r < 40; ++r) map.at(20, r) = 100;  // a wall at x = 1.00..1.05 m
  std::vector<Vector3f> on_wall = {{1.02f, 0.5f, 0.3f}, {1.02f, 1.0f, 0.31f}}, off = {{1.32f, 0.5f, 0.3f}}, high = {{1.5f, 0.5f, 1.3f}};
  EXPECT_NEAR(aimbot::eval::slice_vs_map(on_wall, map, 0.3).mean_sq_m2, 0.0, 1e-9);
  const auto s = aimbot::eval::slice_vs_map(off, map, 0.3);
  EXPECT_EQ(s.points, 1u);
  EXPECT_NEAR(s.rms_m, 0.275, 0.03);
  EXPECT_EQ(aimbot::eval::slice_vs_map(high, map, 0.3).points, 0u);
}

// A 4 x 3 x 2.5 m room with three boxes in it (a room of bare planes slides
// along its walls: no registration can fix that), checker-textured and
// tinted per face; what a camera at T sees of it. Points are sampled on the
// surfaces without occlusion: the same surface in every view, which is all
// registration needs.
struct Face {
  Vector3d origin, u, v;  // corner and two edge vectors
  int tint;
};

std::vector<Face> room_faces() {
  std::vector<Face> f = {{{0, 0, 0}, {0, 3, 0}, {0, 0, 2.5}, 0}, {{4, 0, 0}, {0, 3, 0}, {0, 0, 2.5}, 1},
                         {{0, 0, 0}, {4, 0, 0}, {0, 0, 2.5}, 2}, {{0, 3, 0}, {4, 0, 0}, {0, 0, 2.5}, 3},
                         {{0, 0, 0}, {4, 0, 0}, {0, 3, 0}, 4},   {{0, 0, 2.5}, {4, 0, 0}, {0, 3, 0}, 5}};
  auto box = [&](double x, double y, double sx, double sy, double sz, int tint) {
    f.push_back({{x, y, 0}, {sx, 0, 0}, {0, 0, sz}, tint});
    f.push_back({{x, y + sy, 0}, {sx, 0, 0}, {0, 0, sz}, tint + 1});
    f.push_back({{x, y, 0}, {0, sy, 0}, {0, 0, sz}, tint + 2});
    f.push_back({{x + sx, y, 0}, {0, sy, 0}, {0, 0, sz}, tint + 3});
    f.push_back({{x, y, sz}, {sx, 0, 0}, {0, sy, 0}, tint + 4});
  };
  box(0.2, 0.2, 0.6, 0.5, 0.9, 6);
  box(3.1, 2.2, 0.6, 0.6, 1.4, 1);
  box(3.3, 0.3, 0.5, 0.4, 0.7, 3);
  box(0.3, 2.4, 0.8, 0.4, 1.8, 2);
  return f;
}

PointCloud room_view(const Isometry3d& T_world_camera, std::mt19937& rng, double noise_m) {
  static const std::vector<Face> faces = room_faces();
  std::vector<double> areas;
  for (const auto& f : faces) areas.push_back(f.u.cross(f.v).norm());
  std::discrete_distribution<int> pick(areas.begin(), areas.end());
  PointCloud c;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, noise_m);
  const Isometry3d T_camera_world = T_world_camera.inverse();
  for (int k = 0; k < 400000; ++k) {
    const Face& f = faces[static_cast<std::size_t>(pick(rng))];
    const Vector3d p = f.origin + u(rng) * f.u + u(rng) * f.v;
    const Vector3d q = T_camera_world * p;
    if (q.z() < 0.4 || q.norm() > 4.0 || std::abs(q.x() / q.z()) > std::tan(29 * M_PI / 180) ||
        std::abs(q.y() / q.z()) > std::tan(22.5 * M_PI / 180))
      continue;
    c.points.push_back((q + q.normalized() * n(rng)).cast<float>());
    const int check = (static_cast<int>(std::floor(p.x() * 4)) + static_cast<int>(std::floor(p.y() * 4)) + static_cast<int>(std::floor(p.z() * 4))) & 1;
    c.colors.emplace_back(static_cast<std::uint8_t>(60 + 20 * f.tint + 60 * check), static_cast<std::uint8_t>(200 - 15 * f.tint), static_cast<std::uint8_t>(90 + 80 * check));
  }
  return c;
}

TEST(Reconstruction, RefinesPerturbedEstimatesOfASyntheticRoom) {
  std::mt19937 rng(7);
  std::vector<aimbot::stack::Scan> scans;
  std::vector<Isometry3d> truth;
  // Camera (optical: z forward) at 1 m height on a small circle, turning in 20 deg steps.
  const Eigen::Matrix3d R_base_optical = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  Isometry3d drift = Isometry3d::Identity();
  for (int k = 0; k < 18; ++k) {
    Isometry3d T = pose(2.0 + 0.3 * std::cos(k * 0.35), 1.5 + 0.3 * std::sin(k * 0.35), 1.0, k * M_PI / 9);
    T.linear() = T.linear() * R_base_optical;
    truth.push_back(T);
    aimbot::stack::Scan s;
    s.name = "scan" + std::to_string(k);
    s.cloud = room_view(T, rng, 0.003);
    drift = drift * pose(0.01, 0.008, 0.0, 0.6 * M_PI / 180);  // accumulating odometry error
    s.T_world_camera_estimate = drift * T;
    scans.push_back(std::move(s));
  }
  aimbot::stack::ReconstructionOptions o;
  const auto r = aimbot::stack::reconstruct(scans, o);
  ASSERT_EQ(r.T_world_camera.size(), 18u);
  for (const auto& s : r.scans) EXPECT_FALSE(s.fell_back) << s.name << ": " << s.note;
  EXPECT_GT(r.pair_edges, 17);
  double before = 0, after = 0;
  const Isometry3d A = truth[0] * r.T_world_camera[0].inverse(), B = truth[0] * scans[0].T_world_camera_estimate.inverse();
  for (int k = 0; k < 18; ++k) {
    before = std::max(before, translation_error(B * scans[static_cast<std::size_t>(k)].T_world_camera_estimate, truth[static_cast<std::size_t>(k)]));
    after = std::max(after, translation_error(A * r.T_world_camera[static_cast<std::size_t>(k)], truth[static_cast<std::size_t>(k)]));
  }
  EXPECT_GT(before, 0.05);
  std::string detail;
  const Isometry3d S = truth[0] * r.T_world_camera_sequential[0].inverse();
  for (int k = 0; k < 18; ++k)
    detail += std::to_string(k) + ": seq " + std::to_string(translation_error(S * r.T_world_camera_sequential[static_cast<std::size_t>(k)], truth[static_cast<std::size_t>(k)])) +
              " refined " + std::to_string(translation_error(A * r.T_world_camera[static_cast<std::size_t>(k)], truth[static_cast<std::size_t>(k)])) + "\n";
  // Measured: 0.55 m before, 0.045 m after (the sparse synthetic views
  // register to about 1 cm; the loop around the room closes the rest).
  EXPECT_LT(after, 0.1 * before) << "before " << before << "\n" << detail;
  EXPECT_LT(after, 0.06) << detail;
  EXPECT_GT(r.model.size(), 10000u);
  EXPECT_TRUE(r.model.has_colors());
}

TEST(Reconstruction, EmptyAndPoseLessScansAreReportedNotFatal) {
  std::mt19937 rng(8);
  std::vector<aimbot::stack::Scan> scans(3);
  scans[0].cloud = room_view(pose(2, 1.5, 1, 0) * Isometry3d(Eigen::Matrix3d((Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished())), rng, 0.0);
  scans[1].has_pose = false;  // and empty
  scans[2].cloud = scans[0].cloud;
  scans[2].has_pose = false;
  const auto r = aimbot::stack::reconstruct(scans, {});
  ASSERT_EQ(r.scans.size(), 3u);
  EXPECT_TRUE(r.scans[1].fell_back);
  EXPECT_NE(r.scans[1].note.find("empty"), std::string::npos) << r.scans[1].note;
  EXPECT_NE(r.scans[2].note.find("no pose"), std::string::npos) << r.scans[2].note;
  EXPECT_GT(r.model.size(), 1000u);
  EXPECT_TRUE(aimbot::stack::reconstruct({}, {}).model.empty());
}

}  // namespace
