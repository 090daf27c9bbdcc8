// Point-to-line ICP scan matcher (issue 3) on simulated LMS100 scans: known
// motions in a cluttered room, agreement with a brute-force grid minimum of
// the same cost, exactness of the fast correspondence search, corridor
// degeneracy, and invalid input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "aimbot/sim/sensors.hpp"
#include "aimbot/sim/world.hpp"
#include "aimbot/stack/scan_matcher.hpp"
#include "test_util.hpp"

namespace aimbot::stack {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Room of test_util with boxes of several sizes and headings as clutter.
std::string cluttered_room_models() {
  return test::room_models() + test::sdf_box("c1", 2.0, 6.2, 0.5, 0.6, 0.4, 1.0, 0.3) +
         test::sdf_box("c2", 7.0, 2.0, 0.5, 1.0, 0.5, 1.0, -0.5) + test::sdf_box("c3", 3.2, 1.2, 0.5, 0.3, 0.3, 1.0) +
         test::sdf_box("c4", 8.3, 5.5, 0.5, 0.5, 1.2, 1.0, 0.8) + test::sdf_box("c5", 5.0, 7.3, 0.5, 2.0, 0.3, 1.0);
}

// Two parallel walls 200 m long along world x, inner faces at y = -1 and +1.5:
// beyond the 18 m range nothing ends the corridor.
std::string corridor_models() {
  return test::sdf_box("wall_s", 0, -1.1, 1.25, 200, 0.2, 2.5) + test::sdf_box("wall_n", 0, 1.6, 1.25, 200, 0.2, 2.5);
}

struct Rig {
  explicit Rig(const std::string& models, const sim::LidarConfig& cfg = {})
      : world(sim::load_world(test::write_file(test::temp_dir("world") + "/w.sdf", test::sdf_world(models)))),
        scene(world, {}), lidar(cfg) {}
  hal::LaserScan scan(const hal::Pose2& p) {
    const Eigen::Isometry3d T = Eigen::Translation3d(p.x_m, p.y_m, 0.3) * Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ());
    return lidar.scan(scene, T, 0.0, rng);
  }
  sim::World world;
  sim::Scene scene;
  sim::LidarModel lidar;
  sim::Rng rng{7};
};

hal::Pose2 compose(const hal::Pose2& a, const hal::Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, a.yaw_rad + b.yaw_rad};
}

hal::Pose2 add(const hal::Pose2& a, double dx, double dy, double dyaw) {
  return {a.x_m + dx, a.y_m + dy, a.yaw_rad + dyaw};
}

double yaw_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

TEST(ScanMatcher, RecoversKnownMotionsInAClutteredRoom) {
  Rig rig(cluttered_room_models());  // default LMS100: 541 beams, 12 mm noise, dropouts
  const hal::Pose2 starts[] = {{3.5, 3.0, 0.4}, {6.0, 5.0, -2.0}, {2.2, 4.5, 1.5}};
  const hal::Pose2 motions[] = {{0.3, 0.0, 0.0},        {0.0, -0.25, 5 * kDeg},   {0.2, 0.15, 15 * kDeg},
                                {-0.1, 0.2, -15 * kDeg}, {0.05, 0.05, -8 * kDeg}, {0.0, 0.0, 15 * kDeg}};
  // Odometry-like errors of the initial guess: 10 cm and 4 degrees.
  const double perturb[][3] = {{0.1, -0.08, 4 * kDeg}, {-0.1, 0.08, -4 * kDeg}, {0.07, 0.1, -3 * kDeg}};
  double worst_m = 0.0, worst_rad = 0.0;
  int cases = 0;
  for (const hal::Pose2& start : starts) {
    ScanMatcher matcher;
    matcher.set_reference(rig.scan(start));
    for (const hal::Pose2& motion : motions) {
      const hal::LaserScan cur = rig.scan(compose(start, motion));
      for (const auto& e : perturb) {
        const ScanMatchResult r = matcher.match(cur, add(motion, e[0], e[1], e[2]));
        ASSERT_TRUE(r.converged) << "start " << start.x_m << " motion " << motion.x_m << "," << motion.y_m;
        EXPECT_FALSE(r.degenerate);
        EXPECT_GT(r.inlier_ratio, 0.6);
        EXPECT_LT(r.rmse_m, 0.02);  // about the 12 mm range noise
        const double err_m = std::hypot(r.delta.x_m - motion.x_m, r.delta.y_m - motion.y_m);
        const double err_rad = yaw_error(r.delta.yaw_rad, motion.yaw_rad);
        EXPECT_LT(err_m, 0.01) << "motion " << motion.x_m << "," << motion.y_m << "," << motion.yaw_rad;
        EXPECT_LT(err_rad, 0.25 * kDeg);
        // A usable covariance: symmetric positive definite, millimetre scale.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(r.covariance);
        EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
        EXPECT_LT(std::sqrt(r.covariance(0, 0)), 0.01);
        worst_m = std::max(worst_m, err_m);
        worst_rad = std::max(worst_rad, err_rad);
        ++cases;
      }
    }
  }
  RecordProperty("worst_translation_error_mm", std::to_string(1e3 * worst_m));
  RecordProperty("worst_rotation_error_deg", std::to_string(worst_rad / kDeg));
  std::printf("%d matches: worst error %.2f mm, %.3f deg\n", cases, 1e3 * worst_m, worst_rad / kDeg);
}

