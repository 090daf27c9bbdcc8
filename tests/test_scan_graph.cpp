// Scan-level pose-graph refinement (issue 3) on simulated LMS100 scans: a
// jittered loop in a cluttered room is pulled back toward the truth, a
// corridor keeps the given advance along its axis (no invented motion), and
// invalid scans are counted, not fatal.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "aimbot/hal/pose2.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/sim/world.hpp"
#include "aimbot/stack/probability_grid.hpp"
#include "aimbot/stack/scan_graph.hpp"
#include "test_util.hpp"

namespace aimbot::stack {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Rig {
  explicit Rig(const std::string& models)
      : world(sim::load_world(test::write_file(test::temp_dir("world") + "/w.sdf", test::sdf_world(models)))),
        scene(world, {}), lidar(sim::LidarConfig{}) {}
  hal::LaserScan scan(const hal::Pose2& p, double stamp) {
    const Eigen::Isometry3d T = Eigen::Translation3d(p.x_m, p.y_m, 0.3) * Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ());
    return lidar.scan(scene, T, stamp, rng);
  }
  sim::World world;
  sim::Scene scene;
  sim::LidarModel lidar;
  sim::Rng rng{11};
};

std::string cluttered_room() {
  return test::room_models() + test::sdf_box("c1", 2.0, 6.2, 0.5, 0.6, 0.4, 1.0, 0.3) +
         test::sdf_box("c2", 7.0, 2.0, 0.5, 1.0, 0.5, 1.0, -0.5) + test::sdf_box("c3", 3.2, 1.2, 0.5, 0.3, 0.3, 1.0) +
         test::sdf_box("c4", 8.3, 5.5, 0.5, 0.5, 1.2, 1.0, 0.8);
}

// Mean error of consecutive relative poses (m) against the truth.
double relative_error(const std::vector<hal::Pose2>& est, const std::vector<hal::Pose2>& truth) {
  double sum = 0.0;
  for (std::size_t k = 1; k < est.size(); ++k) {
    const hal::Pose2 e = hal::between(hal::between(truth[k - 1], truth[k]), hal::between(est[k - 1], est[k]));
    sum += std::hypot(e.x_m, e.y_m);
  }
  return sum / static_cast<double>(est.size() - 1);
}

std::vector<const hal::LaserScan*> pointers(const std::vector<hal::LaserScan>& scans) {
  std::vector<const hal::LaserScan*> out;
  for (const auto& s : scans) out.push_back(&s);
  return out;
}

TEST(ScanGraph, PullsAJitteredLoopBackTowardTheTruth) {
  Rig rig(cluttered_room());
  // Two laps of a 5 x 3 m rectangle, 0.25 m apart: the second lap revisits the first.
  std::vector<hal::Pose2> truth;
  const hal::Pose2 corners[4] = {{2.5, 2.5, 0.0}, {7.5, 2.5, M_PI / 2}, {7.5, 5.5, M_PI}, {2.5, 5.5, -M_PI / 2}};
  for (int lap = 0; lap < 2; ++lap)
    for (int side = 0; side < 4; ++side) {
      const hal::Pose2& a = corners[side];
      const hal::Pose2& b = corners[(side + 1) % 4];
      const int steps = static_cast<int>(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / 0.25);
      for (int s = 0; s < steps; ++s) {
        const double f = static_cast<double>(s) / steps;
        truth.push_back({a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), a.yaw_rad + 0.1 * std::sin(3.0 * f)});
      }
    }
  std::vector<hal::LaserScan> scans;
  for (std::size_t k = 0; k < truth.size(); ++k) scans.push_back(rig.scan(truth[k], 0.1 * static_cast<double>(k)));
  // A SLAM-like estimate: the truth (relative to the first pose) plus jitter
  // of 2 cm / 0.6 degrees per scan and a slow drift.
  sim::Rng noise(3);
  std::vector<hal::Pose2> initial;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(truth.size());
    const hal::Pose2 rel = hal::between(truth[0], truth[k]);
    const double j = k == 0 ? 0.0 : 1.0;  // the first pose is the gauge: exact
    initial.push_back({rel.x_m + j * (0.02 * noise.normal() + 0.03 * t), rel.y_m + j * 0.02 * noise.normal(),
                       rel.yaw_rad + j * 0.6 * kDeg * noise.normal()});
  }
  std::vector<hal::Pose2> truth_rel;
  for (const auto& p : truth) truth_rel.push_back(hal::between(truth[0], p));

  ScanGraphStats stats;
  const std::vector<hal::Pose2> refined = refine_scan_graph(pointers(scans), hal::Pose2{}, initial, {}, &stats);
  ASSERT_EQ(refined.size(), truth.size());
  const double before = relative_error(initial, truth_rel), after = relative_error(refined, truth_rel);
  EXPECT_GT(before, 0.02);
  EXPECT_LT(after, 0.006) << "before " << before;
  EXPECT_GT(stats.loop_edges, 20u);  // the second lap matched against the first
  EXPECT_EQ(stats.unmatched, 0u);
  // The absolute error does not grow either: loops and priors hold the shape.
  double worst = 0.0;
  for (std::size_t k = 0; k < refined.size(); ++k)
    worst = std::max(worst, std::hypot(refined[k].x_m - truth_rel[k].x_m, refined[k].y_m - truth_rel[k].y_m));
  EXPECT_LT(worst, 0.03);
}

