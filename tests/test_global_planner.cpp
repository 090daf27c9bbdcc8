// Global planner (issue 11): typed failures, the door between two rooms,
// validity of every segment, OMPL against the grid A*, determinism, unknown
// space, and path_cost() against A*'s own step costs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <queue>

#include "aimbot/stack/global_planner/global_planner.hpp"

namespace aimbot::stack::costmap {
// Stand-in for the costmap library's constructor (weak: the real one wins
// when that library is linked), so this test needs only the costmap header.
__attribute__((weak)) Costmap::Costmap(const GridFrame& frame, std::uint8_t fill)
    : frame_(frame), cells_(frame.size(), fill) {}
}  // namespace aimbot::stack::costmap

namespace gp = aimbot::stack::global_planner;
namespace cm = aimbot::stack::costmap;
using Eigen::Vector2d;

namespace {

constexpr double kRes = 0.05;

// A map drawn with lethal boxes and unknown boxes (metres), then inflated by
// brute force: 254 lethal, 253 within 0.30 m, 252 exp(-4 (d - 0.30)) to 0.80 m.
struct MapBuilder {
  cm::Costmap map;
  std::vector<bool> lethal;
  MapBuilder(double w_m, double h_m)
      : map(cm::GridFrame{int(std::lround(w_m / kRes)), int(std::lround(h_m / kRes)), kRes, Vector2d::Zero()}, 0) {
    lethal.assign(map.cells().size(), false);
  }
  void box(double x0, double y0, double x1, double y1, std::uint8_t value) {
    for (int r = 0; r < map.frame().height; ++r)
      for (int c = 0; c < map.frame().width; ++c) {
        const double x = (c + 0.5) * kRes, y = (r + 0.5) * kRes;
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) {
          map.at(c, r) = value;
          lethal[map.frame().index(c, r)] = value == cm::kLethalObstacle;
        }
      }
  }
  void wall(double x0, double y0, double x1, double y1) { box(x0, y0, x1, y1, cm::kLethalObstacle); }
  void border() {
    const double w = map.frame().width * kRes, h = map.frame().height * kRes;
    wall(0, 0, w, 0.1), wall(0, h - 0.1, w, h), wall(0, 0, 0.1, h), wall(w - 0.1, 0, w, h);
  }
  cm::Costmap inflated() const {
    cm::Costmap out = map;
    const auto& f = map.frame();
    const int reach = int(std::ceil(0.80 / kRes));
    for (int r = 0; r < f.height; ++r)
      for (int c = 0; c < f.width; ++c) {
        if (map.at(c, r) == cm::kNoInformation || lethal[f.index(c, r)]) continue;
        double d = 1e9;
        for (int dr = -reach; dr <= reach; ++dr)
          for (int dc = -reach; dc <= reach; ++dc)
            if (f.contains(c + dc, r + dr) && lethal[f.index(c + dc, r + dr)]) d = std::min(d, std::hypot(dc, dr) * kRes);
        out.at(c, r) = d <= 0.30 ? 253 : d <= 0.80 ? std::uint8_t(std::lround(252 * std::exp(-4 * (d - 0.30)))) : 0;
      }
    return out;
  }
};

// Two 6 x 4 m rooms side by side, a 0.9 m door in the wall between them.
cm::Costmap two_rooms(double door_m = 0.9) {
  MapBuilder b(12.0, 4.0);
  b.border();
  b.wall(5.95, 0.0, 6.05, 2.0 - door_m / 2);
  b.wall(5.95, 2.0 + door_m / 2, 6.05, 4.0);
  return b.inflated();
}

gp::PlanResult plan(gp::PlannerKind kind, const cm::Costmap& m, Vector2d s, Vector2d g, gp::GlobalPlannerOptions o = {}) {
  o.kind = kind;
  return gp::make_global_planner(o)->plan(m, s, g);
}

bool cell_valid(const cm::Costmap& m, const Vector2d& p, bool allow_unknown) {
  const int c = int(std::floor(p.x() / kRes)), r = int(std::floor(p.y() / kRes));
  if (!m.frame().contains(c, r)) return false;
  return m.at(c, r) < cm::kInscribedObstacle || (allow_unknown && m.at(c, r) == cm::kNoInformation);
}