TEST(ScanMatcher, AgreesWithTheBruteForceGridMinimumOfItsCost) {
  sim::LidarConfig lc;
  lc.resolution_deg = 1.5;  // 181 beams keep the exhaustive grid fast
  Rig rig(cluttered_room_models(), lc);
  const hal::Pose2 start{4.0, 3.5, 0.7}, motion{0.18, -0.12, 9 * kDeg};
  const hal::LaserScan ref = rig.scan(start), cur = rig.scan(compose(start, motion));
  ScanMatcherConfig exhaustive;
  exhaustive.search = CorrespondenceSearch::kExhaustive;
  ScanMatcher icp, brute(exhaustive);
  icp.set_reference(ref);
  brute.set_reference(ref);
  const ScanMatchResult r = icp.match(cur, add(motion, -0.08, 0.06, -3 * kDeg));
  ASSERT_TRUE(r.converged);
  // Coarse grid (1 cm, 0.25 deg) around the truth, then a fine one (1 mm,
  // 0.025 deg) around the coarse best; exhaustive correspondences throughout.
  hal::Pose2 best = motion;
  double best_cost = std::numeric_limits<double>::infinity();
  auto grid = [&](hal::Pose2 centre, double step_m, double step_rad, int half) {
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j)
        for (int k = -half; k <= half; ++k) {
          const hal::Pose2 p = add(centre, i * step_m, j * step_m, k * step_rad);
          const double c = brute.cost(cur, p);
          if (c < best_cost) best_cost = c, best = p;
        }
  };
  grid(motion, 0.01, 0.25 * kDeg, 6);
  grid(best, 0.001, 0.025 * kDeg, 5);
  EXPECT_NEAR(r.delta.x_m, best.x_m, 0.002);
  EXPECT_NEAR(r.delta.y_m, best.y_m, 0.002);
  EXPECT_NEAR(r.delta.yaw_rad, best.yaw_rad, 0.05 * kDeg);
  // ICP's continuous optimum is no worse than the grid's best, and its
  // reported RMSE is that same cost.
  const double icp_cost = brute.cost(cur, r.delta);
  EXPECT_LE(icp_cost, best_cost * 1.01);
  EXPECT_NEAR(r.rmse_m * r.rmse_m, icp_cost, 1e-12);
  std::printf("ICP cost %.4g m^2, grid best %.4g m^2 at (%.4f, %.4f, %.4f deg)\n", icp_cost, best_cost, best.x_m,
              best.y_m, best.yaw_rad / kDeg);
}