TEST(ScanGraph, CorridorKeepsTheGivenAdvanceAlongItsAxis) {
  // Parallel walls 200 m long: nothing in range ends the corridor.
  Rig rig(test::sdf_box("wall_s", 0, -1.1, 1.25, 200, 0.2, 2.5) + test::sdf_box("wall_n", 0, 1.6, 1.25, 200, 0.2, 2.5));
  std::vector<hal::LaserScan> scans;
  std::vector<hal::Pose2> initial;
  sim::Rng noise(5);
  for (int k = 0; k < 40; ++k) {
    scans.push_back(rig.scan({0.1 * k, 0.0, 0.0}, 0.1 * k));
    // The estimate believes 0.12 m per step (odometry over-reads) and is
    // jittered 2 cm across the corridor.
    initial.push_back({0.12 * k, k == 0 ? 0.0 : 0.02 * noise.normal(), 0.0});
  }
  const std::vector<hal::Pose2> refined = refine_scan_graph(pointers(scans), hal::Pose2{}, initial);
  // Across: observed, the jitter is gone. Along: unobservable, the given
  // advance is kept (not collapsed to standing still).
  double across = 0.0;
  for (const auto& p : refined) across = std::max(across, std::abs(p.y_m));
  EXPECT_LT(across, 0.006);
  EXPECT_NEAR(refined.back().x_m, initial.back().x_m, 0.02);
}

// Issue 14: a pose gone wild (1e9 m, NaN) must neither overflow the cell
// index nor take the memory: the scan is refused and the grid stays as it was.
TEST(ProbabilityGridBounds, AScanFarAwayOrNotFiniteIsRefusedNotInserted) {
  ProbabilityGrid grid(0.05);
  ASSERT_TRUE(grid.insert({0, 0}, {{1, 0}, {0, 1}}));
  const hal::OccupancyGrid before = grid.to_occupancy_grid();
  EXPECT_FALSE(grid.insert({1e9, 0}, {{1e9 + 1, 0}}));
  EXPECT_FALSE(grid.insert({0, 0}, {{1e9, 0}}));
  EXPECT_FALSE(grid.insert({0, 0}, {{std::nan(""), 0}}));
  EXPECT_FALSE(grid.insert({0, 0}, {{5e5, 5e5}})) << "within the coordinate bound, but the grid would be 1e14 cells";
  const hal::OccupancyGrid after = grid.to_occupancy_grid();
  EXPECT_EQ(after.width, before.width);
  EXPECT_EQ(after.cells, before.cells);
  EXPECT_TRUE(grid.insert({0, 0}, {{2, 2}}));
}

// A beam that returned nothing clears free space only up to a wall the grid
// already holds: spurious no-returns (the LMS100 gives them on dark or
// glancing surfaces) used to clear streaks of free space behind every wall
// near the robot, which the explorer then chased as frontiers.
TEST(ProbabilityGridNoReturn, ClearsUpToAKnownWallNotThroughIt) {
  ProbabilityGrid grid(0.05);
  // A wall at x = 2 m seen from the origin, three scans.
  std::vector<Eigen::Vector2d> wall;
  for (double y = -0.5; y <= 0.5; y += 0.02) wall.emplace_back(2.0, y);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(grid.insert({0, 0}, wall));
  // Many no-return beams straight through it, 5 m long.
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(grid.insert({0, 0}, {}, {{5.0, 0.01}, {5.0, -0.21}}));
  const Eigen::Vector2i wall_cell = grid.cell_of({2.0, 0.01}), behind = grid.cell_of({3.0, 0.01}), before = grid.cell_of({1.0, 0.01});
  EXPECT_GT(grid.log_odds(wall_cell.x(), wall_cell.y()), 0.0f) << "the wall is kept";
  EXPECT_FALSE(grid.observed(behind.x(), behind.y())) << "nothing is cleared behind it";
  EXPECT_LT(grid.log_odds(before.x(), before.y()), -1.0f) << "the ray still clears in front of it";
  // With no wall in the way the same beams clear their whole length.
  ProbabilityGrid open(0.05);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(open.insert({0, 0}, {}, {{5.0, 0.01}}));
  const Eigen::Vector2i far = open.cell_of({4.5, 0.01});
  EXPECT_LT(open.log_odds(far.x(), far.y()), -0.5f);
}

