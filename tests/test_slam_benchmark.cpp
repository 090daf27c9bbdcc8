// Kümmerle et al. 2009 relation error: exact cases, matching, file errors, the
// `slam-eval` command, and raw odometry on the real Intel and MIT benchmarks.
#include <gtest/gtest.h>

#include "test_util.hpp"
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "aimbot/eval/slam_benchmark.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/laser_log.hpp"
#include "aimbot/io/tum.hpp"
#include "slam_eval_command.hpp"

namespace fs = std::filesystem;
namespace ev = aimbot::eval;
using aimbot::InputError;
using aimbot::hal::Pose2;
using aimbot::hal::StampedPose;

namespace {

constexpr double kPi = 3.14159265358979323846;

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     ("aimbot_test_slam_benchmark_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string write_text(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p.string();
}

fs::path data_dir() { return aimbot::test::data_dir(); }

// a * b in SE(2).
Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return Pose2{a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.yaw_rad + b.yaw_rad};
}

// a^-1 * b in SE(2).
Pose2 between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, std::remainder(b.yaw_rad - a.yaw_rad, 2 * kPi)};
}

}  // namespace

TEST(SlamBenchmark, TruthAsEstimateHasZeroError) {
  std::vector<StampedPose> est;
  std::vector<Pose2> poses;
  for (int i = 0; i < 50; ++i) {
    poses.push_back(Pose2{3.0 * std::cos(0.2 * i), 2.0 * std::sin(0.3 * i), 0.4 * i});  // wraps past pi
    est.push_back(aimbot::io::pose2_to_stamped(100.0 + 0.5 * i, poses.back()));
  }
  std::vector<ev::SlamRelation> rel;
  for (int i = 0; i + 7 < 50; ++i) {
    rel.push_back({100.0 + 0.5 * i, 100.0 + 0.5 * (i + 1), between(poses[i], poses[i + 1])});
    rel.push_back({100.0 + 0.5 * (i + 7), 100.0 + 0.5 * i, between(poses[i + 7], poses[i])});
  }
  const ev::SlamBenchmarkResult r = ev::slam_benchmark(est, rel);
  EXPECT_EQ(r.relations, rel.size());
  EXPECT_EQ(r.matched, rel.size());
  EXPECT_EQ(r.unmatched, 0u);
  EXPECT_NEAR(r.trans_mean_m, 0.0, 1e-12);
  EXPECT_NEAR(r.trans_std_m, 0.0, 1e-12);
  EXPECT_NEAR(r.rot_mean_deg, 0.0, 1e-10);
  EXPECT_NEAR(r.rot_sq_mean_deg2, 0.0, 1e-18);
}

// Relation 1 (t=1 -> t=2): the estimate moves 1.2 m and turns 0.1 rad where
// the reference moves 1 m straight; e = (0.2, 0, 0.1) whatever the global pose
// at t=1. Relation 2 (t=2 -> t=3) is exact. So per-relation errors are
// {0.2, 0} m and {5.7296, 0} deg: mean = std (population) = half of them.
TEST(SlamBenchmark, KnownPerturbationGivesKnownError) {
  const Pose2 p1{2.0, 3.0, kPi / 2};
  const Pose2 p2 = compose(p1, Pose2{1.2, 0.0, 0.1});
  const Pose2 p3 = compose(p2, Pose2{0.5, 0.5, -0.3});
  const std::vector<StampedPose> est = {aimbot::io::pose2_to_stamped(3.0, p3), aimbot::io::pose2_to_stamped(1.0, p1),
                                        aimbot::io::pose2_to_stamped(2.0, p2)};  // any order
  const std::vector<ev::SlamRelation> rel = {{1.0, 2.0, Pose2{1.0, 0.0, 0.0}}, {2.0, 3.0, Pose2{0.5, 0.5, -0.3}}};
  const ev::SlamBenchmarkResult r = ev::slam_benchmark(est, rel);
  const double rot_deg = 0.1 * 180.0 / kPi;
  ASSERT_EQ(r.matched, 2u);
  EXPECT_NEAR(r.trans_mean_m, 0.1, 1e-12);
  EXPECT_NEAR(r.trans_std_m, 0.1, 1e-12);
  EXPECT_NEAR(r.rot_mean_deg, rot_deg / 2, 1e-10);
  EXPECT_NEAR(r.rot_std_deg, rot_deg / 2, 1e-10);
  EXPECT_NEAR(r.trans_sq_mean_m2, 0.02, 1e-12);
  EXPECT_NEAR(r.trans_sq_std_m2, 0.02, 1e-12);
  EXPECT_NEAR(r.rot_sq_mean_deg2, rot_deg * rot_deg / 2, 1e-9);
  EXPECT_NEAR(r.rot_sq_std_deg2, rot_deg * rot_deg / 2, 1e-9);

  // A rotation error at t=1 alone (the t=2 pose unchanged) shows up in both
  // parts: the reference displacement, turned by 0.1 rad, misses by 2 sin(0.05).
  const Pose2 q1{0.0, 0.0, 0.1};
  const std::vector<StampedPose> est2 = {aimbot::io::pose2_to_stamped(1.0, q1),
                                         aimbot::io::pose2_to_stamped(2.0, Pose2{1.0, 0.0, 0.0})};
  const ev::SlamBenchmarkResult r2 = ev::slam_benchmark(est2, {{1.0, 2.0, Pose2{1.0, 0.0, 0.0}}});
  EXPECT_NEAR(r2.trans_mean_m, 2.0 * std::sin(0.05), 1e-12);
  EXPECT_NEAR(r2.rot_mean_deg, rot_deg, 1e-10);
}

