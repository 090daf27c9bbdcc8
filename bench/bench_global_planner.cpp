// Global planning benchmark (issue 11), one core: OMPL against the grid A*
// on every world in worlds/ (sliced at 0.30 m, 5 cm cells) and the Willow
// Garage map (upsampled to 5 cm), all inflated for the 0.30 m robot.
// Per map: N seeded random start/goal pairs in one component; success,
// planning time (median / p95 / max), OMPL/A* length and cost ratios,
// minimum clearance. Then one ~75 m Willow path, the anchor against Nav2's
// Smac README (2D A* 243 ms, NavFn 146 ms for a 75 m path).
// Usage: bench_global_planner [--queries N] [--seed S] [--budget B]
//        [--algorithm NAME] [--medial F] [--density SAMPLES_PER_M2]
//        [--per-query-roadmap] [--no-refine] [--map-yaml FILE]... [--no-worlds]
// Query times exclude the one-off work per map (a warm-up query, printed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "aimbot/io/map_io.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/world.hpp"
#include "aimbot/stack/global_planner/global_planner.hpp"
#include "ompl_planner.hpp"  // the planner's private tuning, to compare algorithms

namespace aimbot::stack::costmap {
// Stand-in for the costmap library's constructor (weak: the real one wins
// when that library is linked), so the bench needs only the costmap header.
__attribute__((weak)) Costmap::Costmap(const GridFrame& frame, std::uint8_t fill)
    : frame_(frame), cells_(frame.size(), fill) {}
}  // namespace aimbot::stack::costmap

namespace {

namespace gp = aimbot::stack::global_planner;
namespace cm = aimbot::stack::costmap;
using aimbot::hal::OccupancyGrid;
using Eigen::Vector2d;

struct NamedMap {
  std::string name;
  cm::Costmap costmap;
};

// Occupancy -> lethal / free / unknown (>= 65 lethal, < 25 free), then the
// brute-force inflation: 254 lethal, 253 within 0.30 m, 252 exp(-4 (d - 0.30))
// to 0.80 m, 0 beyond; unknown stays 255. Only lethal cells with a non-lethal
// neighbour are stamped (the nearest lethal cell of a free cell is one).
cm::Costmap inflate(const OccupancyGrid& g) {
  cm::GridFrame f{g.width, g.height, g.resolution_m, Vector2d(g.origin.x_m, g.origin.y_m)};
  cm::Costmap m(f, 0);
  std::vector<float> d(f.size(), 1e9f);
  for (std::size_t i = 0; i < f.size(); ++i)
    m.cells()[i] = g.cells[i] >= 65 ? 254 : (g.cells[i] >= 0 && g.cells[i] < 25) ? 0 : 255;
  const int reach = int(std::ceil(0.80 / f.resolution_m));
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      if (m.at(c, r) != 254) continue;
      bool edge = false;
      for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        edge |= f.contains(c + dc, r + dr) && m.at(c + dc, r + dr) != 254;
      if (!edge) continue;
      for (int dr = -reach; dr <= reach; ++dr)
        for (int dc = -reach; dc <= reach; ++dc)
          if (f.contains(c + dc, r + dr)) {
            float& x = d[f.index(c + dc, r + dr)];
            x = std::min(x, float(std::hypot(dc, dr) * f.resolution_m));
          }
    }
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::uint8_t& v = m.cells()[i];
    if (v == 254 || v == 255) continue;
    v = d[i] <= 0.30f ? 253 : d[i] <= 0.80f ? std::uint8_t(std::lround(252 * std::exp(-4 * (d[i] - 0.30)))) : 0;
  }
  return m;
}

OccupancyGrid upsample(const OccupancyGrid& g, int k) {
  OccupancyGrid u = g;
  u.width *= k, u.height *= k, u.resolution_m /= k;
  u.cells.assign(std::size_t(u.width) * u.height, 0);
  for (int r = 0; r < u.height; ++r)
    for (int c = 0; c < u.width; ++c) u.at(c, r) = g.at(c / k, r / k);
  return u;
}