TEST(ScanMatcher, FastSearchFindsTheSameCorrespondencesAsExhaustive) {
  for (const double fov_deg : {270.0, 360.0}) {  // 360: the +-pi seam is searched too
    sim::LidarConfig lc;
    lc.fov_deg = fov_deg;
    Rig rig(cluttered_room_models(), lc);
    const hal::Pose2 start{5.0, 4.0, 3.0};
    const hal::LaserScan ref = rig.scan(start);
    ScanMatcherConfig exhaustive;
    exhaustive.search = CorrespondenceSearch::kExhaustive;
    ScanMatcher fast, brute(exhaustive);
    fast.set_reference(ref);
    brute.set_reference(ref);
    sim::Rng rng(11);
    for (int n = 0; n < 30; ++n) {
      const hal::Pose2 motion{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
      const hal::LaserScan cur = rig.scan(compose(start, motion));
      const hal::Pose2 at = add(motion, rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.1, 0.1));
      ASSERT_EQ(fast.cost(cur, at), brute.cost(cur, at)) << "fov " << fov_deg << " case " << n;
    }
  }
}

TEST(ScanMatcher, FastClosestPointIsTheExhaustiveOneForEveryQuery) {
  for (const double fov_deg : {270.0, 360.0}) {
    sim::LidarConfig lc;
    lc.fov_deg = fov_deg;
    Rig rig(cluttered_room_models(), lc);
    ScanMatcherConfig exhaustive;
    exhaustive.search = CorrespondenceSearch::kExhaustive;
    ScanMatcher fast, brute(exhaustive);
    const hal::LaserScan ref = rig.scan({2.5, 6.0, -1.0});
    fast.set_reference(ref);
    brute.set_reference(ref);
    const auto& pts = fast.reference_points().xy_m;
    ASSERT_GT(pts.size(), 400u);
    sim::Rng rng(5);
    int found = 0;
    for (int n = 0; n < 20000; ++n) {
      // Near the scan (up to 0.6 m off a point), and near the laser itself.
      const Eigen::Vector2d q = n % 10 == 0 ? Eigen::Vector2d(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6))
                                            : pts[n % pts.size()] + Eigen::Vector2d(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));
      const int a = fast.closest_reference(q), b = brute.closest_reference(q);
      ASSERT_EQ(a < 0, b < 0) << "query " << q.transpose();
      if (a < 0) continue;
      ++found;
      ASSERT_EQ((pts[a] - q).squaredNorm(), (pts[b] - q).squaredNorm()) << "query " << q.transpose();
    }
    EXPECT_GT(found, 10000);
  }
}

TEST(ScanMatcher, CorridorIsDegenerateAlongItsAxisAndKeepsTheGuessThere) {
  Rig rig(corridor_models());
  const hal::Pose2 start{0.0, 0.2, 0.3}, motion{0.25, 0.05, 6 * kDeg};
  ScanMatcher matcher;
  matcher.set_reference(rig.scan(start));
  const hal::LaserScan cur = rig.scan(compose(start, motion));
  // The corridor axis (world x) seen from the reference laser frame.
  const Eigen::Vector2d axis(std::cos(-start.yaw_rad), std::sin(-start.yaw_rad));
  const Eigen::Vector2d across(-axis.y(), axis.x());
  const Eigen::Vector2d truth(motion.x_m, motion.y_m);
  // Odometry overestimates the advance by 0.15 m, and is off across and in yaw.
  for (const double along_error_m : {0.15, -0.25}) {
    const Eigen::Vector2d g = truth + along_error_m * axis + 0.04 * across;
    const hal::Pose2 guess{g.x(), g.y(), motion.yaw_rad - 2 * kDeg};
    const ScanMatchResult r = matcher.match(cur, guess);
    ASSERT_TRUE(r.converged);
    ASSERT_TRUE(r.degenerate);
    EXPECT_GT(std::abs(r.degenerate_direction.dot(axis)), 0.999) << r.degenerate_direction.transpose();
    EXPECT_NEAR(r.degenerate_direction.norm(), 1.0, 1e-12);
    const Eigen::Vector2d t(r.delta.x_m, r.delta.y_m);
    EXPECT_NEAR(t.dot(r.degenerate_direction), g.dot(r.degenerate_direction), 1e-9);  // the guess, exactly
    EXPECT_NEAR(t.dot(across), truth.dot(across), 0.01);                              // observed: the truth
    EXPECT_LT(yaw_error(r.delta.yaw_rad, motion.yaw_rad), 0.3 * kDeg);
    const Eigen::Vector3d d(r.degenerate_direction.x(), r.degenerate_direction.y(), 0.0);
    EXPECT_GE(d.dot(r.covariance * d), matcher.config().degenerate_variance * 0.999);
    EXPECT_LT(std::sqrt(r.covariance(2, 2)), 0.01);
  }
  // Without odometry the matcher invents no advance along the corridor.
  const ScanMatchResult still = matcher.match(cur, {});
  ASSERT_TRUE(still.converged && still.degenerate);
  const Eigen::Vector2d t_still(still.delta.x_m, still.delta.y_m);
  EXPECT_NEAR(t_still.dot(still.degenerate_direction), 0.0, 1e-9);
  EXPECT_NEAR(t_still.dot(axis), 0.0, 0.001);  // the estimated axis is within 0.05 rad of the true one
}

