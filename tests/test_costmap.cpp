// Costmap basics and the inflation: grid frames, the static layer from an
// occupancy grid, Nav2's cost formula and the exact inflation against a
// brute-force reference.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "costmap_test_util.hpp"

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/costmap/costmap.hpp"
#include "aimbot/stack/costmap/layers.hpp"

namespace aimbot::stack::costmap {
namespace {

using test::frame_of;

// The contract written out: distance (cell centres) to the nearest lethal
// cell by exhaustive search, the cost formula, then the unknown rule.
Costmap brute_force_inflate(const Costmap& in, const Inflator& inflator) {
  const GridFrame& f = in.frame();
  std::vector<Eigen::Vector2i> lethal;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c)
      if (in.at(c, r) == kLethalObstacle) lethal.emplace_back(c, r);
  Costmap out(f, 0);
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      long best = -1;
      for (const auto& l : lethal) {
        const long d2 = static_cast<long>(l.x() - c) * (l.x() - c) + static_cast<long>(l.y() - r) * (l.y() - r);
        if (best < 0 || d2 < best) best = d2;
      }
      const std::uint8_t v = in.at(c, r);
      const std::uint8_t cost = best < 0 ? kFreeSpace : inflator.cost_at_distance(std::sqrt(static_cast<double>(best)) * f.resolution_m);
      std::uint8_t o;
      if (v == kLethalObstacle) o = kLethalObstacle;
      else if (v == kNoInformation) o = cost >= kInscribedObstacle ? cost : kNoInformation;
      else o = std::max(v, cost);
      out.at(c, r) = o;
    }
  return out;
}

// Random lethal cells, some unknown patches and a few arbitrary costs.
Costmap random_grid(int w, int h, double res, double lethal_p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Costmap c(frame_of(w, h, res, Eigen::Vector2d(-1.3, 2.7)), kFreeSpace);
  for (auto& v : c.cells()) {
    const double x = u(rng);
    if (x < lethal_p) v = kLethalObstacle;
    else if (x < lethal_p + 0.01) v = static_cast<std::uint8_t>(rng() % 254);
  }
  const int patches = 3;
  for (int p = 0; p < patches; ++p) {
    const int c0 = static_cast<int>(rng() % w), r0 = static_cast<int>(rng() % h);
    for (int r = r0; r < std::min(h, r0 + h / 4); ++r)
      for (int col = c0; col < std::min(w, c0 + w / 4); ++col)
        if (c.at(col, r) != kLethalObstacle) c.at(col, r) = kNoInformation;
  }
  return c;
}

// Walls (horizontal and vertical runs, some 2 cells thick) with gaps and a
// few isolated cells: rows run parallel to walls at every offset.
Costmap structured_grid(int w, int h, double res, unsigned seed) {
  std::mt19937 rng(seed);
  Costmap c(frame_of(w, h, res, Eigen::Vector2d::Zero()), kFreeSpace);
  for (int i = 0; i < 6; ++i) {
    const bool horizontal = rng() % 2 == 0;
    const int at = static_cast<int>(rng() % (horizontal ? h : w)), thick = 1 + static_cast<int>(rng() % 2);
    const int len = horizontal ? w : h;
    const int from = static_cast<int>(rng() % len), to = std::min(len, from + len / 2 + static_cast<int>(rng() % len));
    for (int t = 0; t < thick; ++t)
      for (int j = from; j < to; ++j) {
        const int col = horizontal ? j : std::min(w - 1, at + t), row = horizontal ? std::min(h - 1, at + t) : j;
        c.at(col, row) = kLethalObstacle;
      }
  }
  for (int i = 0; i < 5; ++i) c.at(static_cast<int>(rng() % w), static_cast<int>(rng() % h)) = kLethalObstacle;
  return c;
}

void expect_equal_costs(const Costmap& a, const Costmap& b, const std::string& what) {
  ASSERT_TRUE(a.frame() == b.frame()) << what;
  int bad = 0;
  for (int r = 0; r < a.frame().height; ++r)
    for (int c = 0; c < a.frame().width; ++c)
      if (a.at(c, r) != b.at(c, r) && ++bad <= 5)
        ADD_FAILURE() << what << ": cell (" << c << ", " << r << ") " << int(a.at(c, r)) << " != " << int(b.at(c, r));
  EXPECT_EQ(bad, 0) << what;
}

