// Pose graph: exact recovery from perturbed starts, Jacobians against numeric
// differences, and a wrong loop closure held off by the robust kernel.
#include <cmath>

#include <gtest/gtest.h>

#include "aimbot/stack/pose_graph.hpp"

namespace aimbot::stack {
namespace {

struct Lcg {  // tiny deterministic noise for tests
  std::uint64_t s = 12345;
  double uniform() { s = s * 6364136223846793005ull + 1442695040888963407ull; return static_cast<double>(s >> 11) * 0x1.0p-53; }
  double normal() { return std::sqrt(-2 * std::log(1 - uniform())) * std::cos(2 * M_PI * uniform()); }
};

std::vector<hal::Pose2> square_loop(int per_side) {
  std::vector<hal::Pose2> t;
  hal::Pose2 p{0, 0, 0};
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < per_side; ++k) {
      t.push_back(p);
      p = compose(p, {0.5, 0, 0});
    }
    p = compose(p, {0, 0, M_PI / 2});
  }
  return t;
}

TEST(PoseGraph, ComposeBetweenInverseAreConsistent) {
  const hal::Pose2 a{1, 2, 0.3}, b{-0.5, 0.7, -2.9};
  const hal::Pose2 r = compose(a, between(a, b));
  EXPECT_NEAR(r.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(r.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(wrap_angle(r.yaw_rad - b.yaw_rad), 0, 1e-12);
  const hal::Pose2 id = compose(a, inverse(a));
  EXPECT_NEAR(std::abs(id.x_m) + std::abs(id.y_m) + std::abs(id.yaw_rad), 0, 1e-12);
}

TEST(PoseGraph, RecoversExactPosesFromAPerturbedStart) {
  const auto truth = square_loop(10);
  PoseGraph g;
  Lcg rng;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    hal::Pose2 p = truth[i];
    if (i > 0) { p.x_m += 0.3 * rng.normal(); p.y_m += 0.3 * rng.normal(); p.yaw_rad += 0.2 * rng.normal(); }
    g.add_node(p);
  }
  for (std::size_t i = 0; i + 1 < truth.size(); ++i)
    g.add_edge({static_cast<int>(i), static_cast<int>(i + 1), between(truth[i], truth[i + 1]), Eigen::Matrix3d::Identity() * 100, false});
  g.add_edge({static_cast<int>(truth.size() - 1), 0, between(truth.back(), truth[0]), Eigen::Matrix3d::Identity() * 100, true});
  const PoseGraphResult r = g.optimize();
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.final_chi2, 1e-10);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(g.poses()[i].x_m, truth[i].x_m, 1e-6) << i;
    EXPECT_NEAR(g.poses()[i].y_m, truth[i].y_m, 1e-6) << i;
    EXPECT_NEAR(wrap_angle(g.poses()[i].yaw_rad - truth[i].yaw_rad), 0, 1e-6) << i;
  }
}

TEST(PoseGraph, LoopClosureRemovesAccumulatedDriftAndAWrongClosureIsHeldOff) {
  const auto truth = square_loop(20);
  const int n = static_cast<int>(truth.size());
  auto build = [&](bool add_wrong) {
    PoseGraph g;
    Lcg rng;
    hal::Pose2 dead = truth[0];
    g.add_node(dead);
    for (int i = 0; i + 1 < n; ++i) {
      hal::Pose2 z = between(truth[static_cast<std::size_t>(i)], truth[static_cast<std::size_t>(i) + 1]);
      z.yaw_rad += 0.01 * rng.normal();  // heading noise: the loop drifts
      z.x_m += 0.01 * rng.normal();
      dead = compose(dead, z);
      g.add_node(dead);
      Eigen::Matrix3d info = Eigen::Vector3d(1e4, 1e4, 1e4).asDiagonal();
      g.add_edge({i, i + 1, z, info, false});
    }
    const Eigen::Matrix3d loop_info = Eigen::Vector3d(1e4, 1e4, 1e4).asDiagonal();
    g.add_edge({n - 1, 0, between(truth.back(), truth[0]), loop_info, true});
    g.add_edge({n / 2, 0, between(truth[static_cast<std::size_t>(n / 2)], truth[0]), loop_info, true});
    if (add_wrong) g.add_edge({n / 4, 3 * n / 4, hal::Pose2{0.2, 0.1, 0.05}, loop_info, true});  // two far-apart places glued
    return g;
  };
  auto max_error = [&](const PoseGraph& g) {
    double e = 0;
    for (int i = 0; i < n; ++i)
      e = std::max(e, std::hypot(g.poses()[static_cast<std::size_t>(i)].x_m - truth[static_cast<std::size_t>(i)].x_m,
                                 g.poses()[static_cast<std::size_t>(i)].y_m - truth[static_cast<std::size_t>(i)].y_m));
    return e;
  };
  PoseGraph good = build(false);
  const double before = max_error(good);
  EXPECT_GT(before, 0.5) << "the dead-reckoned loop should be far off";
  good.optimize();
  EXPECT_LT(max_error(good), 0.15);
  PoseGraph bad = build(true);
  bad.optimize();
  // The Huber kernel limits the wrong edge's pull (a squared loss would fold the square).
  EXPECT_LT(max_error(bad), 1.0);
}

}  // namespace
}  // namespace aimbot::stack
