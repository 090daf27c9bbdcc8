// The LiDAR obstacle layer (marking, ray-traced clearing, REP-117 readings,
// beams leaving the grid), the rolling window, and the global and local
// costmaps' combination of layers.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "costmap_test_util.hpp"

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"

namespace aimbot::stack::costmap {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct Circle {
  Eigen::Vector2d c;
  double r;
};

// A 541-beam, 270 degree scan from `pose` of the wall x = wall_x and circles
// (2D ray casting); +inf where nothing is hit within range_max.
hal::LaserScan synthetic_scan(const hal::Pose2& pose, double wall_x, const std::vector<Circle>& circles = {}) {
  hal::LaserScan s;
  s.angle_min_rad = static_cast<float>(-0.75 * M_PI);
  s.angle_max_rad = static_cast<float>(0.75 * M_PI);
  s.angle_increment_rad = static_cast<float>(0.5 * M_PI / 180.0);
  s.range_min_m = 0.05f;
  s.range_max_m = 18.0f;
  const Eigen::Vector2d o(pose.x_m, pose.y_m);
  for (int i = 0; i < 541; ++i) {
    const double a = pose.yaw_rad + s.angle_min_rad + i * static_cast<double>(s.angle_increment_rad);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double t = 1e9;
    if (d.x() > 1e-9) t = (wall_x - o.x()) / d.x();
    for (const Circle& k : circles) {
      const Eigen::Vector2d oc = o - k.c;
      const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - k.r * k.r);
      if (disc >= 0.0 && -b - std::sqrt(disc) > 0.0) t = std::min(t, -b - std::sqrt(disc));
    }
    s.ranges_m.push_back(t <= s.range_max_m ? static_cast<float>(t) : kInf);
  }
  return s;
}

using test::frame_of;

int lethal_within(const Costmap& c, const Eigen::Vector2d& p, double radius_m) {
  int n = 0;
  for (int r = 0; r < c.frame().height; ++r)
    for (int col = 0; col < c.frame().width; ++col)
      n += c.at(col, r) == kLethalObstacle && (c.frame().center_of(col, r) - p).norm() <= radius_m;
  return n;
}

int lethal_count(const Costmap& c) { return static_cast<int>(std::count(c.cells().begin(), c.cells().end(), kLethalObstacle)); }

// 8 x 6 m, 5 cm cells, origin (0, 0); laser at (1, 2) facing +x; wall x = 4.02.
const GridFrame kRoom = frame_of(160, 120, 0.05, Eigen::Vector2d::Zero());
const hal::Pose2 kLaser{1.0, 2.0, 0.0};
const Circle kPerson{{2.5, 2.0}, 0.25};

TEST(ObstacleLayer, MarksAWallAndClearsAPersonWhoWalkedAway) {
  ObstacleLayer layer(kRoom, ObstacleLayerOptions{});
  layer.add_scan(synthetic_scan(kLaser, 4.02, {kPerson}), kLaser);
  EXPECT_GT(lethal_within(layer.costs(), kPerson.c, 0.3), 8);
  layer.add_scan(synthetic_scan(kLaser, 4.02), kLaser);  // the person left
  EXPECT_EQ(lethal_within(layer.costs(), kPerson.c, 0.4), 0);
  for (double y = 1.0; y <= 3.0; y += 0.05)
    EXPECT_EQ(layer.costs().cost_at(Eigen::Vector2d(4.03, y)), kLethalObstacle) << "wall at y " << y;
  // Only the wall: every lethal cell is in its column.
  for (int r = 0; r < kRoom.height; ++r)
    for (int c = 0; c < kRoom.width; ++c)
      if (layer.costs().at(c, r) == kLethalObstacle) {
        EXPECT_EQ(c, 80) << "row " << r;
      }
}

