#include "ompl_planner.hpp"

#include <exception>
#include <mutex>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_algorithms.hpp"
#include "ompl_roadmap.hpp"
#include "ompl_space.hpp"
#include "path_refine.hpp"

namespace aimbot::stack::global_planner {
namespace {

// OMPL's process-wide settings, once, before the first planner exists.
// RNG::setSeed only seeds the generator that hands out seeds to RNG
// instances created later, and OMPL honours it only before the first RNG is
// constructed (once per process). So it cannot make one query reproducible
// by itself: the next query's RNGs would get the next seeds of the sequence.
// Every RNG whose draws shape our result is therefore re-seeded from
// GlobalPlannerOptions::seed (setLocalSeed; see OmplContext), and the
// process-wide seed is fixed only so nothing else varies between runs.
void init_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(1);
  });
}

// The R^2 space bounded by the costmap, with the grid's validity checker and
// exact motion validator; samples come from the cell sampler.
ob::SpaceInformationPtr make_space(const GridModel& grid, OmplContext* ctx, bool roadmap) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  const auto& f = grid.frame();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, f.origin_m.x());
  bounds.setLow(1, f.origin_m.y());
  bounds.setHigh(0, f.origin_m.x() + f.width * f.resolution_m);
  bounds.setHigh(1, f.origin_m.y() + f.height * f.resolution_m);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([ctx, roadmap](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    // The roadmap's sampler covers every component with the map's stream 0;
    // per-query planners' samplers the query's component, streams from 2.
    if (roadmap) return std::make_shared<CellSampler>(s, ctx, false, derive_seed(ctx->seed, 0));
    return std::make_shared<CellSampler>(s, ctx, true, derive_seed(ctx->seed, 2 + ctx->samplers_made++));
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GridValidityChecker>(si, ctx));
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si, ctx));
  si->setup();
  return si;
}

ob::ProblemDefinitionPtr make_problem(const ob::SpaceInformationPtr& si, const Query& q, const ob::OptimizationObjectivePtr& objective) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  set_point(start.get(), q.start_m);
  set_point(goal.get(), q.goal_m);
  pdef->setStartAndGoalStates(start, goal, 1e-9);
  pdef->setOptimizationObjective(objective);
  return pdef;
}

void point_at(OmplContext& ctx, const GridModel& grid, const MapPrep& prep, const Query& q) {
  ctx.grid = &grid;
  ctx.prep = &prep;
  ctx.component = q.component;
  ctx.start_m = q.start_m;
  ctx.goal_m = q.goal_m;
  ctx.deadline = q.deadline;
}

std::vector<Eigen::Vector2d> points_of(const ob::ProblemDefinitionPtr& pdef, const Query& q) {
  const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  std::vector<Eigen::Vector2d> raw;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) raw.push_back(to_point(path->getState(i)));
  raw.front() = q.start_m;
  raw.back() = q.goal_m;
  return raw;
}

}  // namespace

struct OmplEngine::Roadmap {
  std::uint64_t generation = 0;
  bool complete = false;
  OmplContext ctx;  // its address is held by the OMPL objects below
  ob::SpaceInformationPtr si;
  ob::OptimizationObjectivePtr objective;
  std::shared_ptr<QueryRoadmap> planner;
};

OmplEngine::OmplEngine(const GlobalPlannerOptions& options, const OmplTuning& tuning) : options_(options), tuning_(tuning) {}
OmplEngine::OmplEngine(OmplEngine&&) noexcept = default;
OmplEngine::~OmplEngine() = default;

