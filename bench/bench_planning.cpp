// Scan planning benchmark: the original robot's goal-generation tests (maps
// at 0.025 m/pixel, 100 runs each, min/mean/max on one core), the tour
// lengths of every ordering, ours against the exact optimum, and the Willow
// Garage map with an image of the plan. Prints tables; exits 1 when a target
// is missed (<= 20 ms reference, <= 50 ms large map, ours within 1 % of the
// exact optimum, ours never longer than brute-force DGSP).
//
// usage: bench_planning [--runs N] [--tour-maps N] [--out DIR] [--timing-only]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "aimbot/hal/xoshiro.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "plan_command.hpp"
#include "planning_maps.hpp"

namespace pl = aimbot::stack::planning;
using Clock = std::chrono::steady_clock;

namespace {

struct Case {
  const char* name;
  double width_m, height_m, median_m, block_m, min_wall_m, max_wall_m;
};

struct Stats {
  double min = 1e30, max = 0, sum = 0;
  int n = 0;
  void add(double x) { min = std::min(min, x), max = std::max(max, x), sum += x, ++n; }
  double mean() const { return n ? sum / n : 0; }
};

pl::ScanPlanConfig band_config(const Case& c) {
  pl::ScanPlanConfig cfg;
  cfg.goal_method = pl::GoalMethod::kBand;
  cfg.filter.median_filter_m = c.median_m;
  cfg.band = {c.min_wall_m, c.max_wall_m, c.block_m, c.block_m, 0.884};
  return cfg;
}

// Reachable goals and their path-length matrix for one map.
pl::DistanceMatrix tour_instance(const aimbot::hal::OccupancyGrid& grid, const pl::ScanPlanConfig& cfg,
                                 std::vector<Eigen::Vector2d>* goals_out) {
  const pl::PreparedMap map = pl::prepare_map(grid, cfg.filter);
  const auto goals = pl::generate_band_goals(map, cfg.band);
  const pl::CoverageGrid g = pl::make_coverage_grid(map, cfg.coverage_resolution_m, cfg.robot_radius_m + cfg.inflation_margin_m, std::nullopt);
  pl::DistanceMatrix all = pl::path_distances(g, goals);
  // Keep the goals in the reachable component: path_distances snaps only to
  // reachable cells, so the others are at +inf from everything.
  std::vector<int> keep;
  for (std::size_t i = 0; i < goals.size(); ++i)
    for (std::size_t j = 0; j < goals.size(); ++j)
      if (j != i && std::isfinite(all[i][j])) { keep.push_back(static_cast<int>(i)); break; }
  pl::DistanceMatrix d(keep.size(), std::vector<double>(keep.size()));
  for (std::size_t i = 0; i < keep.size(); ++i)
    for (std::size_t j = 0; j < keep.size(); ++j) d[i][j] = all[static_cast<std::size_t>(keep[i])][static_cast<std::size_t>(keep[j])];
  if (goals_out)
    for (int k : keep) goals_out->push_back(goals[static_cast<std::size_t>(k)]);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 100, tour_maps = 20;
  bool timing_only = false;
  std::string out = "bench_planning_out";
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--timing-only")) timing_only = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tour-maps")) tour_maps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
  }
  std::filesystem::create_directories(out);
  bool ok = true;
  const double res = 0.025;
  const Case cases[] = {
      {"reference 12.5x30 m", 12.5, 30, 0.5, 0.625, 0.8, 0.85},
      {"small map 6.25x15 m", 6.25, 15, 0.5, 0.625, 0.8, 0.85},
      {"large map 18.75x45 m", 18.75, 45, 0.5, 0.625, 0.8, 0.85},
      {"median 0.25 m", 12.5, 30, 0.25, 0.625, 0.8, 0.85},
      {"median 1.0 m", 12.5, 30, 1.0, 0.625, 0.8, 0.85},
      {"blocks 0.25 m", 12.5, 30, 0.5, 0.25, 0.8, 0.85},
      {"blocks 1.25 m", 12.5, 30, 0.5, 1.25, 0.8, 0.85},
      {"wall distance 0.4-0.45 m", 12.5, 30, 0.5, 0.625, 0.4, 0.45},
      {"reference (again)", 12.5, 30, 0.5, 0.625, 0.8, 0.85},
  };
  std::printf("Goal generation (MPGG: crop, median, binarize, EDT, band, blocks, spacing), %d runs, one core, ms\n", runs);
  std::printf("%-26s %8s %8s %8s %6s   original (1.4 GHz)\n", "case", "min", "mean", "max", "goals");
  const char* original[] = {"0.96-1.11 s, mean 1.06 s", "0.077 s", "2.24 s", "", "", "2.48 s", "0.51 s", "", "(order effects)"};
  int ci = 0;
  for (const Case& c : cases) {
    const auto grid = aimbot::bench::office_map(c.width_m, c.height_m, res, 1);
    const pl::ScanPlanConfig cfg = band_config(c);
    Stats st;
    std::size_t goals = 0;
    pl::generate_band_goals(pl::prepare_map(grid, cfg.filter), cfg.band);  // warm-up (allocator, caches)
    pl::PreparedMap map;  // reused across runs, as a robot replanning would
    for (int r = 0; r < runs; ++r) {
      const auto t0 = Clock::now();
      pl::prepare_map(grid, cfg.filter, map);
      goals = pl::generate_band_goals(map, cfg.band).size();
      st.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::printf("%-26s %8.2f %8.2f %8.2f %6zu   %s\n", c.name, st.min, st.mean(), st.max, goals, original[ci]);
    if (ci == 0 && st.mean() > 20.0) ok = false, std::printf("  MISSED: reference mean > 20 ms\n");
    if (ci == 2 && st.mean() > 50.0) ok = false, std::printf("  MISSED: large map mean > 50 ms\n");
    ++ci;
  }

  if (timing_only) return ok ? 0 : 1;
  // Goals by field of view vs MPGG, on the reference map: goal count and the
  // planner's predicted 2D wall coverage (full plan: tour and shots).
  std::printf("\nGoal methods on the reference map (seed 1): goals, predicted 2D wall coverage, planning time\n");
  {
    const auto grid = aimbot::bench::office_map(12.5, 30, res, 1);
    for (const pl::GoalMethod m : {pl::GoalMethod::kBand, pl::GoalMethod::kCoverage}) {
      pl::ScanPlanConfig cfg = band_config(cases[0]);
      cfg.goal_method = m;
      const auto t0 = Clock::now();
      const pl::ScanPlan p = pl::plan_scan(grid, cfg);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      std::printf("  %-9s %4zu goals, coverage %.3f (%d of %d coverable wall cells), tour %.1f m, %.2f s (goals %.3f s)\n",
                  m == pl::GoalMethod::kBand ? "MPGG" : "coverage", p.goals.size(), p.predicted_coverage_2d, p.covered_walls,
                  p.coverable_walls, p.tour_length_m, s, p.goal_generation_s);
      aimbot::io::write_file_atomic(out + (m == pl::GoalMethod::kBand ? "/reference_band.png" : "/reference_coverage.png"),
                                    aimbot::tools::render_plan_png(grid, p, std::nullopt));
    }
  }

  // Tours: MPGG goals of the reference case on tour_maps seeded maps.
  std::printf("\nTour lengths over %d reference maps (seeds 1..%d), MPGG goals, path lengths on the 0.1 m grid, m (min / mean / max)\n",
              tour_maps, tour_maps);
  const char* names[] = {"MST walk", "Prim", "DGSP", "brute-force DGSP", "ours (2-opt + Or-opt)"};
  Stats len[5], goals_st, time_ours;
  int ours_longer = 0;
  for (int s = 1; s <= tour_maps; ++s) {
    const auto grid = aimbot::bench::office_map(12.5, 30, res, static_cast<std::uint64_t>(s));
    const pl::DistanceMatrix d = tour_instance(grid, band_config(cases[0]), nullptr);
    goals_st.add(static_cast<double>(d.size()));
    const auto t0 = Clock::now();
    const pl::Order ours = pl::best_path(d, -1);
    time_ours.add(std::chrono::duration<double>(Clock::now() - t0).count());
    const double l[5] = {pl::path_length(d, pl::mst_walk(d, -1)), pl::path_length(d, pl::prim_order(d, -1)),
                         pl::path_length(d, pl::dgsp(d, -1)), pl::path_length(d, pl::brute_force_dgsp(d, -1)),
                         pl::path_length(d, ours)};
    for (int k = 0; k < 5; ++k) len[k].add(l[k]);
    if (l[4] > l[3] + 1e-9) ++ours_longer;
  }
  for (int k = 0; k < 5; ++k) std::printf("  %-22s %7.1f %7.1f %7.1f\n", names[k], len[k].min, len[k].mean(), len[k].max);
  std::printf("  goals per map %.0f-%.0f (mean %.1f); ours takes %.2f s mean; ours longer than brute-force DGSP on %d of %d maps\n",
              goals_st.min, goals_st.max, goals_st.mean(), time_ours.mean(), ours_longer, tour_maps);
  std::printf("  original robot (its map): MST 164 m, Prim 137 m, DGSP 95.8 m (89.3-102.4), brute-force DGSP 89.3 m\n");
  if (ours_longer) ok = false, std::printf("  MISSED: ours longer than brute-force DGSP\n");

  // Exact optimum where the DP runs: random 13-goal subsets of those maps.
  std::printf("\nOurs (the local search used beyond 13 goals) vs the exact Held-Karp optimum, 13-goal subsets\n");
  Stats gap_ls, gap_bf;
  int worst_over = 0, subsets = 0;
  aimbot::hal::Xoshiro256 rng(42);
  for (int s = 1; s <= tour_maps; ++s) {
    const auto grid = aimbot::bench::office_map(12.5, 30, res, static_cast<std::uint64_t>(s));
    const pl::DistanceMatrix d = tour_instance(grid, band_config(cases[0]), nullptr);
    if (d.size() < 13) continue;
    for (int k = 0; k < 5; ++k) {
      std::vector<int> idx(d.size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
      for (std::size_t i = 0; i < 13; ++i) std::swap(idx[i], idx[i + rng.below(idx.size() - i)]);
      pl::DistanceMatrix sub(13, std::vector<double>(13));
      for (int i = 0; i < 13; ++i)
        for (int j = 0; j < 13; ++j) sub[i][j] = d[static_cast<std::size_t>(idx[i])][static_cast<std::size_t>(idx[j])];
      const double opt = pl::path_length(sub, pl::exact_path(sub, -1));
      const double ls = pl::path_length(sub, pl::local_search_path(sub, -1));
      const double bf = pl::path_length(sub, pl::brute_force_dgsp(sub, -1));
      gap_ls.add(100.0 * (ls / opt - 1.0));
      gap_bf.add(100.0 * (bf / opt - 1.0));
      worst_over += ls > 1.01 * opt;
      ++subsets;
    }
  }
  std::printf("  %d subsets: ours +%.3f %% mean, +%.3f %% max over the optimum; brute-force DGSP +%.2f %% mean, +%.2f %% max\n",
              subsets, gap_ls.mean(), gap_ls.max, gap_bf.mean(), gap_bf.max);
  std::printf("  (the planner itself runs the exact DP whenever there are <= 13 goals)\n");
  if (worst_over) ok = false, std::printf("  MISSED: ours > 1 %% above the optimum on %d subsets\n", worst_over);

  // The real Willow Garage map.
  const char* env = std::getenv("AIMBOT_DATA_DIR");
  const std::string data = env && *env ? env : AIMBOT_DATA_DIR_DEFAULT;
  const std::string willow = data + "/maps/willow-2010-02-18-0.10.yaml";
  std::printf("\nWillow Garage map (%s)\n", willow.c_str());
  if (!std::filesystem::exists(willow)) {
    std::printf("  skipped: not found (set AIMBOT_DATA_DIR)\n");
  } else {
    const auto grid = aimbot::io::read_map(willow);
    for (const pl::GoalMethod m : {pl::GoalMethod::kBand, pl::GoalMethod::kCoverage}) {
      pl::ScanPlanConfig cfg;
      cfg.goal_method = m;
      const auto t0 = Clock::now();
      const pl::ScanPlan p = pl::plan_scan(grid, cfg);
      const double s = std::chrono::duration<double>(Clock::now() - t0).count();
      std::printf("  %-9s %s: %zu goals, tour %.1f m, coverage %.3f, %d unreachable islands; %.2f s (goals %.3f, distances %.3f, tour %.3f, angles %.3f)\n",
                  m == pl::GoalMethod::kBand ? "MPGG" : "coverage", pl::to_string(p.status), p.goals.size(), p.tour_length_m,
                  p.predicted_coverage_2d, p.unreachable_islands, s, p.goal_generation_s, p.distances_s, p.tour_s, p.angles_s);
      for (const auto& o : p.orderings) std::printf("      %-18s %8.1f m\n", o.name.c_str(), o.length_m);
      const std::string png = out + (m == pl::GoalMethod::kBand ? "/willow_band.png" : "/willow_coverage.png");
      aimbot::io::write_file_atomic(png, aimbot::tools::render_plan_png(grid, p, std::nullopt));
      aimbot::io::write_file_atomic(png.substr(0, png.size() - 4) + ".json", aimbot::tools::plan_json(p, willow));
      std::printf("      wrote %s\n", png.c_str());
    }
  }
  std::printf("\n%s\n", ok ? "all targets met" : "SOME TARGETS MISSED");
  return ok ? 0 : 1;
}
