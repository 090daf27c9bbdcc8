// Frontier exploration (issue 12): frontiers and path distances on small
// synthetic costmaps, and the explorer's choices, blacklist and stop reasons
// driven through its input alone.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "costmap_test_util.hpp"

#include "aimbot/stack/exploration/explorer.hpp"
#include "aimbot/stack/exploration/frontiers.hpp"

namespace aimbot::stack::exploration {
namespace {

using costmap::Costmap;
using costmap::kFreeSpace;
using costmap::kLethalObstacle;
using costmap::kNoInformation;

// A 4 x 3 m grid at 5 cm: free in x < free_until_m, unknown beyond, walls
// along y = 0 and y = 3 (top and bottom rows), x = 0 and x = 4 (the grid's
// edge counts as unknown).
Costmap corridor(double free_until_m) {
  Costmap c(costmap::test::frame_of(80, 60, 0.05), kNoInformation);
  for (int row = 0; row < 60; ++row)
    for (int col = 0; col < 80; ++col) {
      const double x = (col + 0.5) * 0.05;
      if (row == 0 || row == 59 || col == 0 || col == 79) c.at(col, row) = kLethalObstacle;
      else if (x < free_until_m) c.at(col, row) = kFreeSpace;
    }
  return c;
}

TEST(Frontiers, TheBorderToUnknownIsOneFrontierAndSpecksAreDropped) {
  Costmap known = corridor(2.0);
  known.at(10, 30) = kNoInformation;  // one unseen cell inside the seen part
  const std::vector<Frontier> f = find_frontiers(known, 0.25);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].centroid_m.x(), 1.975, 1e-9);
  EXPECT_NEAR(f[0].centroid_m.y(), 1.5, 0.01);
  EXPECT_NEAR(f[0].length_m, 58 * 0.05, 1e-9);
  // Without the length filter the speck is a frontier too (its 4 neighbours).
  EXPECT_EQ(find_frontiers(known, 0.0).size(), 2u);
}

// The unseen inside of a wall (its two faces mapped, nothing between) is
// unknown for ever: with the width filter it is no frontier, while a gap of
// unknown as wide as a doorway still is.
TEST(Frontiers, TheInsideOfAWallIsNoFrontierButAnUnseenDoorwayIs) {
  Costmap known = corridor(4.0);
  // A wall across at x = 2: faces at columns 39 and 43, three unseen cells between.
  for (int row = 1; row < 59; ++row) {
    known.at(39, row) = known.at(43, row) = kLethalObstacle;
    for (int col = 40; col <= 42; ++col) known.at(col, row) = kNoInformation;
  }
  // Where the faces were seen at a glancing angle, free cells touch the inside.
  known.at(39, 20) = known.at(39, 21) = known.at(39, 22) = known.at(39, 23) = known.at(39, 24) = known.at(39, 25) = kFreeSpace;
  EXPECT_FALSE(find_frontiers(known, 0.25, 0.0).empty()) << "without the filter the sliver is a frontier";
  EXPECT_TRUE(find_frontiers(known, 0.25, 0.4).empty());
  // An unseen doorway, 0.8 m of unknown across the wall and beyond it.
  for (int row = 30; row < 46; ++row)
    for (int col = 39; col < 60; ++col) known.at(col, row) = kNoInformation;
  const std::vector<Frontier> f = find_frontiers(known, 0.25, 0.4);
  const bool west_of_the_door = std::any_of(f.begin(), f.end(), [](const Frontier& x) {
    return x.centroid_m.x() < 1.95 && std::abs(x.centroid_m.y() - 1.9) < 0.15;
  });
  EXPECT_TRUE(west_of_the_door);
  // Unknown only two cells wide along the grid's edge is wide: beyond the
  // edge nothing was seen.
  Costmap edge = corridor(4.0);
  for (int row = 1; row < 59; ++row) edge.at(0, row) = edge.at(1, row) = kNoInformation;
  EXPECT_EQ(find_frontiers(edge, 0.25, 0.4).size(), 1u);
}

TEST(Frontiers, PathDistancesStopAtWallsAndLeaveAnInscribedStart) {
  Costmap m = corridor(4.0);
  for (int row = 0; row < 60; ++row) m.at(40, row) = kLethalObstacle;  // a wall across at x = 2
  for (int row = 0; row < 60; ++row) m.at(39, row) = m.at(41, row) = costmap::kInscribedObstacle;
  const std::vector<float> d = path_distances(m, {0.525, 1.525}, false);
  EXPECT_NEAR(d[m.frame().index(30, 30)], 20 * 0.05, 1e-4);  // 20 cells straight
  EXPECT_TRUE(std::isinf(d[m.frame().index(50, 30)]));      // behind the wall
  // From inside the inscribed band beside the wall, the robot gets out.
  const std::vector<float> e = path_distances(m, {39 * 0.05 + 0.025, 1.525}, false);
  EXPECT_NEAR(e[m.frame().index(30, 30)], 9 * 0.05, 1e-4);
  EXPECT_TRUE(std::isinf(e[m.frame().index(50, 30)]));
}

