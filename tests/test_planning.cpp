// Scan planning (issue 4): known small maps with known answers, the exact
// tour DP against enumeration, local search never worse, K-nearest-wall
// headings perpendicular to a box room's walls, the named failures on bad
// maps (the `aimbot plan` command: test_plan_cli.cpp).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "aimbot/hal/xoshiro.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "planning_test_maps.hpp"
#include "test_util.hpp"

namespace {

namespace pl = aimbot::stack::planning;
using aimbot::hal::OccupancyGrid;

using aimbot::test::rooms_map;

pl::DistanceMatrix random_instance(int n, std::uint64_t seed) {
  aimbot::hal::Xoshiro256 rng(seed);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(rng.uniform(0, 10), rng.uniform(0, 10));
  pl::DistanceMatrix d(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d[i][j] = (p[i] - p[j]).norm();
  return d;
}

double brute_force_optimum(const pl::DistanceMatrix& d, int start) {
  std::vector<int> o(d.size());
  std::iota(o.begin(), o.end(), 0);
  double best = 1e30;
  do {
    if (start >= 0 && o[0] != start) continue;
    best = std::min(best, pl::path_length(d, o));
  } while (std::next_permutation(o.begin(), o.end()));
  return best;
}

bool is_permutation_of_all(const pl::Order& o, std::size_t n) {
  std::vector<int> s = o;
  std::sort(s.begin(), s.end());
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] != static_cast<int>(i)) return false;
  return s.size() == n;
}

TEST(PreparedMap, MajorityVoteEqualsMedianBlur) {
  aimbot::hal::Xoshiro256 rng(3);
  OccupancyGrid g = rooms_map(6, 5, 0.05, {{0.5, 0.5, 5.5, 4.5}});
  for (auto& v : g.cells) if (rng.uniform() < 0.2) v = v == 0 ? -1 : 0;  // heavy speckle both ways
  pl::MapFilterConfig cfg;
  cfg.median_filter_m = 0.45;  // 9 px
  cfg.keep_seen_obstacles = false;
  const pl::PreparedMap m = pl::prepare_map(g, cfg);
  cv::Mat obstacle(g.height, g.width, CV_8U), expected;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) obstacle.at<std::uint8_t>(r, c) = (g.at(c, r) < 0 || g.at(c, r) >= 50) ? 255 : 0;
  cv::medianBlur(obstacle, expected, 9);
  int differ = 0;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) differ += (expected.at<std::uint8_t>(r, c) == 0) != (m.free[m.index(c, r)] == 1);
  EXPECT_EQ(differ, 0);
}

TEST(PreparedMap, WallDistanceOfABoxRoom) {
  const OccupancyGrid g = rooms_map(5, 5, 0.05, {{0.5, 0.5, 4.5, 4.5}});
  const pl::PreparedMap m = pl::prepare_map(g, {});
  int c = 0, r = 0;
  ASSERT_TRUE(m.cell_of({2.5, 2.5}, &c, &r));
  EXPECT_NEAR(m.wall_distance_m[m.index(c, r)], 2.0, 0.03);  // centre: 2 m to every wall
  ASSERT_TRUE(m.cell_of({1.0, 2.5}, &c, &r));
  EXPECT_NEAR(m.wall_distance_m[m.index(c, r)], 0.5, 0.03);
}

TEST(BandGoals, InTheBandAndSpacedApart) {
  const OccupancyGrid g = rooms_map(8, 6, 0.025, {{0.5, 0.5, 7.5, 5.5}});
  const pl::PreparedMap m = pl::prepare_map(g, {});
  const pl::BandGoalConfig cfg;  // 0.8-0.85 m, blocks 0.625 m, spacing 0.884 m
  const auto goals = pl::generate_band_goals(m, cfg);
  ASSERT_GE(goals.size(), 10u);
  for (std::size_t i = 0; i < goals.size(); ++i) {
    // The goals lie on the ring 0.8-0.85 m inside the walls of the 7 x 5 m room.
    const Eigen::Vector2d p = goals[i];
    const double wall = std::min({p.x() - 0.5, 7.5 - p.x(), p.y() - 0.5, 5.5 - p.y()});
    EXPECT_GE(wall, 0.8 - 0.03);
    EXPECT_LE(wall, 0.85 + 0.03);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((goals[j] - p).norm(), cfg.min_goal_spacing_m);
  }
  // The ring is (7 - 1.65) x (5 - 1.65) m: its perimeter over the spacing bounds the count.
  EXPECT_LE(goals.size(), static_cast<std::size_t>(2 * (5.35 + 3.35) / 0.884) + 4);
  // A room 1.4 m wide has no cell 0.8 m from its walls: no goal.
  const pl::PreparedMap narrow = pl::prepare_map(rooms_map(4, 3, 0.025, {{0.5, 0.5, 3.5, 1.9}}), {});
  EXPECT_TRUE(pl::generate_band_goals(narrow, cfg).empty());
}

