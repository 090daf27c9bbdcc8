// GraphSlam's wide loop search (issue 15, a hospital's long loops): a robot
// whose odometry drifts metres around a ring of corridors closes the loop
// when it comes back, which the narrow search (+-1.5 m) cannot; wide matches
// that slide along a corridor never become closures.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aimbot/stack/graph_slam.hpp"
#include "segment_world.hpp"

namespace {

using aimbot::hal::Pose2;
using aimbot::stack::GraphSlam;
using aimbot::stack::GraphSlamOptions;
using aimbot::test::add_box;
using aimbot::test::Segment;

// A ring of 3 m corridors around a 34 x 18 m block (outer 40 x 24 m), with
// boxes against the walls at irregular places so that no two stretches look alike.
std::vector<Segment> ring() {
  std::vector<Segment> w;
  add_box(w, 0, 0, 40, 24);
  add_box(w, 3, 3, 37, 21);
  // Boxes of 1.2 x 0.8 m against the walls (long side along the corridor).
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {4.5, 0.0}, {9.0, 2.2}, {15.5, 0.0}, {23.0, 2.2}, {31.0, 0.0}, {33.0, 23.2}, {26.5, 21.0}, {18.0, 23.2}, {10.0, 21.0}})
    add_box(w, x, y, x + 1.2, y + 0.8);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {39.2, 6.0}, {37.0, 11.5}, {39.2, 17.0}, {0.0, 19.0}, {2.2, 13.0}, {0.0, 7.5}})
    add_box(w, x, y, x + 0.8, y + 1.2);
  return w;
}

// Drives the ring's centre line once round and on for `extra_m`; odometry
// turns every corner 4 % too far (a wheel-base error), so the estimate comes
// back metres and degrees off.
struct RingDrive {
  std::vector<Segment> w = ring();
  GraphSlam slam;
  Pose2 truth{1.5, 1.5, 0.0}, odom{1.5, 1.5, 0.0};
  double stamp = 0.0;
  explicit RingDrive(const GraphSlamOptions& o) : slam(o) {}
  void step(const Pose2& d, double turn_scale) {
    truth = aimbot::stack::compose(truth, d);
    odom = aimbot::stack::compose(odom, {d.x_m, d.y_m, d.yaw_rad * turn_scale});
    slam.add_scan(aimbot::test::scan_at(w, truth, stamp), Pose2{}, odom);
    stamp += 0.1;
  }
  void straight(double m) {
    for (int i = 0, n = static_cast<int>(m / 0.1); i < n; ++i) step({0.1, 0.0, 0.0}, 1.0);
  }
  void left_turn() {
    for (int i = 0; i < 15; ++i) step({0.0, 0.0, M_PI / 30.0}, 1.04);
  }
  void run(double extra_m) {
    slam.add_scan(aimbot::test::scan_at(w, truth, stamp), Pose2{}, odom);
    for (const double leg : {37.0, 21.0, 37.0, 21.0}) {
      straight(leg);
      left_turn();
    }
    straight(extra_m);
    slam.finish();
  }
  // The last pose's error (the map frame is the first pose's).
  double error_m() const {
    const Pose2 t = aimbot::stack::between(Pose2{1.5, 1.5, 0.0}, truth);
    const Eigen::Vector3d e = slam.trajectory().back().T.translation();
    return std::hypot(t.x_m - e.x(), t.y_m - e.y());
  }
};

GraphSlamOptions options(bool global) {
  GraphSlamOptions o;
  o.local_matching = false;  // odometry carries the pose between loop closures
  o.loop_min_node_gap = 90;  // only a place seen again closes a loop, not the corridor just driven
  o.refine_scan_graph = false;
  o.global_loop_closure = global;
  return o;
}

TEST(GraphSlamGlobal, ALoopMetresOffIsClosedWhereTheNarrowSearchCannot) {
  RingDrive narrow(options(false));
  narrow.run(20.0);
  // The premise: the drift is beyond the narrow window.
  ASSERT_GT(narrow.error_m(), 2.0);
  RingDrive wide(options(true));
  wide.run(20.0);
  EXPECT_GE(wide.slam.stats().global_closures, 1u) << wide.slam.stats().global_searches << " searches, " << wide.slam.stats().global_matches << " matches, " << wide.slam.stats().keyframes << " keyframes " << wide.slam.stats().submaps << " submaps";
  // What is left is the closing match's error along the corridor, where only
  // the boxes fix it, and the few metres driven on odometry since.
  EXPECT_LT(wide.error_m(), 0.5) << "narrow: " << narrow.error_m() << " m";
}

TEST(GraphSlamGlobal, MatchesThatSlideAlongACorridorAreNoClosure) {
  // Down the ring's last corridor but not back to the start: the start's
  // submaps saw this corridor from its far end, so wide matches slide along
  // it (each puts the robot at about the same place while it drives on).
  // Consecutive matches disagree by metres: none may become a closure.
  RingDrive d(options(true));
  d.slam.add_scan(aimbot::test::scan_at(d.w, d.truth, d.stamp), Pose2{}, d.odom);
  for (const double leg : {37.0, 21.0, 37.0}) {
    d.straight(leg);
    d.left_turn();
  }
  d.straight(10.0);
  d.slam.finish();
  EXPECT_GE(d.slam.stats().global_matches, 2u) << "the premise: wide matches were found";
  EXPECT_EQ(d.slam.stats().global_closures, 0u);
}

}  // namespace