TEST(ScanMatcher, InvalidScansFailWithoutCrashing) {
  Rig rig(cluttered_room_models());
  const hal::LaserScan good = rig.scan({5.0, 4.0, 0.0});
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<hal::LaserScan> bad(7, good);
  bad[0].ranges_m.clear();                                         // zero beams
  std::fill(bad[1].ranges_m.begin(), bad[1].ranges_m.end(), nan);  // all dropouts
  std::fill(bad[2].ranges_m.begin(), bad[2].ranges_m.end(), inf);  // no returns
  std::fill(bad[3].ranges_m.begin(), bad[3].ranges_m.end(), 50.0f);  // beyond range_max
  bad[4].angle_increment_rad = 0.0f;                               // inconsistent geometry
  bad[5].angle_min_rad = nan;
  for (std::size_t i = 10; i < bad[6].ranges_m.size(); ++i) bad[6].ranges_m[i] = i % 2 ? nan : inf;  // 10 left
  const hal::Pose2 guess{0.1, -0.2, 0.05};
  for (std::size_t k = 0; k < bad.size(); ++k) {
    for (const bool bad_is_reference : {false, true}) {
      const ScanMatchResult r =
          bad_is_reference ? match_scans(bad[k], good, guess) : match_scans(good, bad[k], guess);
      EXPECT_FALSE(r.converged) << "case " << k << " as " << (bad_is_reference ? "reference" : "current");
      EXPECT_EQ(r.delta.x_m, guess.x_m);
      EXPECT_EQ(r.delta.yaw_rad, guess.yaw_rad);
      EXPECT_TRUE(r.covariance.allFinite());
    }
    ScanMatcher m;
    m.set_reference(good);
    EXPECT_EQ(m.cost(bad[k], guess), std::numeric_limits<double>::infinity()) << "case " << k;
  }
  EXPECT_FALSE(ScanMatcher().match(good, guess).converged);  // no reference set
  EXPECT_TRUE(match_scans(good, good, guess).converged);     // the fixture itself is fine
}

TEST(ScanMatcher, ScanWithNegativeIncrementMatchesLikeItsMirror) {
  Rig rig(cluttered_room_models());
  const hal::Pose2 start{4.0, 3.0, -0.5}, motion{0.12, 0.1, 7 * kDeg};
  const hal::LaserScan ref = rig.scan(start), cur = rig.scan(compose(start, motion));
  hal::LaserScan flipped = cur;  // same beams listed from the last to the first
  std::swap(flipped.angle_min_rad, flipped.angle_max_rad);
  flipped.angle_increment_rad = -cur.angle_increment_rad;
  std::reverse(flipped.ranges_m.begin(), flipped.ranges_m.end());
  const hal::Pose2 guess = add(motion, 0.05, -0.05, 2 * kDeg);
  const ScanMatchResult a = match_scans(ref, cur, guess), b = match_scans(ref, flipped, guess);
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_NEAR(a.delta.x_m, b.delta.x_m, 1e-4);
  EXPECT_NEAR(a.delta.y_m, b.delta.y_m, 1e-4);
  EXPECT_NEAR(a.delta.yaw_rad, b.delta.yaw_rad, 1e-4);
  EXPECT_LT(std::hypot(b.delta.x_m - motion.x_m, b.delta.y_m - motion.y_m), 0.01);
}

}  // namespace
}  // namespace aimbot::stack