TEST(ObstacleLayer, InvalidReadingsDoNothingNoReturnsClearToTheClearingRange) {
  ObstacleLayerOptions o;
  o.clear_max_range_m = 2.0;
  ObstacleLayer layer(kRoom, o);
  hal::LaserScan first = synthetic_scan(kLaser, 4.02, {kPerson});
  layer.add_scan(first, kLaser);
  const Costmap before = layer.costs();
  ASSERT_GT(lethal_count(before), 20);
  hal::LaserScan s = first;
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), -kInf, 0.01f /* < range_min */}) {
    std::fill(s.ranges_m.begin(), s.ranges_m.end(), bad);
    layer.add_scan(s, kLaser);
    EXPECT_EQ(layer.costs().cells(), before.cells()) << "reading " << bad;
  }
  // No return (+inf, or a finite reading beyond range_max): clears the
  // person 1.25 m away, keeps the wall 3 m away (beyond clear_max_range_m),
  // marks nothing.
  for (const float none : {kInf, 25.0f}) {
    ObstacleLayer l2(kRoom, o);
    l2.add_scan(first, kLaser);
    std::fill(s.ranges_m.begin(), s.ranges_m.end(), none);
    l2.add_scan(s, kLaser);
    EXPECT_EQ(lethal_within(l2.costs(), kPerson.c, 0.4), 0) << "reading " << none;
    EXPECT_EQ(l2.costs().cost_at(Eigen::Vector2d(4.03, 1.0)), kLethalObstacle) << "reading " << none;
    EXPECT_EQ(lethal_count(l2.costs()), lethal_count(before) - lethal_within(before, kPerson.c, 0.4));
  }
}