TEST(GridFrame, CellsAndCentres) {
  const GridFrame f = frame_of(10, 5, 0.1, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_EQ(f.cell_of(Eigen::Vector2d(-1.0, 2.0)), Eigen::Vector2i(0, 0));
  EXPECT_EQ(f.cell_of(Eigen::Vector2d(-0.95, 2.49)), Eigen::Vector2i(0, 4));
  EXPECT_EQ(f.cell_of(Eigen::Vector2d(-1.01, 1.99)), Eigen::Vector2i(-1, -1));  // floor, not truncation
  EXPECT_TRUE(f.center_of(3, 2).isApprox(Eigen::Vector2d(-0.65, 2.25)));
  const Costmap c(f, 7);
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(-0.5, 2.2)), 7);
  EXPECT_EQ(c.cost_at(Eigen::Vector2d(0.01, 2.2)), kNoInformation);
  EXPECT_FALSE(f == frame_of(10, 5, 0.1));
}

TEST(Costmap, NearestStandablePlaceIsTheCellItselfOrTheClosestClearOne) {
  Costmap c(frame_of(20, 20, 0.1), kInscribedObstacle);  // a desk top everywhere ...
  for (int r = 0; r < 20; ++r) c.at(15, r) = 100;          // ... but a clear strip at x 1.5-1.6
  for (int r = 0; r < 20; ++r) c.at(17, r) = 0;            // and a clearer one farther
  c.at(3, 3) = 252;
  const Eigen::Vector2d free_here(0.35, 0.35);
  EXPECT_EQ(*nearest_standable(c, free_here, 1.0, 128), free_here) << "a valid place stays where it is";
  const auto moved = nearest_standable(c, Eigen::Vector2d(1.05, 1.05), 1.0, 128);
  ASSERT_TRUE(moved);
  EXPECT_TRUE(moved->isApprox(Eigen::Vector2d(1.55, 1.05))) << moved->transpose();
  EXPECT_FALSE(nearest_standable(c, Eigen::Vector2d(1.05, 1.05), 0.4, 128)) << "nothing within reach";
  EXPECT_TRUE(nearest_standable(c, Eigen::Vector2d(1.05, 1.05), 1.0, 50)->isApprox(Eigen::Vector2d(1.75, 1.05)));
}

TEST(StaticLayer, ThresholdsAndUnknown) {
  hal::OccupancyGrid g;
  g.width = 5;
  g.height = 1;
  g.resolution_m = 0.05;
  g.origin = hal::Pose2{1.0, -2.0, 0.0};
  g.cells = {-1, 0, 24, 25, 65};
  const Costmap c = costmap_from_occupancy(g);
  EXPECT_EQ(c.frame().origin_m, Eigen::Vector2d(1.0, -2.0));
  const std::vector<std::uint8_t> want = {kNoInformation, kFreeSpace, kFreeSpace, kNoInformation, kLethalObstacle};
  EXPECT_EQ(c.cells(), want);
  EXPECT_EQ(costmap_from_occupancy(g, 25, 25).at(3, 0), kLethalObstacle);
  g.origin.yaw_rad = 0.1;
  EXPECT_THROW(costmap_from_occupancy(g), LogicError);
}

TEST(Inflation, CostFormulaValues) {
  const Inflator inf(InflationOptions{0.30, 0.80, 4.0});
  EXPECT_EQ(inf.cost_at_distance(0.0), kLethalObstacle);
  EXPECT_EQ(inf.cost_at_distance(0.05), kInscribedObstacle);
  EXPECT_EQ(inf.cost_at_distance(6 * 0.05), kInscribedObstacle);  // 0.30000000000000004 is on the radius
  EXPECT_EQ(inf.cost_at_distance(0.31), 242);                      // 252 e^{-0.04} = 242.1
  EXPECT_EQ(inf.cost_at_distance(0.55), 92);                       // 252 e^{-1} = 92.7
  EXPECT_EQ(inf.cost_at_distance(0.80), 34);                       // 252 e^{-2} = 34.1
  EXPECT_EQ(inf.cost_at_distance(0.81), kFreeSpace);
  EXPECT_THROW(Inflator(InflationOptions{0.5, 0.4, 1.0}), LogicError);
  EXPECT_THROW(Inflator(InflationOptions{0.3, 0.8, -1.0}), LogicError);
}

TEST(Inflation, OneObstacleRing) {
  Costmap in(frame_of(41, 41, 0.05), kFreeSpace);
  in.at(20, 20) = kLethalObstacle;
  Inflator inf(InflationOptions{0.30, 0.80, 4.0});
  Costmap out;
  inf.inflate(in, out);
  EXPECT_EQ(out.at(20, 20), kLethalObstacle);
  EXPECT_EQ(out.at(26, 20), kInscribedObstacle);               // 0.30 m
  EXPECT_EQ(out.at(27, 20), inf.cost_at_distance(0.35));       // first cell beyond the footprint
  EXPECT_EQ(out.at(27, 20), 206);                              // 252 e^{-0.2}
  EXPECT_EQ(out.at(36, 20), 34);                               // 0.80 m
  EXPECT_EQ(out.at(37, 20), kFreeSpace);
  EXPECT_EQ(out.at(20 + 9, 20 + 12), 41);                      // 15 cells exactly, off-axis: 252 e^{-1.8}
  EXPECT_EQ(out.at(20 + 12, 20 + 10), 36);                     // 15.6 cells
  EXPECT_EQ(out.at(20 + 12, 20 + 11), kFreeSpace);             // 16.3 cells
}

