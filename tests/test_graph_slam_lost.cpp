// GraphSlam lost and found (issue 14, kidnapping): a robot carried away is
// found lost within a few scans, its doubtful scans are withdrawn, and it is
// placed again where it really is when that place is on its map; carried
// into a room it never saw, it stays lost and places no scan there.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aimbot/stack/graph_slam.hpp"
#include "segment_world.hpp"

namespace {

using aimbot::hal::LaserScan;
using aimbot::hal::Pose2;
using aimbot::stack::GraphSlam;
using aimbot::test::scan_at;
using aimbot::test::Segment;

// Room A (0..8 x 0..6) with a few boxes, so that no two places look alike;
// room B (10..14 x 0..4), closed, never seen from A.
std::vector<Segment> world() {
  std::vector<Segment> w;
  auto box = [&](double x0, double y0, double x1, double y1) { aimbot::test::add_box(w, x0, y0, x1, y1); };
  box(0, 0, 8, 6);
  box(2.5, 2.2, 3.1, 2.6);
  box(5.6, 3.8, 6.6, 4.3);
  box(7.2, 0.3, 7.8, 1.5);
  box(0.3, 4.9, 1.6, 5.7);
  box(10, 0, 14, 4);
  box(11.2, 1.0, 11.8, 2.9);
  return w;
}

// Feeds the robot's motion; odometry sees only the motion it drives, never
// a kidnapping.
struct Drive {
  std::vector<Segment> w = world();
  GraphSlam slam{[] {
    aimbot::stack::GraphSlamOptions o;
    o.lost_after_failed_matches = 3;
    return o;
  }()};
  Pose2 truth, odom;
  double stamp = 0.0;
  Pose2 first_truth;
  bool started = false;
  void step(const Pose2& increment) {
    truth = aimbot::stack::compose(truth, increment);
    odom = aimbot::stack::compose(odom, increment);
    tick();
  }
  void tick() {
    if (!started) {
      first_truth = truth;
      started = true;
    }
    slam.add_scan(scan_at(w, truth, stamp), Pose2{}, odom);
    stamp += 0.04;
  }
  void go_to(double x, double y) {
    const double heading = std::atan2(y - truth.y_m, x - truth.x_m);
    turn_to(heading);
    const double dist = std::hypot(x - truth.x_m, y - truth.y_m);
    const int n = static_cast<int>(std::ceil(dist / 0.012));
    for (int i = 0; i < n; ++i) step({dist / n, 0.0, 0.0});
  }
  void turn_to(double yaw) {
    const double d = aimbot::stack::wrap_angle(yaw - truth.yaw_rad);
    const int n = static_cast<int>(std::ceil(std::abs(d) / 0.03));
    for (int i = 0; i < n; ++i) step({0.0, 0.0, d / n});
  }
  void stand(int scans) {
    for (int i = 0; i < scans; ++i) tick();
  }
  void spin(int scans) {
    for (int i = 0; i < scans; ++i) step({0.0, 0.0, 0.02});
  }
  // The robot's estimate against the truth, both in the map frame.
  double error_m() const {
    const Pose2 t = aimbot::stack::between(first_truth, truth);
    const Pose2 e = slam.current_pose();
    return std::hypot(t.x_m - e.x_m, t.y_m - e.y_m);
  }
  void tour_room_a() {
    truth = {1.0, 1.0, 0.0};
    tick();
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{6.9, 1.0}, {6.9, 5.0}, {2.0, 5.0}, {1.2, 3.0}, {4.0, 3.2}})
      go_to(x, y);
  }
};

TEST(GraphSlamLost, AKidnappedRobotIsLostThenFoundWhereItIs) {
  Drive d;
  d.tour_room_a();
  ASSERT_FALSE(d.slam.lost());
  ASSERT_LT(d.error_m(), 0.05);
  const std::size_t placed_before = d.slam.trajectory().size();
  // Carried from (4, 3.2) to (6.0, 2.0) while it stands: odometry sees nothing.
  d.truth = {6.0, 2.0, 2.0};
  int scans_to_lost = 0;
  while (!d.slam.lost() && scans_to_lost < 100) {
    d.tick();
    ++scans_to_lost;
  }
  ASSERT_TRUE(d.slam.lost());
  EXPECT_LE(scans_to_lost, 20);  // three checks 0.2 s apart
  // No scan after the jump is in the trajectory (those since the last check
  // that fitted, just before it, are withdrawn too).
  EXPECT_LE(d.slam.trajectory().size(), placed_before);
  EXPECT_GE(d.slam.trajectory().size() + 10, placed_before);
  // Turning in place (as the navigator's recovery does), it finds its place.
  int spins = 0;
  while (d.slam.lost() && spins < 300) {
    d.spin(1);
    ++spins;
  }
  ASSERT_FALSE(d.slam.lost()) << "not relocalized";
  EXPECT_EQ(d.slam.stats().relocalizations, 1u);
  EXPECT_LT(d.error_m(), 0.05);
  // And it maps on from there: a drive back across the room stays right.
  d.go_to(2.0, 1.5);
  EXPECT_FALSE(d.slam.lost());
  EXPECT_LT(d.error_m(), 0.05);
  d.slam.finish();
  EXPECT_EQ(d.slam.stats().lost_events, 1u);
}

TEST(GraphSlamLost, CarriedIntoARoomItNeverSawItStaysLost) {
  Drive d;
  d.tour_room_a();
  d.truth = {12.8, 2.0, 0.5};
  for (int i = 0; i < 40; ++i) d.tick();
  ASSERT_TRUE(d.slam.lost());
  const std::size_t placed = d.slam.trajectory().size();
  d.spin(300);
  EXPECT_TRUE(d.slam.lost());
  EXPECT_EQ(d.slam.stats().relocalizations, 0u);
  EXPECT_EQ(d.slam.trajectory().size(), placed);
}

TEST(GraphSlamLost, ARobotThatIsNotCarriedIsNeverLost) {
  Drive d;
  d.tour_room_a();
  d.stand(50);
  d.spin(100);
  EXPECT_EQ(d.slam.stats().lost_events, 0u);
  EXPECT_LT(d.error_m(), 0.05);
}

}  // namespace
