// Correlative scan-to-grid matching: known poses recovered from perturbed
// predictions, the search agrees with a brute-force scan of the same score,
// and the degeneracy hold keeps a corridor's axis at the prediction.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/stack/correlative_matcher.hpp"
#include "aimbot/stack/pose_graph.hpp"

#include <Eigen/Eigenvalues>

namespace aimbot::stack {
namespace {

// Points on the walls of a 6 x 4 m room with a box in it, as seen from the
// origin (every 0.5 degrees, first hit).
std::vector<Eigen::Vector2d> room_points(const hal::Pose2& sensor, bool corridor_only = false) {
  struct Seg { Eigen::Vector2d a, b; };
  std::vector<Seg> segs = {{{-3, -2}, {3, -2}}, {{3, -2}, {3, 2}}, {{3, 2}, {-3, 2}}, {{-3, 2}, {-3, -2}},
                           {{1, 0.5}, {1.6, 0.5}}, {{1.6, 0.5}, {1.6, 1.2}}, {{1.6, 1.2}, {1, 1.2}}, {{1, 1.2}, {1, 0.5}}};
  if (corridor_only) segs = {{{-40, -1}, {40, -1}}, {{40, 1}, {-40, 1}}};
  std::vector<Eigen::Vector2d> pts;
  const Eigen::Vector2d o(sensor.x_m, sensor.y_m);
  for (int i = 0; i < 720; ++i) {
    const double a = sensor.yaw_rad + i * M_PI / 360.0;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 8.0;
    for (const Seg& s : segs) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d r = s.a - o;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double u = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    if (best < 8.0) {
      // In the sensor frame.
      const double c = std::cos(sensor.yaw_rad), s = std::sin(sensor.yaw_rad);
      const Eigen::Vector2d w = o + best * d - o;
      pts.emplace_back(c * w.x() + s * w.y(), -s * w.x() + c * w.y());
    }
  }
  return pts;
}

ProbabilityGrid grid_from(const std::vector<Eigen::Vector2d>& pts_world) {
  ProbabilityGrid g(0.05);
  g.insert(Eigen::Vector2d::Zero(), pts_world);
  return g;
}

TEST(CorrelativeMatcher, RecoversKnownPosesFromPerturbedPredictions) {
  const ProbabilityGrid grid = grid_from(room_points({0, 0, 0}));
  const SubmapField fine(grid, 0.05);
  const SubmapField coarse = fine.max_pooled(4);
  int cases = 0;
  for (const hal::Pose2 truth : {hal::Pose2{0.3, -0.2, 0.1}, hal::Pose2{-0.4, 0.25, -0.2}, hal::Pose2{0.1, 0.4, 0.35}}) {
    const auto pts = room_points(truth);
    for (const hal::Pose2 off : {hal::Pose2{0.15, -0.1, 0.08}, hal::Pose2{-0.2, 0.2, -0.15}, hal::Pose2{0, 0, 0}}) {
      const hal::Pose2 prediction{truth.x_m + off.x_m, truth.y_m + off.y_m, truth.yaw_rad + off.yaw_rad};
      const MatchResult m = match_scan_wide(fine, coarse, pts, prediction, {0.35, 0.5, 0.0}, 4);
      ASSERT_TRUE(m.ok);
      EXPECT_NEAR(m.pose.x_m, truth.x_m, 0.01) << cases;
      EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01) << cases;
      EXPECT_NEAR(wrap_angle(m.pose.yaw_rad - truth.yaw_rad), 0.0, 0.005) << cases;
      EXPECT_GT(m.score, 0.8);
      ++cases;
    }
  }
}

TEST(CorrelativeMatcher, WideSearchFindsTheBruteForceBestCell) {
  const ProbabilityGrid grid = grid_from(room_points({0, 0, 0}));
  const SubmapField fine(grid, 0.05);
  const hal::Pose2 truth{0.5, -0.3, 0.2};
  const auto pts = room_points(truth);
  // Brute force: the mean likelihood on a 5 cm / 0.5 degree lattice over the window.
  double best = -1;
  hal::Pose2 arg;
  for (double yaw = -0.3; yaw <= 0.7; yaw += M_PI / 360)
    for (double x = -0.5; x <= 1.5; x += 0.05)
      for (double y = -1.3; y <= 0.7; y += 0.05) {
        double s = 0;
        for (const auto& p : pts) {
          const double qx = std::cos(yaw) * p.x() - std::sin(yaw) * p.y() + x, qy = std::sin(yaw) * p.x() + std::cos(yaw) * p.y() + y;
          s += fine.at(static_cast<int>(std::floor(qx / 0.05)), static_cast<int>(std::floor(qy / 0.05)));
        }
        if (s > best) { best = s; arg = {x, y, yaw}; }
      }
  const MatchResult m = match_scan_wide(fine, fine.max_pooled(4), pts, {0.5 + 0.6, -0.3 - 0.5, 0.2 + 0.3}, {1.0, 0.5, 0.0}, 6);
  // Within one lattice step of the brute-force best, and refined to the truth.
  EXPECT_NEAR(m.pose.x_m, arg.x_m, 0.051);
  EXPECT_NEAR(m.pose.y_m, arg.y_m, 0.051);
  EXPECT_NEAR(wrap_angle(m.pose.yaw_rad - arg.yaw_rad), 0.0, M_PI / 360 + 0.003);
  EXPECT_NEAR(m.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);
  EXPECT_NEAR(wrap_angle(m.pose.yaw_rad - truth.yaw_rad), 0.0, 0.003);
}

TEST(CorrelativeMatcher, ACorridorsAxisStaysAtThePrediction) {
  const ProbabilityGrid grid = grid_from(room_points({0, 0, 0}, true));
  const SubmapField fine(grid, 0.05);
  const hal::Pose2 truth{0.8, 0.1, 0.05};
  const auto pts = room_points(truth, true);
  const hal::Pose2 prediction{0.5, 0.15, 0.0};  // 0.3 m behind along the axis
  const MatchResult m = match_scan_wide(fine, fine.max_pooled(4), pts, prediction, {0.35, 0.3, 0.0}, 4, 2.0, 2.0,
                                        Eigen::Vector3d(400, 400, 10));
  EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);                          // across: from the walls
  EXPECT_NEAR(wrap_angle(m.pose.yaw_rad - truth.yaw_rad), 0, 0.005);  // heading: from the walls
  EXPECT_NEAR(m.pose.x_m, prediction.x_m, 0.05);                      // along: the prediction, not a slide
  // The points give (almost) no information along the axis.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m.information.topLeftCorner<2, 2>());
  EXPECT_LT(eig.eigenvalues().minCoeff(), 1e-3 * eig.eigenvalues().maxCoeff());
}

TEST(CorrelativeMatcher, TooFewPointsIsReportedNotInvented) {
  const ProbabilityGrid grid = grid_from(room_points({0, 0, 0}));
  const SubmapField fine(grid, 0.05);
  const MatchResult m = match_scan_wide(fine, fine.max_pooled(4), {Eigen::Vector2d(1, 0)}, {0.2, 0.1, 0.0}, {0.3, 0.3, 0.0}, 4);
  EXPECT_FALSE(m.ok);
  EXPECT_DOUBLE_EQ(m.pose.x_m, 0.2);
}

}  // namespace
}  // namespace aimbot::stack
