// The exploration yardstick: the explorer with perfect mapping and motion
// explores a known world completely, along a sensible path.
#include <gtest/gtest.h>

#include <cmath>

#include "exploration_yardstick.hpp"

namespace aimbot::tools {
namespace {

// Two 4 x 4 m rooms joined by a 1 m door, 5 cm cells; walls 100, free 0,
// outside -1.
hal::OccupancyGrid two_rooms() {
  hal::OccupancyGrid g;
  g.width = 170;
  g.height = 90;
  g.origin = {-0.25, -0.25, 0.0};
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, -1);
  for (int r = 5; r < 85; ++r)
    for (int c = 5; c < 165; ++c) g.at(c, r) = 0;
  for (int c = 4; c < 166; ++c) g.at(c, 4) = g.at(c, 85) = 100;
  for (int r = 4; r < 86; ++r) g.at(4, r) = g.at(165, r) = 100;
  for (int r = 4; r < 86; ++r)
    if (r < 35 || r >= 55) g.at(84, r) = g.at(85, r) = 100;
  return g;
}

TEST(Yardstick, ExploresBothRoomsCompletely) {
  const hal::OccupancyGrid g = two_rooms();
  YardstickSensor lidar;
  lidar.range_m = 10.0;
  const YardstickResult r = oracle_exploration(g, g, {1.0, 2.0, 0.0}, 0.3, {}, {}, lidar);
  EXPECT_EQ(r.status, stack::exploration::ExplorationStatus::kComplete) << r.stop_reason << " after " << r.path_m << " m, " << r.goals << " goals";
  for (const auto& n : r.left) ADD_FAILURE() << "left at " << n.at_m.transpose() << ": " << n.reason;
  // It must at least get through the door into the second room (about 3 m)
  // and not wander (a tour of both rooms is well under 20 m).
  EXPECT_GT(r.path_m, 2.5);
  EXPECT_LT(r.path_m, 20.0);
}

}  // namespace
}  // namespace aimbot::tools
