// Branch-and-bound correlative search: the maximum it finds is the exhaustive
// search's over the same lattice (exactly, on the same quantized field), at a
// fraction of the candidates; a pose metres from the prediction is recovered;
// a scan that fits nowhere is reported as not found; a field too large to
// precompute is left empty.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/stack/branch_and_bound.hpp"
#include "aimbot/stack/correlative_matcher.hpp"
#include "aimbot/stack/pose_graph.hpp"
#include "segment_world.hpp"

namespace aimbot::stack {
namespace {

using test::Segment;

// A 12 x 8 m room with two boxes, seen from `sensor` every 0.5 degrees
// (first hit within 12 m), in the sensor frame.
std::vector<Eigen::Vector2d> scan_of(const hal::Pose2& sensor) {
  const std::vector<Segment> segs = {{{-6, -4}, {6, -4}},    {{6, -4}, {6, 4}},      {{6, 4}, {-6, 4}},
                                     {{-6, 4}, {-6, -4}},    {{1, 0.5}, {2.6, 0.5}}, {{2.6, 0.5}, {2.6, 1.2}},
                                     {{2.6, 1.2}, {1, 1.2}}, {{1, 1.2}, {1, 0.5}},   {{-4, -2}, {-3, -1}}};
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d o(sensor.x_m, sensor.y_m);
  const double c = std::cos(sensor.yaw_rad), s = std::sin(sensor.yaw_rad);
  for (int i = 0; i < 720; ++i) {
    const double a = sensor.yaw_rad + i * M_PI / 360.0;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    const double best = test::first_hit(segs, o, d);
    if (best < 12.0) {
      const Eigen::Vector2d w = best * d;
      pts.emplace_back(c * w.x() + s * w.y(), -s * w.x() + c * w.y());
    }
  }
  return pts;
}

SubmapField field_of_room() {
  ProbabilityGrid g(0.05);
  std::vector<Eigen::Vector2d> world;
  for (const hal::Pose2 from : {hal::Pose2{0, 0, 0}, hal::Pose2{-3, 2, 0}, hal::Pose2{3, -2, 0}}) {
    world.clear();
    for (const auto& p : scan_of(from)) world.emplace_back(p.x() + from.x_m, p.y() + from.y_m);
    g.insert(Eigen::Vector2d(from.x_m, from.y_m), world);
  }
  return SubmapField(g, 0.05);
}

TEST(BranchAndBound, FindsTheExhaustiveMaximumOfItsLattice) {
  const SubmapField fine = field_of_room();
  const PrecomputedField pre(fine, 7);
  const auto pts = scan_of({0.7, -0.4, 0.15});
  // Off the cell boundaries the room's walls lie on (the search floors a
  // shifted value, which rounds points within 1e-7 cells of a boundary).
  const hal::Pose2 centre{0.2013, 0.1037, 0.0};
  const SearchWindow window{1.0, 0.2, 0.01};
  const BranchAndBoundResult r = branch_and_bound(pre, pts, centre, window, 0.3);
  ASSERT_TRUE(r.found);
  // Exhaustive: every rotation and cell offset, scored on level 0 the way
  // the search bins points (floor of the rotated point, plus whole cells).
  const int n = 20, steps = 20;
  long long best = -1;
  std::size_t candidates = 0;
  for (int a = -steps; a <= steps; ++a) {
    const double th = centre.yaw_rad + a * window.angular_step_rad, c = std::cos(th), s = std::sin(th);
    std::vector<Eigen::Vector2i> cells;
    for (const auto& p : pts)
      cells.emplace_back(static_cast<int>(std::floor((c * p.x() - s * p.y() + centre.x_m) * 20.0)),
                         static_cast<int>(std::floor((s * p.x() + c * p.y() + centre.y_m) * 20.0)));
    for (int ky = -n; ky <= n; ++ky)
      for (int kx = -n; kx <= n; ++kx, ++candidates) {
        long long sum = 0;
        for (const auto& q : cells) sum += pre.at(0, q.x() + kx, q.y() + ky);
        best = std::max(best, sum);
      }
  }
  EXPECT_NEAR(r.score, static_cast<double>(best) / (255.0 * static_cast<double>(pts.size())), 1e-12);
  EXPECT_NEAR(r.pose.x_m, 0.7, 0.051);
  EXPECT_NEAR(r.pose.y_m, -0.4, 0.051);
  EXPECT_NEAR(r.pose.yaw_rad, 0.15, 0.011);
  EXPECT_LT(r.scored, candidates / 20) << "the bound prunes";
}

TEST(BranchAndBound, RecoversAPoseMetresFromThePrediction) {
  const SubmapField fine = field_of_room();
  const PrecomputedField pre(fine, 7);
  for (const hal::Pose2 truth : {hal::Pose2{2.5, 1.5, 0.3}, hal::Pose2{-2.0, -1.0, -0.25}}) {
    const auto pts = scan_of(truth);
    const hal::Pose2 prediction{truth.x_m - 3.1, truth.y_m + 1.7, truth.yaw_rad + 0.2};
    const MatchResult m = match_scan_global(fine, pre, pts, prediction, {4.0, 0.4, 0.0}, 0.5);
    ASSERT_TRUE(m.ok);
    EXPECT_NEAR(m.pose.x_m, truth.x_m, 0.01);
    EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);
    EXPECT_NEAR(wrap_angle(m.pose.yaw_rad - truth.yaw_rad), 0.0, 0.003);
    EXPECT_GT(m.score, 0.6);
  }
}

TEST(BranchAndBound, AScanThatFitsNowhereIsNotFound) {
  const SubmapField fine = field_of_room();
  const PrecomputedField pre(fine, 7);
  std::vector<Eigen::Vector2d> circle;  // a round room of 2 m radius: not this one
  for (int i = 0; i < 360; ++i) circle.emplace_back(2.0 * std::cos(i * M_PI / 180), 2.0 * std::sin(i * M_PI / 180));
  EXPECT_FALSE(branch_and_bound(pre, circle, {0, 0, 0}, {3.0, 0.3, 0.01}, 0.6).found);
  EXPECT_FALSE(match_scan_global(fine, pre, circle, {0, 0, 0}, {3.0, 0.3, 0.0}, 0.6).ok);
  // No points, an empty field, no rotation step: nothing, and no crash.
  EXPECT_FALSE(branch_and_bound(pre, {}, {0, 0, 0}, {1.0, 0.1, 0.01}, 0.1).found);
  const PrecomputedField empty(SubmapField(ProbabilityGrid(0.05), 0.05), 7);
  EXPECT_FALSE(branch_and_bound(empty, circle, {0, 0, 0}, {1.0, 0.1, 0.01}, 0.1).found);
  EXPECT_FALSE(branch_and_bound(pre, circle, {0, 0, 0}, {1.0, 0.1, 0.0}, 0.1).found);
}

TEST(BranchAndBound, AFieldTooLargeToPrecomputeIsLeftEmpty) {
  // One wall 4 m off and one return 400 m away: a submap 400 m across, as a
  // pose gone wild makes. Its levels would take 8 x 33 MB; none is built.
  ProbabilityGrid g(0.05);
  std::vector<Eigen::Vector2d> hits;
  for (int i = -20; i <= 20; ++i) hits.emplace_back(4.0, 0.1 * i);
  hits.emplace_back(300.0, 270.0);
  g.insert(Eigen::Vector2d::Zero(), hits);
  const SubmapField fine(g, 0.05);
  ASSERT_GT(static_cast<long long>(fine.width()) * fine.height(), PrecomputedField::kMaxCells);
  const PrecomputedField pre(fine, 8);
  EXPECT_EQ(pre.levels(), 0);
  EXPECT_EQ(pre.memory_bytes(), 0u);
  EXPECT_FALSE(branch_and_bound(pre, hits, {0, 0, 0}, {1.0, 0.1, 0.01}, 0.1).found);
}

}  // namespace
}  // namespace aimbot::stack