struct ExplorerRun {
  Explorer explorer;
  ExplorerInput in;
  explicit ExplorerRun(const ExplorationOptions& o = {}) : explorer(o) {}
  ExplorerStep step(double now, DriveOutcome drive = DriveOutcome::kActive, std::string why = "") {
    in.now = now;
    in.drive = drive;
    in.drive_message = std::move(why);
    return explorer.step(in);
  }
};

TEST(Explorer, DrivesToTheFrontierThenStopsWhenNoneIsLeft) {
  Costmap known = corridor(2.0);
  ExplorerRun run;
  run.in.robot_m = {0.5, 1.5};
  run.in.known = run.in.inflated = &known;
  run.in.map_stamp = 0.0;
  const ExplorerStep first = run.step(0.0, DriveOutcome::kNone);
  ASSERT_TRUE(first.go_to);
  // The nearest frontier point, or up to approach_m before it ...
  EXPECT_GT(first.go_to->x_m, 1.6);
  EXPECT_LT(first.go_to->x_m, 2.0);
  EXPECT_NEAR(first.go_to->y_m, 1.5, 0.06);
  EXPECT_NEAR(std::cos(first.go_to->yaw_rad), 1.0, 0.3);  // ... facing the unknown
  // The robot drove there and mapped the rest.
  Costmap all = corridor(4.1);
  run.in.known = run.in.inflated = &all;
  run.in.robot_m = {1.9, 1.5};
  EXPECT_FALSE(run.step(5.0, DriveOutcome::kSucceeded).stop);  // the map predates the arrival
  run.in.map_stamp = 6.0;
  const ExplorerStep last = run.step(6.5, DriveOutcome::kSucceeded);
  EXPECT_TRUE(last.stop);
  EXPECT_EQ(run.explorer.status(), ExplorationStatus::kComplete);
  EXPECT_EQ(run.explorer.stop_reason(), "no frontier left");
}

// Two frontiers: the open ends of a corridor, the robot in its middle.
Costmap two_ended() {
  Costmap c = corridor(4.0);
  for (int row = 1; row < 59; ++row) c.at(0, row) = c.at(1, row) = c.at(78, row) = c.at(79, row) = kNoInformation;
  return c;
}

TEST(Explorer, AFailedGoalIsBlacklistedWithItsReasonAndTheOtherFrontierTaken) {
  Costmap known = two_ended();
  ExplorationOptions o;
  o.blacklist_radius_m = 2.0;  // the whole 2.9 m end (by default only the part near the goal)
  ExplorerRun run(o);
  run.in.robot_m = {1.5, 1.5};  // nearer the west end
  run.in.known = run.in.inflated = &known;
  run.in.map_stamp = 0.0;
  const ExplorerStep a = run.step(0.0, DriveOutcome::kNone);
  ASSERT_TRUE(a.go_to);
  EXPECT_LT(a.go_to->x_m, 1.0);
  // Once: chosen again (the map may have moved under the goal).
  const ExplorerStep again = run.step(2.0, DriveOutcome::kFailed, "no_path: blocked");
  ASSERT_TRUE(again.go_to);
  EXPECT_LT(again.go_to->x_m, 1.0);
  EXPECT_TRUE(run.explorer.blacklist().empty());
  // Twice at the same place: blacklisted with its reason, the other end taken.
  const ExplorerStep b = run.step(3.0, DriveOutcome::kFailed, "no_path: blocked");
  ASSERT_TRUE(b.go_to);
  EXPECT_GT(b.go_to->x_m, 3.0);
  ASSERT_EQ(run.explorer.blacklist().size(), 1u);
  EXPECT_EQ(run.explorer.blacklist()[0].reason, "navigation failed twice: no_path: blocked");
  // The east end fails too, twice: nothing is left that can be reached,
  // and the stop lists both with their reasons.
  ASSERT_TRUE(run.step(5.0, DriveOutcome::kFailed, "no_path: a person").go_to);
  run.step(6.0, DriveOutcome::kFailed, "no_path: a person");
  run.in.map_stamp = 7.0;
  const ExplorerStep c = run.step(7.5, DriveOutcome::kNone);
  EXPECT_TRUE(c.stop);
  EXPECT_EQ(run.explorer.status(), ExplorationStatus::kUnreachable);
  ASSERT_EQ(run.explorer.left_unexplored().size(), 2u);
  EXPECT_EQ(run.explorer.left_unexplored()[0].reason.rfind("navigation failed", 0), 0u);
}