bool OmplEngine::plan_on_roadmap(const GridModel& grid, const MapPrep& prep, const Query& q,
                                 std::vector<Eigen::Vector2d>* raw, bool* capped) {
  if (!roadmap_ || roadmap_->generation != prep.generation || !tuning_.reuse_roadmap) {
    roadmap_ = std::make_unique<Roadmap>();
    Roadmap& r = *roadmap_;
    r.generation = prep.generation;
    r.ctx.medial_fraction = tuning_.medial_fraction;
    r.ctx.seed = options_.seed;
    const double area_m2 = double(prep.cells.size()) * grid.resolution_m() * grid.resolution_m();
    r.ctx.sample_budget = static_cast<std::uint64_t>(
        options_.iteration_budget > 0 ? options_.iteration_budget
                                      : std::max<double>(tuning_.min_samples, tuning_.samples_per_m2 * area_m2));
    point_at(r.ctx, grid, prep, q);
    r.si = make_space(grid, &r.ctx, true);
    r.objective = std::make_shared<GridCostObjective>(r.si, &r.ctx);
    r.planner = std::make_shared<QueryRoadmap>(r.si, &r.ctx);
  }
  Roadmap& r = *roadmap_;
  point_at(r.ctx, grid, prep, q);
  r.planner->setProblemDefinition(make_problem(r.si, q, r.objective));
  // Budgets (samples drawn) end a normal query, so the answer is the same on
  // any machine; the wall-time cap only guards against a pathological one.
  // An interrupted roadmap is completed by later queries with the same
  // sample stream, so it ends up the same.
  const auto over = [&] { return std::chrono::steady_clock::now() > q.deadline ? (*capped = true) : false; };
  if (!r.complete) {
    r.planner->grow(ob::PlannerTerminationCondition([&] { return r.ctx.samples_drawn >= r.ctx.sample_budget || over(); }));
    r.complete = r.ctx.samples_drawn >= r.ctx.sample_budget;
  }
  const std::uint64_t before = r.ctx.samples_drawn;
  const auto extra = static_cast<std::uint64_t>(tuning_.query_fraction * double(r.ctx.sample_budget));
  const ob::PlannerTerminationCondition ptc([&] { return r.ctx.samples_drawn - before >= extra || over(); });
  r.planner->solve(ptc);
  r.ctx.samples_drawn = before;  // query samples are not the roadmap's
  const auto pdef = r.planner->getProblemDefinition();
  if (!pdef->hasExactSolution()) return false;
  *raw = points_of(pdef, q);
  return true;
}

bool OmplEngine::plan_per_query(const GridModel& grid, const MapPrep& prep, const Query& q,
                                std::vector<Eigen::Vector2d>* raw, bool* capped) {
  OmplContext ctx;
  point_at(ctx, grid, prep, q);
  ctx.medial_fraction = tuning_.medial_fraction;
  ctx.seed = options_.seed;
  ctx.sample_budget = static_cast<std::uint64_t>(options_.iteration_budget > 0 ? options_.iteration_budget
                                                                               : tuning_.default_budget);
  const ob::SpaceInformationPtr si = make_space(grid, &ctx, false);
  const auto objective = std::make_shared<GridCostObjective>(si, &ctx);
  const auto pdef = make_problem(si, q, objective);
  ob::PlannerPtr planner = make_ompl_algorithm(tuning_, si, ctx);
  planner->setProblemDefinition(pdef);
  planner->setup();
  planner->solve(ob::PlannerTerminationCondition([&] {
    if (ctx.samples_drawn >= ctx.sample_budget) return true;
    return std::chrono::steady_clock::now() > q.deadline ? (*capped = true) : false;
  }));
  if (!pdef->hasExactSolution()) return false;
  *raw = points_of(pdef, q);
  return true;
}

PlanStatus OmplEngine::search(const GridModel& grid, const MapPrep& prep, const Query& q,
                              std::vector<Eigen::Vector2d>* path_m, std::string* message) {
  init_ompl_once();
  // The straight segment is the optimum when it is valid and every cell on it
  // costs the minimum (cost per metre 1, the Euclidean lower bound).
  if (grid.segment_cost(q.start_m, q.goal_m) <= (q.goal_m - q.start_m).norm() * (1.0 + 1e-12)) {
    *path_m = {q.start_m, q.goal_m};
    *message = "straight line (optimal)";
    return PlanStatus::kOk;
  }
  bool capped = false, found = false;
  std::vector<Eigen::Vector2d> raw;
  try {
    found = tuning_.algorithm == OmplAlgorithm::kLazyPrmStar ? plan_on_roadmap(grid, prep, q, &raw, &capped)
                                                             : plan_per_query(grid, prep, q, &raw, &capped);
  } catch (const std::exception& e) {  // typed statuses only, never an exception (header's contract)
    roadmap_.reset();
    *message = std::string("OMPL failed: ") + e.what();
    return PlanStatus::kTimeout;
  }
  if (!found) {
    *message = capped ? "OMPL: wall-time cap reached without a path" : "OMPL: iteration budget exhausted without a path";
    return PlanStatus::kTimeout;
  }
  *path_m = tuning_.refine ? refine(grid, raw) : raw;
  if (capped) *message = "OMPL: wall-time cap reached; best path so far";
  return PlanStatus::kOk;
}

std::unique_ptr<GlobalPlanner> make_ompl_planner(const GlobalPlannerOptions& options, const OmplTuning& tuning) {
  return std::make_unique<CheckedPlanner<OmplEngine>>(options, OmplEngine(options, tuning));
}

}  // namespace aimbot::stack::global_planner
