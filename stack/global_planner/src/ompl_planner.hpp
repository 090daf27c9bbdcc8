// The OMPL planner's engine and its tuning knobs (private). The public
// factory uses the default tuning; the benchmark includes this header to
// compare OMPL algorithms and samplers on the same queries.
//
// Default design, chosen by measurement (bench_global_planner --algorithm,
// --per-query-roadmap, --medial, --no-refine):
//  - LazyPRM* (ompl_roadmap.hpp) whose roadmap is built once per costmap and
//    reused by every query while the map is unchanged, as PRM intends. The
//    per-query planners (BIT*, ABIT*, Informed RRT*, LazyPRM* rebuilt per
//    query) spend most of a query building a graph the next query builds
//    again; with reuse a query is two connections and one graph search.
//    RRT-Connect is fast but keeps whichever homotopy class it meets first.
//  - Samples drawn directly from valid cells (no rejection), half of them on
//    narrow passages of the medial axis (map_prep.hpp), so doors get samples
//    in proportion to how hard they are to cross, not to their area.
//  - Exact validity (GridModel::walk), the header's path cost as the OMPL
//    objective with Euclidean cost-to-go, then shortcutting and cost-aware
//    smoothing (path_refine.hpp).
//  - Ended by sample budgets (the roadmap's size, a query's extra samples),
//    the wall-time cap only as a guard; every RNG seeded from the options.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aimbot/stack/global_planner/global_planner.hpp"
#include "planner_common.hpp"

namespace aimbot::stack::global_planner {

enum class OmplAlgorithm { kLazyPrmStar, kBitStar, kAbitStar, kInformedRrtStar, kRrtConnect };
const char* to_string(OmplAlgorithm algorithm);
bool parse_ompl_algorithm(const std::string& name, OmplAlgorithm* out);

struct OmplTuning {
  OmplAlgorithm algorithm = OmplAlgorithm::kLazyPrmStar;
  // kLazyPrmStar: keep the roadmap while the map is unchanged (false: build
  // one per query). Its size when GlobalPlannerOptions::iteration_budget is
  // 0: samples_per_m2 per square metre of valid cells, at least min_samples.
  bool reuse_roadmap = true;
  double samples_per_m2 = 6.0;
  int min_samples = 1000;
  // Extra query samples allowed when start or goal do not join the roadmap,
  // as a fraction of the roadmap's size.
  double query_fraction = 0.25;
  int default_budget = 500;      // the other algorithms: samples per query
  double medial_fraction = 0.5;  // share of samples on narrow passages (0: uniform over valid cells)
  bool refine = true;            // shortcut + cost-aware smoothing after OMPL
  unsigned int batch_size = 100; // BIT* / ABIT* samples per batch
};

class OmplEngine {
 public:
  OmplEngine(const GlobalPlannerOptions& options, const OmplTuning& tuning);
  OmplEngine(OmplEngine&&) noexcept;
  ~OmplEngine();
  PlanStatus search(const GridModel& grid, const MapPrep& prep, const Query& q, std::vector<Eigen::Vector2d>* path_m,
                    std::string* message);

 private:
  struct Roadmap;  // OMPL objects, kept between queries on one map
  bool plan_on_roadmap(const GridModel& grid, const MapPrep& prep, const Query& q, std::vector<Eigen::Vector2d>* raw,
                       bool* capped);
  bool plan_per_query(const GridModel& grid, const MapPrep& prep, const Query& q, std::vector<Eigen::Vector2d>* raw,
                      bool* capped);
  GlobalPlannerOptions options_;
  OmplTuning tuning_;
  std::unique_ptr<Roadmap> roadmap_;
};

std::unique_ptr<GlobalPlanner> make_ompl_planner(const GlobalPlannerOptions& options, const OmplTuning& tuning);

}  // namespace aimbot::stack::global_planner