TEST(Tour, ExactDpMatchesEnumeration) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int n = 4 + static_cast<int>(seed % 5);  // 4..8 goals
    const auto d = random_instance(n, seed);
    for (int start : {-1, 0}) {
      const pl::Order o = pl::exact_path(d, start);
      ASSERT_TRUE(is_permutation_of_all(o, d.size()));
      if (start >= 0) {
        EXPECT_EQ(o.front(), start);
      }
      EXPECT_NEAR(pl::path_length(d, o), brute_force_optimum(d, start), 1e-9) << "seed " << seed << " start " << start;
    }
  }
}

TEST(Tour, LocalSearchNeverWorseAndNearOptimal) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto d = random_instance(40, seed);
    aimbot::hal::Xoshiro256 rng(seed + 100);
    pl::Order o(40);
    std::iota(o.begin(), o.end(), 0);
    for (std::size_t i = 39; i > 0; --i) std::swap(o[i], o[rng.below(i + 1)]);
    for (int start : {-1, o[0]}) {
      const pl::Order improved = pl::improve_path(d, o, start);
      ASSERT_TRUE(is_permutation_of_all(improved, 40));
      EXPECT_LE(pl::path_length(d, improved), pl::path_length(d, o) + 1e-9);
      if (start >= 0) {
        EXPECT_EQ(improved.front(), start);
      }
    }
    const pl::Order ours = pl::best_path(d, -1);
    EXPECT_LE(pl::path_length(d, ours), pl::path_length(d, pl::brute_force_dgsp(d, -1)) + 1e-9);
    for (const pl::Order& h : {pl::mst_walk(d, -1), pl::prim_order(d, -1), pl::dgsp(d, -1)}) EXPECT_TRUE(is_permutation_of_all(h, 40));
  }
  // On 9 goals the heuristic alone against the optimum: within 1 %.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto d = random_instance(9, seed);
    EXPECT_LE(pl::path_length(d, pl::local_search_path(d, -1)), 1.01 * pl::path_length(d, pl::exact_path(d, -1)));
  }
}

TEST(Tour, DgspTakesTheMustTakeEdge) {
  // From A=0: B=1 is nearest (1.0) but has C=2 nearer (0.5), so 0-1 is only
  // "potentially optimal"; D=3 at 1.2 has A as its nearest: it must be taken.
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {1, 0}, {1.5, 0}, {-1.2, 0}};
  pl::DistanceMatrix d(4, std::vector<double>(4));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d[i][j] = (p[i] - p[j]).norm();
  const pl::Order o = pl::dgsp(d, 0);
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[1], 3);
}

TEST(ScanAngles, PerpendicularToTheWallsOfABoxRoom) {
  const OccupancyGrid g = rooms_map(5, 5, 0.05, {{0.5, 0.5, 4.5, 4.5}});
  const pl::PreparedMap m = pl::prepare_map(g, {});
  const pl::CoverageGrid cg = pl::make_coverage_grid(m, 0.1, 0.35, std::nullopt);
  pl::ScanAngleConfig cfg;
  cfg.search_radius_m = 2.3;  // the four walls (2 m away), not the corners (2.8 m)
  const auto headings = pl::k_nearest_wall_headings(cg, {2.5, 2.5}, cfg);
  ASSERT_EQ(headings.size(), 4u);
  std::vector<int> quadrant;
  for (double h : headings) {
    const double q = h / (M_PI / 2);
    EXPECT_NEAR(q, std::round(q), 3.0 / 90.0) << "heading " << h * 180 / M_PI << " deg is not perpendicular to a wall";
    quadrant.push_back((static_cast<int>(std::lround(q)) + 4) % 4);
  }
  std::sort(quadrant.begin(), quadrant.end());
  EXPECT_EQ(quadrant, (std::vector<int>{0, 1, 2, 3}));
  // Off centre, nearer the west wall: the nearest wall comes first, facing west.
  const auto off = pl::k_nearest_wall_headings(cg, {1.3, 2.5}, cfg);
  ASSERT_FALSE(off.empty());
  EXPECT_NEAR(std::abs(off.front()), M_PI, 3.0 * M_PI / 180);
}

