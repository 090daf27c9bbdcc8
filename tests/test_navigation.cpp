// The controller, the recoveries and the navigator on drawn costmaps with a
// kinematic base: paths followed within the limits, a stop before an
// obstacle, typed failures that end (never an endless loop), a stopped base
// whenever it is not safe to move.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "aimbot/stack/costmap/layers.hpp"
#include "aimbot/stack/navigation/navigator.hpp"

namespace aimbot::stack::navigation {
namespace {

using costmap::Costmap;
using costmap::GridFrame;

// A 10 x 8 m room at 5 cm with walls on its border, plus optional boxes.
struct Map {
  Costmap raw, inflated;
};

Map room(const std::vector<Eigen::Vector4d>& boxes = {}) {
  GridFrame f;
  f.width = 200;
  f.height = 160;
  f.resolution_m = 0.05;
  Map m;
  m.raw = Costmap(f, costmap::kFreeSpace);
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const Eigen::Vector2d p = f.center_of(c, r);
      bool wall = c == 0 || r == 0 || c == f.width - 1 || r == f.height - 1;
      for (const auto& b : boxes) wall |= p.x() >= b[0] && p.x() <= b[2] && p.y() >= b[1] && p.y() <= b[3];
      if (wall) m.raw.at(c, r) = costmap::kLethalObstacle;
    }
  costmap::Inflator inflator({0.30, 0.80, 4.0});
  inflator.inflate(m.raw, m.inflated);
  return m;
}

// A base that executes twists with the controller's own limits.
struct Base {
  hal::Pose2 pose;
  hal::Twist2 twist;
  void step(const hal::Twist2& cmd, double dt) {
    auto approach = [](double v, double t, double d) { return v + std::clamp(t - v, -d, d); };
    twist.linear_mps = approach(twist.linear_mps, cmd.linear_mps, 1.0 * dt);
    twist.angular_radps = approach(twist.angular_radps, cmd.angular_radps, 3.0 * dt);
    pose.x_m += twist.linear_mps * dt * std::cos(pose.yaw_rad);
    pose.y_m += twist.linear_mps * dt * std::sin(pose.yaw_rad);
    pose.yaw_rad = std::remainder(pose.yaw_rad + twist.angular_radps * dt, 2 * M_PI);
  }
};

struct DriveResult {
  NavStatus status = NavStatus::kActive;
  NavFailure failure = NavFailure::kNone;
  double max_cost = 0, max_v = 0, max_w = 0, time_s = 0;
  hal::Pose2 end;
};

// Drives the navigator until it ends or time runs out. sensors/localized
// may switch off at a given time.
DriveResult drive(Navigator& nav, const Map& global, const Map& local, hal::Pose2 start, const NavGoal& goal, double limit_s = 120.0,
          double silent_from_s = 1e9, double lost_from_s = 1e9, const Map* global_after = nullptr, double switch_at_s = 1e9) {
  Base base{start, {}};
  nav.start(goal, 0.0);
  DriveResult run;
  const double dt = 0.05;
  for (double t = 0.0; t < limit_s && nav.status() == NavStatus::kActive; t += dt) {
    NavInput in;
    in.now = t;
    in.T_map_base = in.T_odom_base = base.pose;
    in.current = base.twist;
    in.sensors_fresh = t < silent_from_s;
    in.localized = t < lost_from_s;
    const Map& g = global_after && t >= switch_at_s ? *global_after : global;
    in.global_inflated = &g.inflated;
    in.global_static = &g.raw;
    in.local_inflated = &local.inflated;
    const hal::Twist2 cmd = nav.step(in);
    if (nav.wants_costmaps_cleared()) nav.costmaps_cleared();
    if (t >= silent_from_s + 0.1 || t >= lost_from_s + 0.1) {
      EXPECT_EQ(cmd.linear_mps, 0.0) << "moved blind at " << t;
    }
    base.step(cmd, dt);
    const std::uint8_t c = local.inflated.cost_at(Eigen::Vector2d(base.pose.x_m, base.pose.y_m));
    run.max_cost = std::max(run.max_cost, static_cast<double>(c));
    run.max_v = std::max(run.max_v, std::abs(base.twist.linear_mps));
    run.max_w = std::max(run.max_w, std::abs(base.twist.angular_radps));
    run.time_s = t;
  }
  run.status = nav.status();
  run.failure = nav.failure();
  run.end = base.pose;
  return run;
}

NavigatorOptions options() {
  NavigatorOptions o;
  o.planner.kind = global_planner::PlannerKind::kGridAStar;  // the planner module tests OMPL itself
  return o;
}

TEST(Navigator, ReachesAGoalAroundAnObstacleWithinTheLimits) {
  const Map m = room({{4.0, 0.0, 4.5, 5.5}});  // a wall from the south, leaving a gap in the north
  Navigator nav(options());
  const DriveResult r = drive(nav, m, m, {1.0, 1.0, 0.0}, {{8.0, 1.0, M_PI / 2}, true});
  ASSERT_EQ(r.status, NavStatus::kSucceeded) << to_string(r.failure) << " " << nav.message();
  EXPECT_LT(std::hypot(r.end.x_m - 8.0, r.end.y_m - 1.0), 0.05);
  EXPECT_LT(std::abs(std::remainder(r.end.yaw_rad - M_PI / 2, 2 * M_PI)), 0.05);
  EXPECT_LT(r.max_cost, costmap::kInscribedObstacle) << "the base's centre entered the inscribed band";
  EXPECT_LE(r.max_v, options().controller.max_linear_mps + 1e-9);
  EXPECT_LE(r.max_w, options().controller.max_angular_radps + 1e-9);
  EXPECT_EQ(nav.recoveries(), 0);
}

// A base stopped a few centimetres short, facing away, beside an obstacle:
// the final approach must still get there (once it deadlocked: every arc
// overshot the goal and scored as turning back).
TEST(Navigator, FinishesTheLastCentimetresBesideAnObstacle) {
  const Map m = room({{5.3, 4.4, 6.5, 5.0}});
  for (const hal::Pose2& start : {hal::Pose2{5.03, 4.0, M_PI / 2}, hal::Pose2{4.97, 3.97, -2.5}, hal::Pose2{5.0, 3.95, 0.3}}) {
    Navigator nav(options());
    const DriveResult r = drive(nav, m, m, start, {{5.0, 4.0, 0.0}, true}, 60.0);
    ASSERT_EQ(r.status, NavStatus::kSucceeded) << to_string(r.failure) << " " << nav.message();
    EXPECT_LT(std::hypot(r.end.x_m - 5.0, r.end.y_m - 4.0), 0.025);
    EXPECT_LT(r.time_s, 15.0);
  }
}

// 0.9 m doors leave the 0.6 m base 15 cm a side: approached from anywhere
// near the wall, it gets through (with either planner) without recoveries.
TEST(Navigator, PassesA90CentimetreDoorFromAwkwardStarts) {
  // A wall at y in [4.0, 4.1] with a door x in [4.55, 5.45].
  const Map m = room({{0.0, 4.0, 4.55, 4.1}, {5.45, 4.0, 10.0, 4.1}});
  for (const auto kind : {global_planner::PlannerKind::kGridAStar, global_planner::PlannerKind::kOmpl})
    for (const hal::Pose2& start : {hal::Pose2{4.0, 3.5, 0.3}, hal::Pose2{6.2, 3.55, 2.8}, hal::Pose2{4.6, 3.45, 1.2}, hal::Pose2{2.0, 2.0, 0.0}}) {
      NavigatorOptions o = options();
      o.planner.kind = kind;
      Navigator nav(o);
      const DriveResult r = drive(nav, m, m, start, {{5.0, 6.0, M_PI / 2}, true}, 90.0);
      EXPECT_EQ(r.status, NavStatus::kSucceeded) << global_planner::to_string(kind) << " from (" << start.x_m << ", " << start.y_m
                                                 << "): " << to_string(r.failure) << " " << nav.message();
      EXPECT_EQ(nav.recoveries(), 0) << global_planner::to_string(kind) << " from (" << start.x_m << ", " << start.y_m << ")";
      EXPECT_LT(r.max_cost, costmap::kInscribedObstacle);
    }
}

TEST(Navigator, AGoalOffTheMapOrInAWallFailsTyped) {
  const Map m = room();
  Navigator nav(options());
  EXPECT_EQ(drive(nav, m, m, {1.0, 1.0, 0.0}, {{50.0, 1.0, 0.0}, true}).failure, NavFailure::kGoalOffMap);
  const DriveResult wall = drive(nav, m, m, {1.0, 1.0, 0.0}, {{9.98, 4.0, 0.0}, true});
  EXPECT_EQ(wall.status, NavStatus::kFailed);
  EXPECT_EQ(wall.failure, NavFailure::kGoalOccupied);
  EXPECT_LT(wall.time_s, 30.0) << "a goal in a wall must not be retried for long";
}

// A person stood on the goal (a sensor mark, not the map): the base drives up
// to it, waits, and finishes once it is free, without a recovery.
TEST(Navigator, WaitsBesideAGoalAPersonStandsOnThenFinishes) {
  const Map free_room = room();
  Map person = room({{7.8, 3.8, 8.2, 4.2}});
  person.raw = free_room.raw;  // the map has no person: only the sensors see one
  Navigator nav(options());
  const DriveResult r = drive(nav, person, free_room, {1.0, 4.0, 0.0}, {{8.0, 4.0, 0.0}, true}, 120.0, 1e9, 1e9, &free_room, 25.0);
  ASSERT_EQ(r.status, NavStatus::kSucceeded) << to_string(r.failure) << " " << nav.message();
  EXPECT_GT(r.time_s, 25.0);
  EXPECT_EQ(nav.recoveries(), 0);
  // It never left: the same goal fails, typed, when the person stays.
  Navigator stays(options());
  EXPECT_EQ(drive(stays, person, free_room, {1.0, 4.0, 0.0}, {{8.0, 4.0, 0.0}, true}).failure, NavFailure::kGoalOccupied);
}

TEST(Navigator, AMapWithNoFreeSpaceFailsTypedAndNeverMoves) {
  const Map full = room({{0.0, 0.0, 10.0, 8.0}});
  Navigator nav(options());
  const DriveResult r = drive(nav, full, full, {5.0, 4.0, 0.0}, {{8.0, 4.0, 0.0}, true});
  EXPECT_EQ(r.status, NavStatus::kFailed);
  EXPECT_TRUE(r.failure == NavFailure::kStartOccupied || r.failure == NavFailure::kGoalOccupied) << to_string(r.failure);
  EXPECT_LT(std::hypot(r.end.x_m - 5.0, r.end.y_m - 4.0), 0.01);
}

TEST(Navigator, AnUnreachableGoalEndsWithNoPathAfterABoundedChain) {
  const Map m = room({{4.0, 0.0, 4.5, 8.0}});  // a wall across the room
  Navigator nav(options());
  const DriveResult r = drive(nav, m, m, {1.0, 1.0, 0.0}, {{8.0, 1.0, 0.0}, true});
  EXPECT_EQ(r.failure, NavFailure::kNoPath);
  EXPECT_LE(nav.recoveries(), 3);
  EXPECT_LT(std::hypot(r.end.x_m - 1.0, r.end.y_m - 1.0), 0.05) << "it should not wander";
}

TEST(Navigator, StopsBeforeAnObstacleOnlyTheLocalCostmapSeesAndGivesUpBounded) {
  const Map global = room();
  const Map local = room({{4.0, 0.0, 4.5, 8.0}});  // a person-wall the global map does not have
  Navigator nav(options());
  const DriveResult r = drive(nav, global, local, {1.0, 4.0, 0.0}, {{8.0, 4.0, 0.0}, true}, 400.0);
  EXPECT_EQ(r.status, NavStatus::kFailed);
  EXPECT_EQ(r.failure, NavFailure::kBlocked);
  EXPECT_LT(r.max_cost, costmap::kInscribedObstacle);
  EXPECT_LT(r.end.x_m, 4.0 - 0.3);
  EXPECT_LE(nav.recoveries(), options().recovery.max_per_goal);
}

TEST(Navigator, SilentSensorsAndLostLocalizationStopTheBase) {
  const Map m = room();
  Navigator nav(options());
  const DriveResult silent = drive(nav, m, m, {1.0, 4.0, 0.0}, {{9.0, 4.0, 0.0}, true}, 60.0, 3.0);
  EXPECT_EQ(silent.failure, NavFailure::kSensorTimeout);
  const DriveResult lost = drive(nav, m, m, {1.0, 4.0, 0.0}, {{9.0, 4.0, 0.0}, true}, 120.0, 1e9, 3.0);
  EXPECT_EQ(lost.failure, NavFailure::kLocalizationLost);
}

TEST(Recovery, BackUpRefusesWhenTheCostmapBehindIsBlocked) {
  const Map m = room({{0.0, 0.0, 1.2, 8.0}});
  // 0.25 m back from x = 1.7 reaches x = 1.45, inside the wall's 0.3 m inscribed band.
  Recovery back(RecoveryKind::kBackUp, {}, {1.7, 4.0, 0.0}, 0.0);
  const Recovery::Step s = back.step({1.7, 4.0, 0.0}, 0.05, m.inflated);
  EXPECT_TRUE(s.done);
  EXPECT_FALSE(s.succeeded);
  Recovery free_back(RecoveryKind::kBackUp, {}, {5.0, 4.0, 0.0}, 0.0);
  EXPECT_LT(free_back.step({5.0, 4.0, 0.0}, 0.05, m.inflated).twist.linear_mps, 0.0);
  Recovery rotate(RecoveryKind::kRotate, {}, {5.0, 4.0, 0.0}, 0.0);
  Base base{{5.0, 4.0, 0.0}, {}};
  double t = 0;
  for (; t < 30.0; t += 0.05) {
    const Recovery::Step r = rotate.step(base.pose, t, m.inflated);
    if (r.done) {
      EXPECT_TRUE(r.succeeded);
      break;
    }
    base.step(r.twist, 0.05);
  }
  EXPECT_LT(t, 30.0);
}

}  // namespace
}  // namespace aimbot::stack::navigation