// Issue 15: memory follows what was observed, not the bounding box. Two
// rooms 300 m apart make bounds of some 6,000 x 200 cells; only the tiles the
// rays crossed are held, and the output map covers the bounds as before.
TEST(ProbabilityGridTiles, MemoryFollowsTheObservedAreaNotItsBounds) {
  ProbabilityGrid grid(0.05);
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 360; ++k) ring.emplace_back(3.0 * std::cos(k * M_PI / 180.0), 3.0 * std::sin(k * M_PI / 180.0));
  std::vector<Eigen::Vector2d> far_ring;
  for (const auto& p : ring) far_ring.push_back(p + Eigen::Vector2d(300.0, 0.0));
  for (int k = 0; k < 4; ++k) {  // four scans each: free and occupied beyond doubt
    ASSERT_TRUE(grid.insert({0, 0}, ring));
    ASSERT_TRUE(grid.insert({300.0, 0.0}, far_ring));
  }
  const long long cells = static_cast<long long>(grid.size().x()) * grid.size().y();
  ASSERT_GT(cells, 6000LL * 100LL);
  // A dense grid held 19 bytes a cell (log-odds, flags, scan stamps, hit means).
  EXPECT_LT(static_cast<double>(grid.memory_bytes()), 0.05 * 19.0 * static_cast<double>(cells));
  const hal::OccupancyGrid map = grid.to_occupancy_grid();
  EXPECT_EQ(static_cast<long long>(map.cells.size()), cells);
  const Eigen::Vector2i wall = grid.cell_of({303.0, 0.0}), centre = grid.cell_of({300.2, 0.1});
  EXPECT_EQ(map.at(wall.x() - grid.min_cell().x(), wall.y() - grid.min_cell().y()), 100);
  EXPECT_EQ(map.at(centre.x() - grid.min_cell().x(), centre.y() - grid.min_cell().y()), 0);
  // Between the rooms nothing was observed.
  const Eigen::Vector2i between = grid.cell_of({150.0, 0.0});
  EXPECT_FALSE(grid.observed(between.x(), between.y()));
}

TEST(ScanGraph, InvalidScansAreCountedNotFatal) {
  Rig rig(cluttered_room());
  std::vector<hal::LaserScan> scans;
  std::vector<hal::Pose2> initial;
  for (int k = 0; k < 12; ++k) {
    const hal::Pose2 p{3.0 + 0.2 * k, 4.0, 0.0};
    scans.push_back(rig.scan(p, 0.1 * k));
    initial.push_back({0.2 * k, 0.0, 0.0});
  }
  for (float& r : scans[4].ranges_m) r = std::numeric_limits<float>::quiet_NaN();
  scans[7].ranges_m.clear();
  ScanGraphStats stats;
  const std::vector<hal::Pose2> refined = refine_scan_graph(pointers(scans), hal::Pose2{}, initial, {}, &stats);
  ASSERT_EQ(refined.size(), initial.size());
  EXPECT_EQ(stats.unmatched, 2u);
  for (std::size_t k = 0; k < refined.size(); ++k) {
    EXPECT_TRUE(std::isfinite(refined[k].x_m) && std::isfinite(refined[k].y_m) && std::isfinite(refined[k].yaw_rad));
    EXPECT_NEAR(refined[k].x_m, initial[k].x_m, 0.01) << k;
  }
  // Fewer poses than scans (or the reverse): the shorter length is used.
  initial.resize(5);
  EXPECT_EQ(refine_scan_graph(pointers(scans), hal::Pose2{}, initial).size(), 5u);
}

}  // namespace
}  // namespace aimbot::stack