// Independent of the planner's cell walk: points every 1/20 cell.
void expect_valid_path(const cm::Costmap& m, const gp::PlanResult& r, Vector2d s, Vector2d g, gp::PathCostModel model = {}) {
  const bool allow_unknown = model.allow_unknown;
  ASSERT_EQ(r.status, gp::PlanStatus::kOk) << r.message;
  ASSERT_GE(r.path_m.size(), 2u);
  EXPECT_LT((r.path_m.front() - s).norm(), 1e-9);
  EXPECT_LT((r.path_m.back() - g).norm(), 1e-9);
  for (std::size_t i = 1; i < r.path_m.size(); ++i) {
    const Vector2d a = r.path_m[i - 1], b = r.path_m[i];
    EXPECT_LE((b - a).norm(), 2 * kRes + 1e-9) << "spacing at " << i;
    const int n = int(std::ceil((b - a).norm() / (kRes / 20))) + 1;
    for (int k = 0; k <= n; ++k) ASSERT_TRUE(cell_valid(m, a + (b - a) * (double(k) / n), allow_unknown)) << "segment " << i;
  }
  EXPECT_NEAR(r.cost, gp::path_cost(m, r.path_m, model), 1e-9 * r.cost);
}

TEST(GlobalPlanner, TypedFailures) {
  const cm::Costmap m = two_rooms();
  for (auto kind : {gp::PlannerKind::kOmpl, gp::PlannerKind::kGridAStar}) {
    SCOPED_TRACE(gp::to_string(kind));
    EXPECT_EQ(plan(kind, m, {-1, 2}, {3, 2}).status, gp::PlanStatus::kStartOffMap);
    EXPECT_EQ(plan(kind, m, {3, 2}, {12.5, 2}).status, gp::PlanStatus::kGoalOffMap);
    EXPECT_EQ(plan(kind, m, {6.0, 1.0}, {3, 2}).status, gp::PlanStatus::kStartOccupied);   // in the wall
    EXPECT_EQ(plan(kind, m, {3, 2}, {6.0, 1.78}).status, gp::PlanStatus::kGoalOccupied);   // inscribed, by the jamb
    EXPECT_EQ(plan(kind, m, {3, 2}, {0.05, 2}).status, gp::PlanStatus::kGoalOccupied);     // the border wall
    EXPECT_EQ(plan(kind, cm::Costmap(), {0, 0}, {1, 1}).status, gp::PlanStatus::kStartOffMap);
    EXPECT_EQ(plan(kind, m, {std::nan(""), 2}, {3, 2}).status, gp::PlanStatus::kStartOffMap);
    const auto r = plan(kind, m, {3, 2}, {9, 2});
    EXPECT_EQ(r.status, gp::PlanStatus::kOk);
    EXPECT_TRUE(plan(kind, m, {3, 2}, {6.0, 1.0}).message.size() > 0);  // failures say why
  }
}

TEST(GlobalPlanner, WallGivesNoPathFast) {
  const cm::Costmap m = two_rooms(0.5);  // 0.5 m < 0.6 m: the door is closed for the robot
  gp::GlobalPlannerOptions o;
  o.iteration_budget = 1000000;  // would take seconds if it were spent
  o.wall_time_cap_s = 10.0;
  for (auto kind : {gp::PlannerKind::kOmpl, gp::PlannerKind::kGridAStar}) {
    const auto r = plan(kind, m, {3, 2}, {9, 2}, o);
    EXPECT_EQ(r.status, gp::PlanStatus::kNoPath) << gp::to_string(kind);
    EXPECT_TRUE(r.path_m.empty());
    EXPECT_LT(r.wall_s, 0.5);
  }
}

TEST(GlobalPlanner, OmplFindsTheDoor) {
  const cm::Costmap m = two_rooms(0.9);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    gp::GlobalPlannerOptions o;
    o.seed = seed;
    const Vector2d s(1.5, 0.8), g(10.5, 3.2);
    const auto r = plan(gp::PlannerKind::kOmpl, m, s, g, o);
    SCOPED_TRACE(seed);
    expect_valid_path(m, r, s, g);
    EXPECT_GT(r.min_clearance_m, 0.30);
    EXPECT_LT(r.min_clearance_m, 0.46);  // it went through the door (half-width 0.45 m)
  }
}