TEST(SlamBenchmark, UnmatchedRelationsAreCountedNotUsed) {
  const std::vector<StampedPose> est = {aimbot::io::pose2_to_stamped(1.0, Pose2{}),
                                        aimbot::io::pose2_to_stamped(2.0, Pose2{1.0, 0.0, 0.0})};
  const std::vector<ev::SlamRelation> rel = {
      {1.0, 2.0005, Pose2{1.0, 0.0, 0.0}},  // within 1 ms: exact
      {1.0, 2.01, Pose2{5.0, 0.0, 0.0}},    // t2 10 ms off: would add a 4 m error
      {0.5, 2.0, Pose2{5.0, 0.0, 0.0}},     // t1 before the trajectory
  };
  const ev::SlamBenchmarkResult r = ev::slam_benchmark(est, rel);
  EXPECT_EQ(r.relations, 3u);
  EXPECT_EQ(r.matched, 1u);
  EXPECT_EQ(r.unmatched, 2u);
  EXPECT_NEAR(r.trans_mean_m, 0.0, 1e-12);
  EXPECT_EQ(ev::slam_benchmark(est, rel, 0.02).matched, 2u);

  const ev::SlamBenchmarkResult none = ev::slam_benchmark({}, rel);
  EXPECT_EQ(none.matched, 0u);
  EXPECT_TRUE(std::isnan(none.trans_mean_m));
  EXPECT_EQ(ev::slam_benchmark_json(none),
            "{\"relations\":3,\"matched\":0,\"unmatched\":3,\"trans_mean_m\":null,\"trans_std_m\":null,"
            "\"rot_mean_deg\":null,\"rot_std_deg\":null,\"trans_sq_mean_m2\":null,\"trans_sq_std_m2\":null,"
            "\"rot_sq_mean_deg2\":null,\"rot_sq_std_deg2\":null,\"trans_max_m\":null,\"trans_over_1m\":0}");
}

TEST(SlamBenchmark, ReadsRelationsAndRejectsMalformedLines) {
  const std::string ok = write_text("ok.relations",
                                    "# t1 t2 x y z roll pitch yaw\n"
                                    "976052905.167303 976052911.885496 -0.056990 -0.128430 0.000000 0.000000 "
                                    "0.000000 -1.682210\n\n"
                                    "1\t2\t3\t4\t0\t0\t0\t0.5\n");
  const std::vector<ev::SlamRelation> rel = ev::read_slam_relations(ok);
  ASSERT_EQ(rel.size(), 2u);
  EXPECT_DOUBLE_EQ(rel[0].t1_s, 976052905.167303);
  EXPECT_DOUBLE_EQ(rel[0].delta.y_m, -0.128430);
  EXPECT_DOUBLE_EQ(rel[0].delta.yaw_rad, -1.682210);
  EXPECT_DOUBLE_EQ(rel[1].delta.x_m, 3.0);

  const auto expect_error = [](const std::string& text, const std::string& what) {
    const std::string path = write_text("bad.relations", text);
    try {
      ev::read_slam_relations(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": line 2: " + what);
    }
  };
  expect_error("1 2 3 4 0 0 0 0\n1 2 3 4 0 0 0\n", "expected 8 fields (t1 t2 x y z roll pitch yaw), got 7");
  expect_error("1 2 3 4 0 0 0 0\n1 2 3 4 0 0 0 0 9\n", "expected 8 fields (t1 t2 x y z roll pitch yaw), got 9");
  expect_error("# c\n1 2 x 4 0 0 0 0\n", "x is not a number: 'x'");
  expect_error("\n1 2 3 4 0 0 0 nan\n", "yaw is not finite");
  EXPECT_THROW(ev::read_slam_relations((scratch("d") / "missing").string()), InputError);
}