TEST(Inflation, UnknownStaysUnknownUnlessInscribed) {
  Costmap in(frame_of(30, 30, 0.05), kNoInformation);
  in.at(10, 10) = kLethalObstacle;
  for (int c = 0; c < 30; ++c) in.at(c, 25) = kFreeSpace;
  Inflator inf(InflationOptions{0.30, 0.80, 4.0});
  Costmap out;
  inf.inflate(in, out);
  EXPECT_EQ(out.at(10, 10), kLethalObstacle);
  EXPECT_EQ(out.at(14, 10), kInscribedObstacle);  // unknown within the inscribed radius
  EXPECT_EQ(out.at(17, 10), kNoInformation);      // unknown, cost 206 < 253: stays unknown
  EXPECT_EQ(out.at(10, 25), 41);                  // known free cell 0.75 m away: 252 e^{-1.8}
  EXPECT_EQ(out.at(29, 25), kFreeSpace);
}

TEST(Inflation, MatchesBruteForceOnRandomGrids) {
  struct Case {
    int w, h;
    double res, inscribed, radius, lethal_p;
  };
  // Bands of 64 rows, blocks of 64 columns, radii past one block, an int32
  // radius (> 127 cells), a zero radius, grids smaller than the radius.
  const Case cases[] = {{37, 23, 0.05, 0.30, 0.80, 0.01},  {150, 140, 0.05, 0.30, 0.80, 0.003},
                        {130, 70, 0.1, 0.20, 1.10, 0.02},   {200, 90, 0.01, 0.30, 0.70, 0.0005},
                        {300, 200, 0.005, 0.30, 0.70, 0.0002}, {64, 65, 0.05, 0.0, 0.02, 0.05},
                        {9, 130, 0.05, 0.30, 2.0, 0.01},    {129, 3, 0.03, 0.10, 0.33, 0.05},
                        {120, 100, 0.05, 0.30, 0.83, 0.005}, {90, 90, 0.07, 0.25, 1.0, 0.01}};  // radius not whole cells
  unsigned seed = 1;
  for (const Case& k : cases) {
    for (int rep = 0; rep < 2; ++rep, ++seed) {
      const Costmap in = random_grid(k.w, k.h, k.res, k.lethal_p, seed);
      Inflator inf(InflationOptions{k.inscribed, k.radius, 3.0});
      Costmap out;
      inf.inflate(in, out);
      expect_equal_costs(out, brute_force_inflate(in, inf), "case " + std::to_string(k.w) + "x" + std::to_string(k.h) +
                                                                " res " + std::to_string(k.res) + " seed " + std::to_string(seed));
    }
  }
}

TEST(Inflation, MatchesBruteForceOnWallGrids) {
  unsigned seed = 50;
  for (const double radius_m : {0.8, 0.45, 1.6, 0.83}) {
    for (int rep = 0; rep < 4; ++rep, ++seed) {
      const Costmap in = structured_grid(140, 150, 0.05, seed);
      Inflator inf(InflationOptions{0.3, radius_m, 2.5});
      Costmap out;
      inf.inflate(in, out);
      expect_equal_costs(out, brute_force_inflate(in, inf), "walls seed " + std::to_string(seed));
    }
  }
}

TEST(Inflation, ReusesBuffersAcrossFramesAndSizes) {
  Inflator inf(InflationOptions{0.30, 0.80, 4.0});
  Costmap out;
  for (unsigned seed = 0; seed < 4; ++seed) {
    // Same size, moving origin (a rolling window), then another size and resolution.
    Costmap in = random_grid(seed < 2 ? 80 : 50, seed < 3 ? 60 : 90, seed < 3 ? 0.05 : 0.1, 0.01, 100 + seed);
    GridFrame f = in.frame();
    f.origin_m += Eigen::Vector2d(0.05 * seed, -0.1 * seed);
    Costmap moved(f, 0);
    moved.cells() = in.cells();
    inf.inflate(moved, out);
    EXPECT_TRUE(out.frame() == f);
    expect_equal_costs(out, brute_force_inflate(moved, inf), "seed " + std::to_string(seed));
  }
  EXPECT_THROW(inf.inflate(out, out), LogicError);
  Costmap empty;
  inf.inflate(empty, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace aimbot::stack::costmap