TEST(GlobalPlanner, OmplCloseToAStarOnSimpleMaps) {
  MapBuilder pillar(10.0, 8.0);
  pillar.border();
  pillar.wall(4.0, 3.0, 6.0, 5.0);
  const cm::Costmap maps[] = {two_rooms(0.9), two_rooms(1.5), pillar.inflated()};
  const std::pair<Vector2d, Vector2d> queries[] = {{{1.5, 0.8}, {10.5, 3.2}}, {{1.0, 2.0}, {11.0, 2.0}}, {{1.0, 4.0}, {9.0, 4.2}}};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    const auto [s, g] = queries[i];
    const auto a = plan(gp::PlannerKind::kGridAStar, maps[i], s, g);
    const auto o = plan(gp::PlannerKind::kOmpl, maps[i], s, g);
    expect_valid_path(maps[i], a, s, g);
    expect_valid_path(maps[i], o, s, g);
    EXPECT_LT(o.cost, 1.10 * a.cost);
    EXPECT_LT(o.length_m, 1.10 * a.length_m);
    // Any-angle beats 8-connected moves, but only by about their detour factor.
    EXPECT_GT(o.cost, a.cost / 1.15);
  }
}

TEST(GlobalPlanner, SameSeedSamePath) {
  const cm::Costmap m = two_rooms(0.9);
  gp::GlobalPlannerOptions o;
  o.seed = 42;
  auto planner = gp::make_global_planner(o);
  const auto first = planner->plan(m, {1.5, 0.8}, {10.5, 3.2});
  planner->plan(m, {2.0, 3.0}, {9.0, 1.0});  // other queries and maps in between change nothing
  planner->plan(two_rooms(1.5), {2.0, 3.0}, {9.0, 1.0});
  gp::make_global_planner(o)->plan(m, {1.0, 1.0}, {8.0, 1.0});
  const auto again = planner->plan(m, {1.5, 0.8}, {10.5, 3.2});
  const auto fresh = gp::make_global_planner(o)->plan(m, {1.5, 0.8}, {10.5, 3.2});
  ASSERT_EQ(first.status, gp::PlanStatus::kOk);
  EXPECT_EQ(first.path_m, again.path_m);
  EXPECT_EQ(first.path_m, fresh.path_m);
}

TEST(GlobalPlanner, UnknownCellsOnlyWhenAllowed) {
  MapBuilder b(12.0, 4.0);
  b.border();
  b.wall(5.95, 0.0, 6.05, 4.0);                  // the wall between the rooms...
  b.box(5.9, 1.2, 6.1, 2.8, cm::kNoInformation);  // ...is unknown where a door may be
  const cm::Costmap m = b.inflated();
  const Vector2d s(3, 2), g(9, 2);
  for (auto kind : {gp::PlannerKind::kOmpl, gp::PlannerKind::kGridAStar}) {
    SCOPED_TRACE(gp::to_string(kind));
    EXPECT_EQ(plan(kind, m, s, g).status, gp::PlanStatus::kNoPath);
    EXPECT_EQ(plan(kind, m, {6.0, 2.0}, g).status, gp::PlanStatus::kStartOccupied);
    gp::GlobalPlannerOptions o;
    o.cost.allow_unknown = true;
    const auto r = plan(kind, m, s, g, o);
    ASSERT_EQ(r.status, gp::PlanStatus::kOk) << r.message;
    expect_valid_path(m, r, s, g, o.cost);
    // Priced: the unknown stretch costs unknown_cost, so the path costs more than its length.
    EXPECT_GT(r.cost, r.length_m * 1.01);
    EXPECT_TRUE(std::isinf(gp::path_cost(m, r.path_m, {})));
  }
}

TEST(GlobalPlanner, PathCostMatchesAStarSteps) {
  const cm::Costmap m = two_rooms(0.9);
  gp::GlobalPlannerOptions o;
  o.cost.clearance_weight = 3.0;
  const auto r = plan(gp::PlannerKind::kGridAStar, m, {1.52, 0.81}, {10.47, 3.18}, o);
  ASSERT_EQ(r.status, gp::PlanStatus::kOk);
  const auto cost_of = [&](const Vector2d& p) {
    return double(m.at(int(std::floor(p.x() / kRes)), int(std::floor(p.y() / kRes))));
  };
  double steps = 0.0;  // the A* model: step length x (1 + w * mean cost / 252); the ends lie in one cell each
  for (std::size_t i = 1; i < r.path_m.size(); ++i) {
    const Vector2d a = r.path_m[i - 1], b = r.path_m[i];
    steps += (b - a).norm() * (1 + 3.0 * 0.5 * (cost_of(a) + cost_of(b)) / 252);
  }
  EXPECT_NEAR(gp::path_cost(m, r.path_m, o.cost), steps, 1e-9 * steps);
  EXPECT_NEAR(r.cost, steps, 1e-9 * steps);
  // A segment into the wall is infinite; one inside a free cell is its length.
  EXPECT_TRUE(std::isinf(gp::path_cost(m, {{3, 2}, {6, 1}}, o.cost)));
  EXPECT_NEAR(gp::path_cost(m, {{3.01, 2.01}, {3.04, 2.03}}, o.cost), std::hypot(0.03, 0.02), 1e-12);
}