TEST(Explorer, KeepsItsFrontierWhileAnotherIsOnlySlightlyBetter) {
  Costmap known = two_ended();
  ExplorationOptions o;
  o.retarget_period_s = 1.0;
  ExplorerRun run(o);
  run.in.robot_m = {1.9, 1.5};  // almost in the middle, nearer the west end
  run.in.known = run.in.inflated = &known;
  const ExplorerStep a = run.step(0.0, DriveOutcome::kNone);
  ASSERT_TRUE(a.go_to);
  ASSERT_LT(a.go_to->x_m, 1.0);
  // It drifted east of the middle: the east end is now 0.6 m nearer, within
  // the switch margin, so no new goal (no oscillation).
  run.in.robot_m = {2.2, 1.5};
  EXPECT_FALSE(run.step(2.0).go_to);
  // Far east: the other frontier wins.
  run.in.robot_m = {3.5, 1.5};
  const ExplorerStep c = run.step(4.0);
  ASSERT_TRUE(c.go_to);
  EXPECT_GT(c.go_to->x_m, 3.0);
}

TEST(Explorer, AFrontierBehindAWallIsListedAsUnreachable) {
  Costmap known = corridor(2.0);
  for (int row = 0; row < 60; ++row) known.at(20, row) = kLethalObstacle;  // the robot is walled in at x < 1
  ExplorerRun run;
  run.in.robot_m = {0.5, 1.5};
  run.in.known = run.in.inflated = &known;
  const ExplorerStep s = run.step(0.0, DriveOutcome::kNone);
  EXPECT_TRUE(s.stop);
  EXPECT_EQ(run.explorer.status(), ExplorationStatus::kUnreachable);
  ASSERT_EQ(run.explorer.left_unexplored().size(), 1u);
  EXPECT_EQ(run.explorer.left_unexplored()[0].reason, "no path to it on the robot's map");
}

TEST(Explorer, AGoalNeverReachedIsGivenUpAndTheBudgetEndsIt) {
  Costmap known = two_ended();
  ExplorationOptions o;
  o.goal_timeout_s = 10.0;
  o.time_budget_s = 30.0;
  ExplorerRun run(o);
  run.in.robot_m = {1.5, 1.5};
  run.in.known = run.in.inflated = &known;
  ASSERT_TRUE(run.step(0.0, DriveOutcome::kNone).go_to);
  const ExplorerStep late = run.step(11.0);
  ASSERT_TRUE(late.go_to);  // the other end
  ASSERT_EQ(run.explorer.blacklist().size(), 1u);
  EXPECT_EQ(run.explorer.blacklist()[0].reason, "not reached within 10 s");
  EXPECT_TRUE(run.step(30.0).stop);
  EXPECT_EQ(run.explorer.status(), ExplorationStatus::kTimeBudget);
}

}  // namespace
}  // namespace aimbot::stack::exploration

namespace aimbot::stack::exploration {
namespace {

// The map grew a wall where the robot was to stand: a new goal at once,
// not a failed drive and a blacklisted frontier.
TEST(Explorer, ReaimsWhenItsStandingPointBecomesBlocked) {
  Costmap known = corridor(2.0);
  ExplorationOptions o;
  o.retarget_period_s = 1.0;
  ExplorerRun run(o);
  run.in.robot_m = {0.5, 1.5};
  run.in.known = run.in.inflated = &known;
  const ExplorerStep a = run.step(0.0, DriveOutcome::kNone);
  ASSERT_TRUE(a.go_to);
  EXPECT_FALSE(run.step(1.5).go_to);  // nothing changed: no new goal
  const Eigen::Vector2i at = known.frame().cell_of({a.go_to->x_m, a.go_to->y_m});
  known.at(at.x(), at.y()) = costmap::kInscribedObstacle;
  const ExplorerStep b = run.step(3.0);
  ASSERT_TRUE(b.go_to);
  EXPECT_GT(std::hypot(b.go_to->x_m - a.go_to->x_m, b.go_to->y_m - a.go_to->y_m), 0.01);
  EXPECT_TRUE(run.explorer.blacklist().empty());
}

}  // namespace
}  // namespace aimbot::stack::exploration