TEST(CoverageGrid, AWallSeenTooObliquelyIsNotCountedButStillOccludes) {
  // A 10 x 3 m corridor-like room; from near its west end the far part of
  // the south wall is seen at grazing incidence.
  const OccupancyGrid g = rooms_map(11, 4, 0.05, {{0.5, 0.5, 10.5, 3.5}});
  const pl::CoverageGrid cg = pl::make_coverage_grid(pl::prepare_map(g, {}), 0.1, 0.35, std::nullopt);
  const Eigen::Vector2d eye(1.5, 2.0);
  const double step = 0.25 * M_PI / 180.0;
  auto farthest_south = [&](double max_incidence_rad) {
    double far_x = 0.0;
    for (const pl::SeenWall& w : pl::visible_walls(cg, eye, 0.0, 20.0, step, max_incidence_rad)) {
      const Eigen::Vector2d c = cg.center(static_cast<std::size_t>(cg.walls[static_cast<std::size_t>(w.wall)]));
      if (c.y() < 0.6 && c.x() > 1.0 && c.x() < 10.0) far_x = std::max(far_x, c.x());
    }
    return far_x;
  };
  // The south wall's cells (centres at y 0.45) are 1.55 m from the eye: 60
  // degrees of incidence reach 1.55 * tan(60) = 2.68 m east of it, 70
  // degrees 4.26 m.
  EXPECT_GT(farthest_south(M_PI), 8.0);
  EXPECT_NEAR(farthest_south(60.0 * M_PI / 180.0), 1.5 + 2.68, 0.2);
  EXPECT_NEAR(farthest_south(70.0 * M_PI / 180.0), 1.5 + 4.26, 0.2);
  // The east wall, seen head-on, is kept at any limit; nothing behind it is.
  bool east = false;
  for (const pl::SeenWall& w : pl::visible_walls(cg, eye, 0.0, 20.0, step, 30.0 * M_PI / 180.0)) {
    const Eigen::Vector2d c = cg.center(static_cast<std::size_t>(cg.walls[static_cast<std::size_t>(w.wall)]));
    EXPECT_LT(c.x(), 10.6);
    east = east || (c.x() > 10.3 && std::abs(c.y() - 2.0) < 0.3);
  }
  EXPECT_TRUE(east);
}

TEST(ScanAngles, BaseAndPanSplit) {
  pl::CameraModel cam;
  const std::vector<double> h = {0.0, 1.2, -1.3, 3.0};
  const auto shots = pl::split_base_pan(h, cam, 0.5);
  ASSERT_EQ(shots.size(), h.size() * cam.tilts_rad.size());
  int base_yaws = 0;
  double last = 1e9;
  for (const auto& s : shots) {
    EXPECT_LE(std::abs(s.pan_rad), M_PI / 2 + 1e-9);
    EXPECT_NEAR(std::remainder(s.base_yaw_rad + s.pan_rad - s.heading_rad, 2 * M_PI), 0.0, 1e-9);
    if (s.base_yaw_rad != last) ++base_yaws, last = s.base_yaw_rad;
  }
  EXPECT_EQ(base_yaws, 2);  // 4 headings spread over 4.3 rad need two base yaws
  std::vector<double> tilts;
  for (std::size_t k = 0; k < 3; ++k) tilts.push_back(shots[k].tilt_rad * 180 / M_PI);
  EXPECT_NEAR(tilts[0], -30, 1e-9);
  EXPECT_NEAR(tilts[1], 0, 1e-9);
  EXPECT_NEAR(tilts[2], 30, 1e-9);
}