// A segment through a cell corner touches both side cells: one lethal side
// cell makes it invalid (no slipping diagonally between two obstacles).
TEST(GlobalPlanner, CornerTouchCountsAsCrossing) {
  cm::Costmap m(cm::GridFrame{4, 4, kRes, Vector2d::Zero()}, 0);
  const auto centre = [](int c, int r) { return Vector2d((c + 0.5) * kRes, (r + 0.5) * kRes); };
  EXPECT_NEAR(gp::path_cost(m, {centre(1, 1), centre(2, 2)}, {}), std::sqrt(2.0) * kRes, 1e-12);
  m.at(1, 2) = cm::kLethalObstacle;
  EXPECT_TRUE(std::isinf(gp::path_cost(m, {centre(1, 1), centre(2, 2)}, {})));
  EXPECT_TRUE(std::isinf(gp::path_cost(m, {centre(2, 2), centre(1, 1)}, {})));
  EXPECT_FALSE(std::isinf(gp::path_cost(m, {centre(1, 1), centre(2, 1), centre(2, 2)}, {})));
}

// A* against a plain Dijkstra over the same 8-connected graph.
TEST(GlobalPlanner, AStarIsOptimalOnItsGrid) {
  MapBuilder b(6.0, 5.0);
  b.border();
  b.wall(2.0, 0.0, 2.1, 3.5);
  b.wall(3.5, 1.5, 3.6, 5.0);
  b.wall(4.5, 2.0, 5.2, 2.6);
  const cm::Costmap m = b.inflated();
  const auto& f = m.frame();
  const auto mult = [&](int c, int r) { return 1 + 2.0 * m.at(c, r) / 252; };
  const auto ok = [&](int c, int r) { return f.contains(c, r) && m.at(c, r) < 253; };
  std::vector<double> dist(f.size(), 1e18);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int sc = 10, sr = 10, gc = 110, gr = 90;
  dist[f.index(sc, sr)] = 0;
  open.push({0, f.index(sc, sr)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int c = int(i % f.width), r = int(i / f.width);
    for (int dc = -1; dc <= 1; ++dc)
      for (int dr = -1; dr <= 1; ++dr) {
        if ((dc == 0 && dr == 0) || !ok(c + dc, r + dr) || !ok(c + dc, r) || !ok(c, r + dr)) continue;
        const double nd = d + std::hypot(dc, dr) * kRes * 0.5 * (mult(c, r) + mult(c + dc, r + dr));
        if (nd < dist[f.index(c + dc, r + dr)]) dist[f.index(c + dc, r + dr)] = nd, open.push({nd, f.index(c + dc, r + dr)});
      }
  }
  const Vector2d s((sc + 0.5) * kRes, (sr + 0.5) * kRes), g((gc + 0.5) * kRes, (gr + 0.5) * kRes);
  const auto a = plan(gp::PlannerKind::kGridAStar, m, s, g);
  ASSERT_EQ(a.status, gp::PlanStatus::kOk);
  EXPECT_NEAR(a.cost, dist[f.index(gc, gr)], 1e-9 * a.cost);
}

TEST(GlobalPlanner, TinyBudgetTimesOut) {
  // Three rooms, doors low then high: no path has fewer than two inner vertices.
  MapBuilder b(12.0, 4.0);
  b.border();
  b.wall(3.95, 1.4, 4.05, 4.0);
  b.wall(7.95, 0.0, 8.05, 2.6);
  const cm::Costmap m = b.inflated();
  gp::GlobalPlannerOptions o;
  o.iteration_budget = 1;
  const auto r = plan(gp::PlannerKind::kOmpl, m, {1.0, 3.2}, {11.0, 0.8}, o);
  EXPECT_EQ(r.status, gp::PlanStatus::kTimeout) << r.message;
  EXPECT_TRUE(r.path_m.empty());
}

TEST(GlobalPlanner, Names) {
  gp::PlannerKind k;
  EXPECT_TRUE(gp::parse_planner_kind("grid_astar", &k));
  EXPECT_EQ(k, gp::PlannerKind::kGridAStar);
  EXPECT_TRUE(gp::parse_planner_kind("ompl", &k));
  EXPECT_EQ(k, gp::PlannerKind::kOmpl);
  EXPECT_FALSE(gp::parse_planner_kind("rrt", &k));
  EXPECT_STREQ(gp::to_string(gp::PlanStatus::kNoPath), "no_path");
}

}  // namespace
