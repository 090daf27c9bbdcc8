// Map judging against a true grid: IoU, explored fraction, and the colours
// of the built-over-true map in the mission report.
#include <gtest/gtest.h>

#include <cmath>

#include "aimbot/eval/map_metrics.hpp"

namespace aimbot::eval {
namespace {

// A 2 x 2 m room at 5 cm: walls on the border, free inside.
hal::OccupancyGrid room() {
  hal::OccupancyGrid g;
  g.width = g.height = 40;
  g.cells.assign(40 * 40, 0);
  for (int i = 0; i < 40; ++i) g.at(i, 0) = g.at(i, 39) = g.at(0, i) = g.at(39, i) = 100;
  return g;
}

using C = MapComparisonColours;
const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();

TEST(MapMetrics, PerfectMapHasIouOneAndEverythingExplored) {
  const hal::OccupancyGrid t = room();
  EXPECT_DOUBLE_EQ(map_iou(t, t, I), 1.0);
  EXPECT_DOUBLE_EQ(explored_fraction(t, t, I), 1.0);
}

TEST(MapMetrics, HalfUnknownMapIsHalfExplored) {
  const hal::OccupancyGrid t = room();
  hal::OccupancyGrid e = t;
  for (int r = 0; r < 40; ++r)
    for (int c = 20; c < 40; ++c) e.at(c, r) = -1;
  EXPECT_NEAR(explored_fraction(t, e, I), 0.5, 1e-9);
  EXPECT_LT(map_iou(t, e, I), 0.6);
}

TEST(MapMetrics, ComparisonColoursFalseMissedAndUnexploredCells) {
  const hal::OccupancyGrid t = room();
  hal::OccupancyGrid e = t;
  e.at(20, 20) = 100;                          // a wall in the middle of the free room
  for (int r = 0; r < 40; ++r) e.at(39, r) = 0;  // the east wall not mapped (free)
  for (int c = 5; c < 10; ++c) e.at(c, 30) = -1;  // a patch never seen
  const auto rgb = map_comparison_rgb(t, e, I);
  const auto at = [&](int c, int r) { return rgb[static_cast<std::size_t>(r) * 40 + c]; };
  EXPECT_EQ(at(20, 20), C::kFalseWall);
  EXPECT_EQ(at(39, 20), C::kMissedWall);  // no mapped wall within a cell of it
  EXPECT_EQ(at(0, 20), C::kWall);
  EXPECT_EQ(at(7, 30), C::kUnexplored);
  EXPECT_EQ(at(10, 10), C::kFree);
}

TEST(MapMetrics, ComparisonUsesTheEstimatesFrame) {
  // The estimate is the truth seen from a frame shifted by 0.5 m in x.
  const hal::OccupancyGrid t = room();
  hal::OccupancyGrid e = t;
  e.origin.x_m = -0.5;
  Eigen::Isometry3d T_truth_est = Eigen::Isometry3d::Identity();
  T_truth_est.translation().x() = 0.5;
  for (const auto& c : map_comparison_rgb(t, e, T_truth_est)) EXPECT_NE(c, C::kFalseWall);
  EXPECT_DOUBLE_EQ(map_iou(t, e, T_truth_est), 1.0);
}

}  // namespace
}  // namespace aimbot::eval

#include "aimbot/eval/rooms.hpp"

namespace aimbot::eval {
namespace {

// Two 3 x 3 m rooms side by side, a 0.1 m wall between them with a door
// `door_m` wide in its middle; free cells 0, walls 100 (5 cm cells).
hal::OccupancyGrid two_rooms(double door_m) {
  hal::OccupancyGrid g;
  g.width = 124;
  g.height = 62;
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int c = 0; c < g.width; ++c) g.at(c, 0) = g.at(c, g.height - 1) = 100;
  for (int r = 0; r < g.height; ++r) g.at(0, r) = g.at(g.width - 1, r) = g.at(61, r) = g.at(62, r) = 100;
  const int half = static_cast<int>(std::lround(door_m / 0.05 / 2));
  for (int r = 31 - half; r < 31 + half; ++r) g.at(61, r) = g.at(62, r) = 0;
  return g;
}

TEST(Rooms, ADoorSeparatesTwoRoomsAndEveryFreeCellHasOne) {
  const RoomLabels rooms = segment_rooms(two_rooms(0.9));
  ASSERT_EQ(rooms.rooms(), 2);
  EXPECT_NEAR(rooms.centre_m[0].x(), 1.55, 0.15);
  EXPECT_NEAR(rooms.centre_m[1].x(), 4.65, 0.15);
  EXPECT_EQ(rooms.at({1.0, 1.5}), 0);
  EXPECT_EQ(rooms.at({5.0, 1.5}), 1);
  EXPECT_EQ(rooms.at({0.06, 0.06}), 0) << "a corner cell joins its room";
  EXPECT_EQ(rooms.at({-1.0, 1.0}), -1);
  const hal::OccupancyGrid g = two_rooms(0.9);
  for (std::size_t i = 0; i < g.cells.size(); ++i) EXPECT_EQ(g.cells[i] == 0, rooms.label[i] >= 0) << i;
}

TEST(Rooms, AnOpeningWiderThanTwiceTheErosionJoinsThem) {
  EXPECT_EQ(segment_rooms(two_rooms(2.0)).rooms(), 1);
  EXPECT_EQ(segment_rooms(two_rooms(0.9), 0.5, 20.0).rooms(), 0) << "rooms smaller than min_room_m2 are none";
}

}  // namespace
}  // namespace aimbot::eval