// 4-connected components of valid cells, for choosing solvable pairs.
std::vector<int> components(const cm::Costmap& m) {
  const auto& f = m.frame();
  std::vector<int> label(f.size(), -1);
  std::vector<std::size_t> q;
  int n = 0;
  for (std::size_t s = 0; s < f.size(); ++s) {
    if (label[s] >= 0 || m.cells()[s] >= 253) continue;
    label[s] = n;
    q.assign(1, s);
    for (std::size_t k = 0; k < q.size(); ++k) {
      const int c = int(q[k] % f.width), r = int(q[k] / f.width);
      for (auto [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (!f.contains(c + dc, r + dr)) continue;
        const std::size_t j = f.index(c + dc, r + dr);
        if (label[j] < 0 && m.cells()[j] < 253) label[j] = n, q.push_back(j);
      }
    }
    ++n;
  }
  return label;
}

// Seeded pairs: a uniform valid cell, then a uniform valid cell of its
// component at least 1 m away; a uniform point inside each.
std::vector<std::pair<Vector2d, Vector2d>> make_queries(const cm::Costmap& m, int n, std::uint64_t seed) {
  const auto label = components(m);
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0) valid.push_back(i);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto& f = m.frame();
  const auto point = [&](std::size_t i) -> Vector2d {
    return f.origin_m + Vector2d(double(i % f.width) + u(rng), double(i / f.width) + u(rng)) * f.resolution_m;
  };
  std::vector<std::pair<Vector2d, Vector2d>> out;
  while (int(out.size()) < n && !valid.empty()) {
    const std::size_t a = valid[rng() % valid.size()], b = valid[rng() % valid.size()];
    if (label[a] != label[b]) continue;
    const Vector2d pa = point(a), pb = point(b);
    if ((pa - pb).norm() >= 1.0) out.push_back({pa, pb});
  }
  return out;
}

double pct(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(std::ceil(p * v.size())) - (p > 0 ? 1 : 0))];
}

struct Stats {
  int queries = 0, ompl_ok = 0, astar_ok = 0, straight = 0;
  std::vector<double> ompl_ms, astar_ms, length_ratio, cost_ratio;
  double ompl_clear = 1e9, astar_clear = 1e9;
  void add(const Stats& o) {
    queries += o.queries, ompl_ok += o.ompl_ok, astar_ok += o.astar_ok, straight += o.straight;
    for (auto [a, b] : {std::pair{&ompl_ms, &o.ompl_ms}, {&astar_ms, &o.astar_ms}, {&length_ratio, &o.length_ratio},
                        {&cost_ratio, &o.cost_ratio}})
      a->insert(a->end(), b->begin(), b->end());
    ompl_clear = std::min(ompl_clear, o.ompl_clear), astar_clear = std::min(astar_clear, o.astar_clear);
  }
};

void print_header() {
  std::printf("%-14s %7s %7s %8s | %-22s | %-22s | %-20s | %-20s | %s\n", "map", "queries", "ompl_ok", "astar_ok",
              "OMPL ms med/p95/max", "A* ms med/p95/max", "len OMPL/A* med/p95/max", "cost OMPL/A* med/p95/max",
              "min clear m OMPL/A*");
}

void print_row(const std::string& name, const Stats& s) {
  const auto tri = [](const std::vector<double>& v, const char* fmt) {
    static char buf[4][64];
    static int k = 0;
    char* b = buf[k++ % 4];
    std::snprintf(b, 64, fmt, pct(v, 0.5), pct(v, 0.95), pct(v, 1.0));
    return b;
  };
  std::printf("%-14s %7d %6.0f%% %7.0f%% | %-22s | %-22s | %-20s | %-20s | %.2f / %.2f\n", name.c_str(), s.queries,
              100.0 * s.ompl_ok / std::max(1, s.queries), 100.0 * s.astar_ok / std::max(1, s.queries),
              tri(s.ompl_ms, "%6.1f %6.1f %7.1f"), tri(s.astar_ms, "%6.1f %6.1f %7.1f"),
              tri(s.length_ratio, "%5.3f %5.3f %5.3f"), tri(s.cost_ratio, "%5.3f %5.3f %5.3f"), s.ompl_clear,
              s.astar_clear);
}