TEST(SlamBenchmark, SlamEvalCommandPrintsOneJsonLine) {
  std::vector<StampedPose> est = {aimbot::io::pose2_to_stamped(1.0, Pose2{}),
                                  aimbot::io::pose2_to_stamped(2.0, Pose2{1.2, 0.0, 0.0})};
  const std::string traj = scratch("est.tum").string();
  aimbot::io::write_tum(traj, est);
  const std::string rel = write_text("r.relations", "1.0 2.0 1 0 0 0 0 0\n");
  testing::internal::CaptureStdout();
  const int rc = aimbot::tools::slam_eval_command(traj, rel);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(out.rfind("{\"relations\":1,\"matched\":1,\"unmatched\":0,\"trans_mean_m\":0.199999", 0), 0u) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << out;
  // Swapped arguments: "1.0 2.0 1 0 0 0 0 0" has a zero quaternion as TUM.
  EXPECT_THROW(aimbot::tools::slam_eval_command(rel, traj), InputError);
}

// Raw odometry as the estimate: the baseline any SLAM result must beat. Every
// relation stamp is a scan stamp: within 1e-6 s for Intel; the MIT relations
// carry 5 decimals, so rounding leaves up to 5e-6 s (5.01e-6 s measured once
// the 1.1e9 s stamps are doubles), hence 1e-5 s there. Over relations spanning
// at most 5 s odometry is good (a few cm); the long loop-closing relations
// make the overall error large. A wrong relation convention (e.g. t1/t2 or
// frames swapped) gives over 0.5 m on the short ones.
TEST(SlamBenchmark, RealRawOdometryBaselines) {
  const fs::path dir = data_dir() / "slam2d";
  if (!fs::exists(dir / "intel.orig.bag") || !fs::exists(dir / "mit-csail.clf"))
    GTEST_SKIP() << "benchmark logs not found under " << dir << " (set AIMBOT_DATA_DIR)";
  struct Case {
    std::string name, log, relations;
    std::size_t count;
    double stamp_tol_s;
  };
  for (const Case& c : {Case{"intel", "intel.orig.bag", "intel.relations", 2984, 1e-6},
                        Case{"mit-csail", "mit-csail.clf", "mit-csail.relations", 1172, 1e-5}}) {
    const aimbot::io::LaserLog log = aimbot::io::read_laser_log((dir / c.log).string());
    const std::vector<ev::SlamRelation> rel = ev::read_slam_relations((dir / c.relations).string());
    EXPECT_EQ(rel.size(), c.count) << c.name;
    std::vector<StampedPose> scan_stamps;
    for (const auto& r : log.records) scan_stamps.push_back(aimbot::io::pose2_to_stamped(r.scan.stamp, Pose2{}));
    EXPECT_EQ(ev::slam_benchmark(scan_stamps, rel, c.stamp_tol_s).matched, rel.size()) << c.name;

    const std::vector<StampedPose> odometry = aimbot::io::odometry_trajectory(log);
    const ev::SlamBenchmarkResult all = ev::slam_benchmark(odometry, rel);
    std::cout << "raw odometry " << c.name << ": " << ev::slam_benchmark_json(all) << "\n";
    EXPECT_EQ(all.matched, rel.size()) << c.name;
    std::vector<ev::SlamRelation> short_rel;
    for (const ev::SlamRelation& r : rel)
      if (std::abs(r.t2_s - r.t1_s) <= 5.0) short_rel.push_back(r);
    const ev::SlamBenchmarkResult local = ev::slam_benchmark(odometry, short_rel);
    std::cout << "raw odometry " << c.name << " (relations <= 5 s): " << ev::slam_benchmark_json(local) << "\n";
    EXPECT_GT(local.matched, rel.size() / 2) << c.name;
    EXPECT_LT(local.trans_mean_m, 0.1) << c.name;
    EXPECT_LT(local.rot_mean_deg, 5.0) << c.name;
    EXPECT_GT(all.trans_mean_m, 10 * local.trans_mean_m) << c.name << ": odometry drift should dominate";
  }
}