TEST(ObstacleLayer, MarkingRangeAndHitsBeyondTheClearingRange) {
  ObstacleLayerOptions o;
  o.mark_max_range_m = 2.0;
  ObstacleLayer near_only(kRoom, o);
  near_only.add_scan(synthetic_scan(kLaser, 4.02, {kPerson}), kLaser);
  EXPECT_GT(lethal_within(near_only.costs(), kPerson.c, 0.3), 8);
  EXPECT_EQ(lethal_within(near_only.costs(), Eigen::Vector2d(4.03, 2.0), 1.0), 0);  // wall 3 m away: not marked
  // Marked from 1.5 m, then seen from 3 m (beyond the marking range): each
  // beam clears up to its hit cell, not the hit cell itself.
  const hal::Pose2 close{2.5, 2.0, 0.0};
  near_only.add_scan(synthetic_scan(close, 4.02), close);
  ASSERT_GT(lethal_within(near_only.costs(), Eigen::Vector2d(4.03, 2.0), 0.5), 15);
  const hal::LaserScan far = synthetic_scan(kLaser, 4.02);
  near_only.add_scan(far, kLaser);
  int hits = 0;
  for (std::size_t i = 0; i < far.ranges_m.size(); ++i) {
    const double a = far.angle_min_rad + static_cast<double>(i) * far.angle_increment_rad;
    const Eigen::Vector2d p = Eigen::Vector2d(kLaser.x_m, kLaser.y_m) + far.ranges_m[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (std::abs(p.y() - 2.0) > 0.4 || !std::isfinite(far.ranges_m[i])) continue;  // where the wall was marked
    ++hits;
    EXPECT_EQ(near_only.costs().cost_at(p), kLethalObstacle) << "beam " << i << " hit " << p.transpose();
  }
  EXPECT_GT(hits, 10);
  EXPECT_EQ(lethal_within(near_only.costs(), kPerson.c, 0.4), 0);
}

TEST(ObstacleLayer, BeamsFromOutsideAndLeavingTheGridAreClipped) {
  // Laser 2 m west of the grid, facing it: the wall is still marked and the
  // person cleared once gone; beams that never enter the grid do nothing.
  const hal::Pose2 outside{-2.0, 2.0, 0.0};
  ObstacleLayer layer(kRoom, ObstacleLayerOptions{});
  layer.add_scan(synthetic_scan(outside, 4.02, {kPerson}), outside);
  EXPECT_GT(lethal_within(layer.costs(), kPerson.c, 0.3), 5);
  layer.add_scan(synthetic_scan(outside, 4.02), outside);
  EXPECT_EQ(lethal_within(layer.costs(), kPerson.c, 0.4), 0);
  EXPECT_GT(lethal_within(layer.costs(), Eigen::Vector2d(4.025, 2.0), 0.08), 0);  // the wall behind the person
  // Facing away, every beam leaves the grid at once or never enters.
  const hal::Pose2 away{-2.0, 2.0, M_PI};
  const Costmap before = layer.costs();
  layer.add_scan(synthetic_scan(away, 100.0), away);
  EXPECT_EQ(layer.costs().cells(), before.cells());
}

TEST(ObstacleLayer, ClearDiscAndClear) {
  ObstacleLayer layer(kRoom, ObstacleLayerOptions{});
  layer.add_scan(synthetic_scan(kLaser, 4.02, {kPerson}), kLaser);
  layer.clear_disc(kPerson.c, 0.5);
  EXPECT_EQ(lethal_within(layer.costs(), kPerson.c, 0.5), 0);
  EXPECT_GT(lethal_count(layer.costs()), 20);
  layer.clear();
  EXPECT_EQ(lethal_count(layer.costs()), 0);
}

TEST(ObstacleLayer, RollingWindowKeepsWorldFixedObstacles) {
  ObstacleLayer layer(frame_of(120, 120, 0.05, Eigen::Vector2d(-3.0, -3.0)), ObstacleLayerOptions{});
  const hal::Pose2 laser{0.0, 0.0, 0.0};
  layer.add_scan(synthetic_scan(laser, 100.0, {{{1.0, 0.5}, 0.1}}), laser);
  std::vector<Eigen::Vector2d> marked;
  const GridFrame f0 = layer.costs().frame();
  for (int r = 0; r < f0.height; ++r)
    for (int c = 0; c < f0.width; ++c)
      if (layer.costs().at(c, r) == kLethalObstacle) marked.push_back(f0.center_of(c, r));
  ASSERT_GT(marked.size(), 3u);
  layer.move_origin(Eigen::Vector2d(-2.63, -3.41));  // 7.4 and -8.2 cells: whole-cell shift (7, -8)
  const GridFrame& f1 = layer.costs().frame();
  EXPECT_NEAR(f1.origin_m.x(), -3.0 + 7 * 0.05, 1e-12);
  EXPECT_NEAR(f1.origin_m.y(), -3.0 - 8 * 0.05, 1e-12);
  for (const auto& p : marked) EXPECT_EQ(layer.costs().cost_at(p), kLethalObstacle) << p.transpose();
  EXPECT_EQ(lethal_count(layer.costs()), static_cast<int>(marked.size()));
  layer.move_origin(Eigen::Vector2d(1.5, -3.4));  // the obstacle leaves the window (x < origin)
  EXPECT_EQ(lethal_count(layer.costs()), 0);
  layer.move_origin(Eigen::Vector2d(-3.0, -3.0));  // and is forgotten
  EXPECT_EQ(lethal_count(layer.costs()), 0);
}

TEST(LocalCostmap, RecenterKeepsObstaclesAndInflates) {
  CostmapOptions o;
  LocalCostmap local(o);
  local.recenter(Eigen::Vector2d(0.0, 0.0));
  const hal::Pose2 laser{0.0, 0.0, 0.0};
  local.add_scan(synthetic_scan(laser, 100.0, {{{1.0, 0.5}, 0.1}}), laser);
  local.update();
  const Eigen::Vector2d obstacle(0.9106, 0.4553);  // the circle's side facing the laser
  ASSERT_EQ(local.inflated().cost_at(obstacle), kLethalObstacle);
  const Eigen::Vector2d robot(0.37, -0.41);
  local.recenter(robot);
  local.update();
  const GridFrame& f = local.inflated().frame();
  EXPECT_EQ(f.width, 120);
  const Eigen::Vector2d centre = f.origin_m + Eigen::Vector2d::Constant(3.0);
  EXPECT_LE((centre - robot).cwiseAbs().maxCoeff(), 0.025 + 1e-9);
  EXPECT_EQ(local.combined().cost_at(obstacle), kLethalObstacle);
  EXPECT_EQ(local.inflated().cost_at(obstacle), kLethalObstacle);
  EXPECT_EQ(local.inflated().cost_at(obstacle - Eigen::Vector2d(0.2, 0.0)), kInscribedObstacle);
  EXPECT_EQ(local.inflated().cost_at(Eigen::Vector2d(-1.0, -2.0)), kFreeSpace);
  local.clear_disc(Eigen::Vector2d(1.0, 0.5), 0.5);
  local.update();
  EXPECT_EQ(lethal_count(local.combined()), 0);
}

hal::OccupancyGrid half_unknown_map(double x0, double y0, int w, int h) {
  hal::OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = 0.05;
  g.origin = hal::Pose2{x0, y0, 0.0};
  g.cells.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (x0 + (c + 0.5) * 0.05 > 3.0) g.at(c, r) = -1;  // unknown east of x = 3
  return g;
}

TEST(GlobalCostmap, SensorLethalOverridesUnknownAndLayersFollowAGrowingMap) {
  CostmapOptions o;
  GlobalCostmap global(o);
  EXPECT_FALSE(global.has_map());
  global.add_scan(synthetic_scan(kLaser, 4.02), kLaser);  // no map yet: ignored
  global.update();
  hal::OccupancyGrid map = half_unknown_map(0.0, 0.0, 100, 80);  // 5 x 4 m
  map.at(20, 60) = 100;                                          // a static obstacle at (1.025, 3.025)
  global.set_static_map(map);
  global.add_scan(synthetic_scan(kLaser, 4.02, {kPerson}), kLaser);
  global.update();
  const Costmap& c = global.combined();
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(4.03, 1.0)), kLethalObstacle);  // LiDAR wall in unknown space
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(4.5, 1.0)), kNoInformation);
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(1.02, 3.02)), kLethalObstacle);  // static
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(0.5, 0.5)), kFreeSpace);
  EXPECT_GT(lethal_within(c, kPerson.c, 0.3), 8);
  EXPECT_EQ(global.inflated().cost_at(Eigen::Vector2d(1.02, 3.22)), kInscribedObstacle);
  EXPECT_EQ(global.inflated().cost_at(Eigen::Vector2d(4.5, 1.0)), kNoInformation);
  const int lidar_lethal = lethal_count(c) - 1;
  // The SLAM map grew west and south by 1 m and east by 2 m: the LiDAR
  // obstacles stay where they are in the map frame.
  global.set_static_map(half_unknown_map(-1.0, -1.0, 180, 120));
  global.update();
  const Costmap& g = global.combined();
  EXPECT_EQ(g.frame().width, 180);
  EXPECT_EQ(lethal_count(g), lidar_lethal);  // the static obstacle is gone from the new map
  EXPECT_EQ(g.cost_at(Eigen::Vector2d(4.03, 1.0)), kLethalObstacle);
  EXPECT_GT(lethal_within(g, kPerson.c, 0.3), 8);
  EXPECT_EQ(g.cost_at(Eigen::Vector2d(6.5, 1.0)), kNoInformation);
  global.clear_obstacles();
  global.update();
  EXPECT_EQ(lethal_count(global.combined()), 0);
}

TEST(GlobalCostmap, DisabledLidarIgnoresScans) {
  CostmapOptions o;
  o.use_lidar = false;
  GlobalCostmap global(o);
  global.set_static_map(half_unknown_map(0.0, 0.0, 100, 80));
  global.add_scan(synthetic_scan(kLaser, 4.02, {kPerson}), kLaser);
  global.update();
  EXPECT_EQ(lethal_count(global.combined()), 0);
  EXPECT_EQ(global.static_layer().frame().width, 100);
}

}  // namespace
}  // namespace aimbot::stack::costmap