Stats run_map(const NamedMap& m, gp::GlobalPlanner& ompl, gp::GlobalPlanner& astar, int n, std::uint64_t seed) {
  Stats s;
  const auto queries = make_queries(m.costmap, n, seed);
  // The one-off work per map (labels, clearance, medial axis; OMPL's
  // roadmap) happens in the first query, run here untimed as a warm-up.
  double prep_ms = 0.0;
  for (const auto& [a, b] : queries) {
    const gp::PlanResult o = ompl.plan(m.costmap, a, b);
    if (o.message.rfind("straight", 0) == 0) continue;  // answered before any roadmap exists
    prep_ms = o.wall_s * 1e3;
    break;
  }
  astar.plan(m.costmap, queries.front().first, queries.front().second);
  for (const auto& [a, b] : queries) {
    const gp::PlanResult o = ompl.plan(m.costmap, a, b), r = astar.plan(m.costmap, a, b);
    ++s.queries;
    s.ompl_ms.push_back(o.wall_s * 1e3), s.astar_ms.push_back(r.wall_s * 1e3);
    if (o.status == gp::PlanStatus::kOk) ++s.ompl_ok, s.ompl_clear = std::min(s.ompl_clear, o.min_clearance_m);
    if (r.status == gp::PlanStatus::kOk) ++s.astar_ok, s.astar_clear = std::min(s.astar_clear, r.min_clearance_m);
    if (o.message.rfind("straight", 0) == 0) ++s.straight;
    if (o.status == gp::PlanStatus::kOk && r.status == gp::PlanStatus::kOk) {
      s.length_ratio.push_back(o.length_m / r.length_m);
      s.cost_ratio.push_back(o.cost / r.cost);
    }
  }
  const auto valid = std::count_if(m.costmap.cells().begin(), m.costmap.cells().end(), [](std::uint8_t c) { return c < 253; });
  const double res = m.costmap.frame().resolution_m;
  std::printf("  [%s: %dx%d cells, %.0f m2 valid; first OMPL query with the map's preparation %.0f ms; %d of %d OMPL "
              "answers were the straight line]\n", m.name.c_str(), m.costmap.frame().width, m.costmap.frame().height,
              double(valid) * res * res, prep_ms, s.straight, s.queries);
  return s;
}