TEST(ScanPlan, BoxRoomWithAnIslandIsCovered) {
  // 8 x 6 m room, a free-standing 1 x 1 m block in the middle.
  OccupancyGrid g = rooms_map(9, 7, 0.05, {{0.5, 0.5, 8.5, 6.5}});
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const double x = (c + 0.5) * 0.05, y = (r + 0.5) * 0.05;
      if (x > 4 && x < 5 && y > 3 && y < 4) g.at(c, r) = 100;
    }
  pl::ScanPlanConfig cfg;
  cfg.start_m = Eigen::Vector2d(1.5, 1.5);
  const pl::ScanPlan p = pl::plan_scan(g, cfg);
  ASSERT_EQ(p.status, pl::PlanStatus::kOk) << p.message;
  EXPECT_GE(p.predicted_coverage_2d, 0.95);
  EXPECT_EQ(p.unreachable_islands, 0);
  EXPECT_LE(p.goals.size(), 8u);
  // The island's faces are seen: some shot points at the block from each side.
  int faces = 0;
  for (const Eigen::Vector2d& face : {Eigen::Vector2d(4.5, 2.9), Eigen::Vector2d(4.5, 4.1), Eigen::Vector2d(3.9, 3.5), Eigen::Vector2d(5.1, 3.5)}) {
    bool seen = false;
    for (const auto& goal : p.goals)
      for (const auto& s : goal.shots) {
        const Eigen::Vector2d v = face - goal.position_m;
        seen = seen || (std::abs(std::remainder(std::atan2(v.y(), v.x()) - s.heading_rad, 2 * M_PI)) < 29 * M_PI / 180 && v.norm() < 4.0);
      }
    faces += seen;
  }
  EXPECT_EQ(faces, 4);
  ASSERT_GE(p.exact_optimum_m, 0.0);
  EXPECT_NEAR(p.tour_length_m, p.exact_optimum_m, 1e-9);
}

TEST(ScanPlan, BadMapsNameTheFailure) {
  EXPECT_EQ(pl::plan_scan(OccupancyGrid{}, {}).status, pl::PlanStatus::kEmptyMap);
  OccupancyGrid unknown = rooms_map(4, 4, 0.05, {});
  std::fill(unknown.cells.begin(), unknown.cells.end(), -1);
  EXPECT_EQ(pl::plan_scan(unknown, {}).status, pl::PlanStatus::kNoFreeCell);
  // A corridor 0.5 m wide: free, but no place for a 0.3 m robot.
  const pl::ScanPlan narrow = pl::plan_scan(rooms_map(4, 3, 0.05, {{0.5, 1.0, 3.5, 1.5}}), {});
  EXPECT_EQ(narrow.status, pl::PlanStatus::kNoReachableGoal);
  EXPECT_FALSE(narrow.message.empty());
  // Band goals in a room too narrow for the band: no goal at all.
  pl::ScanPlanConfig band;
  band.goal_method = pl::GoalMethod::kBand;
  EXPECT_EQ(pl::plan_scan(rooms_map(5, 3, 0.05, {{0.5, 0.5, 4.5, 1.9}}), band).status, pl::PlanStatus::kNoReachableGoal);
  // A crop outside the map.
  pl::ScanPlanConfig crop;
  crop.filter.crop = true;
  crop.filter.crop_x_m = 50;
  EXPECT_EQ(pl::plan_scan(rooms_map(4, 4, 0.05, {{0.5, 0.5, 3.5, 3.5}}), crop).status, pl::PlanStatus::kEmptyMap);
}

TEST(ScanPlan, UnreachableIslandIsReportedAndSkipped) {
  // Two rooms with no door between them; the robot starts in the west one.
  const OccupancyGrid g = rooms_map(10, 5, 0.05, {{0.5, 0.5, 4.5, 4.5}, {5.5, 0.5, 9.5, 4.5}});
  for (const auto method : {pl::GoalMethod::kCoverage, pl::GoalMethod::kBand}) {
    pl::ScanPlanConfig cfg;
    cfg.goal_method = method;
    cfg.start_m = Eigen::Vector2d(2.5, 2.5);
    const pl::ScanPlan p = pl::plan_scan(g, cfg);
    ASSERT_EQ(p.status, pl::PlanStatus::kOk);
    EXPECT_EQ(p.unreachable_islands, 1);
    EXPECT_NE(p.message.find("unreachable island"), std::string::npos);
    for (const auto& goal : p.goals) EXPECT_LT(goal.position_m.x(), 5.0);
    if (method == pl::GoalMethod::kBand) {
      EXPECT_GT(p.unreachable_goals, 0);
    }
  }
}

}  // namespace