// The anchor: the first seeded pair (at least 45 m apart) whose A* path is
// 70..80 m long, else the one closest to 75 m among those tried.
void willow_anchor(const NamedMap& m, gp::GlobalPlanner& ompl, gp::GlobalPlanner& astar) {
  std::pair<Vector2d, Vector2d> best{Vector2d::Zero(), Vector2d::Zero()};
  double best_gap_m = 1e9;
  int tried = 0;
  for (const auto& q : make_queries(m.costmap, 2000, 7000)) {
    if ((q.first - q.second).norm() < 45.0) continue;
    const gp::PlanResult r = astar.plan(m.costmap, q.first, q.second);
    if (r.status != gp::PlanStatus::kOk) continue;
    if (std::abs(r.length_m - 75.0) < best_gap_m) best_gap_m = std::abs(r.length_m - 75.0), best = q;
    if (best_gap_m <= 5.0 || ++tried >= 60) break;
  }
  if (best_gap_m > 1e8) {
    std::printf("\nWillow anchor: no pair 45 m apart found\n");
    return;
  }
  const auto [a, b] = best;
  const gp::PlanResult r = astar.plan(m.costmap, a, b), o = ompl.plan(m.costmap, a, b);
  std::printf("\nWillow anchor (%.1f,%.1f) -> (%.1f,%.1f): A* %.1f m, cost %.1f, %.0f ms; OMPL %s %.1f m, cost %.1f, "
              "%.0f ms (Nav2 Smac README, 75 m path: 2D A* 243 ms, NavFn 146 ms)\n",
              a.x(), a.y(), b.x(), b.y(), r.length_m, r.cost, r.wall_s * 1e3, gp::to_string(o.status), o.length_m, o.cost,
              o.wall_s * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 100;
  std::uint64_t seed = 1;
  gp::GlobalPlannerOptions options;
  gp::OmplTuning tuning;
  std::vector<std::string> yamls;
  bool worlds = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--queries" && has) n = std::atoi(argv[++i]);
    else if (a == "--seed" && has) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--budget" && has) options.iteration_budget = std::atoi(argv[++i]);
    else if (a == "--medial" && has) tuning.medial_fraction = std::atof(argv[++i]);
    else if (a == "--density" && has) tuning.samples_per_m2 = std::atof(argv[++i]);
    else if (a == "--per-query-roadmap") tuning.reuse_roadmap = false;
    else if (a == "--no-refine") tuning.refine = false;
    else if (a == "--map-yaml" && has) yamls.push_back(argv[++i]);
    else if (a == "--no-worlds") worlds = false;
    else if (a == "--algorithm" && has && gp::parse_ompl_algorithm(argv[++i], &tuning.algorithm)) continue;
    else {
      std::fprintf(stderr, "bench_global_planner: bad argument %s\n", a.c_str());
      return 2;
    }
  }
  std::vector<NamedMap> maps;
  if (worlds)
    for (const char* w : {"seed_lab", "corridor_loop", "island", "office_tables", "apartment"}) {
      const auto world = aimbot::sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/" + w + ".sdf");
      maps.push_back({w, inflate(aimbot::sim::occupancy_slice(aimbot::sim::Scene(world, {}), 0.30, 0.05))});
    }
  for (const auto& y : yamls) maps.push_back({std::filesystem::path(y).parent_path().filename().string(), inflate(aimbot::io::read_map(y))});
  const char* env = std::getenv("AIMBOT_DATA_DIR");
  const std::filesystem::path willow = std::filesystem::path(env ? env : AIMBOT_DATA_DIR_DEFAULT) / "maps/willow-2010-02-18-0.10.yaml";
  const bool have_willow = std::filesystem::exists(willow);
  if (have_willow) maps.push_back({"willow", inflate(upsample(aimbot::io::read_map(willow.string()), 2))});
  else std::printf("Willow Garage map not found at %s (set AIMBOT_DATA_DIR): skipped\n", willow.string().c_str());

  std::printf("OMPL %s (%s), budget %d samples (0: %.1f per m2 of valid cells, at least %d), medial fraction %.2f; "
              "%d queries per map, seed %llu\n",
              gp::to_string(tuning.algorithm),
              tuning.algorithm != gp::OmplAlgorithm::kLazyPrmStar ? "planned per query, budget 0 means 500"
              : tuning.reuse_roadmap                              ? "roadmap kept per map"
                                                                  : "roadmap per query",
              options.iteration_budget, tuning.samples_per_m2, tuning.min_samples, tuning.medial_fraction, n,
              static_cast<unsigned long long>(seed));
  Stats all;
  std::vector<std::pair<std::string, Stats>> rows;
  for (const auto& m : maps) {
    auto ompl = gp::make_ompl_planner(options, tuning);
    gp::GlobalPlannerOptions a = options;
    a.kind = gp::PlannerKind::kGridAStar;
    auto astar = gp::make_global_planner(a);
    rows.push_back({m.name, run_map(m, *ompl, *astar, n, seed)});
    all.add(rows.back().second);
    if (m.name == "willow") willow_anchor(m, *ompl, *astar);
  }
  std::printf("\n");
  print_header();
  for (const auto& [name, s] : rows) print_row(name, s);
  print_row("overall", all);
  return 0;
}
