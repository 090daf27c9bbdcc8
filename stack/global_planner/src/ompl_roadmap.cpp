#include "ompl_roadmap.hpp"

#include <map>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Exception.h>

namespace aimbot::stack::global_planner {
namespace {
constexpr double kNearRadius_m = 2.0;
}  // namespace

QueryRoadmap::QueryRoadmap(const ob::SpaceInformationPtr& si, OmplContext* ctx) : ompl::geometric::LazyPRMstar(si), ctx_(ctx) {
  // Edges are checked exactly when added (the cost integral walks the same
  // cells anyway). LazyPRM's lazy check would otherwise leave invalid edges
  // in the graph, whose components would then claim start and goal
  // connected when they are not.
  setConnectionFilter([this](const Vertex& a, const Vertex& b) {
    return ctx_->grid->segment_valid(to_point(stateProperty_[a]), to_point(stateProperty_[b]));
  });
}

// OMPL 1.5's ~LazyPRM() frees no milestone state (only clear() does, through
// freeMemory()): every roadmap leaked its samples, 16 bytes each (found by
// LeakSanitizer, tools/test_sanitizers.sh: 15001 states in
// test_global_planner).
QueryRoadmap::~QueryRoadmap() { freeMemory(); }

void QueryRoadmap::grow(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  ob::State* work = si_->allocState();
  while (!ptc) {
    ++iterations_;
    sampler_->sampleUniform(work);
    addMilestone(si_->cloneState(work));
  }
  si_->freeState(work);
}

ob::PathPtr QueryRoadmap::search() {
  // One A* over the roadmap (constructSolution). Every vertex and edge was
  // checked on insertion, so it succeeds whenever the labels say start and
  // goal share a component; the catch only guards OMPL's own failure mode.
  std::pair<std::size_t, std::size_t> pair;
  if (solutionComponent(&pair) == -1) return nullptr;
  try {
    return constructSolution(startM_[pair.first], goalM_[pair.second]);
  } catch (const ompl::Exception&) {
    return nullptr;
  }
}

void QueryRoadmap::forget(const std::vector<Vertex>& added) {
  for (auto it = added.rbegin(); it != added.rend(); ++it) {
    nn_->remove(*it);
    si_->freeState(stateProperty_[*it]);
    boost::clear_vertex(*it, g_);
    boost::remove_vertex(*it, g_);
  }
  startM_.clear();
  goalM_.clear();
}

ob::PlannerStatus QueryRoadmap::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  std::vector<std::pair<Vertex, unsigned long>> labels;
  for (const Vertex v : boost::make_iterator_range(boost::vertices(g_))) labels.emplace_back(v, vertexComponentProperty_[v]);
  const auto sizes = componentSize_;
  const auto count = componentCount_;

  std::vector<Vertex> added;
  if (const ob::State* s = pis_.nextStart()) added.push_back(startM_.emplace_back(addMilestone(si_->cloneState(s))));
  if (const ob::State* g = pis_.nextGoal()) added.push_back(goalM_.emplace_back(addMilestone(si_->cloneState(g))));
  ob::PathPtr path = startM_.empty() || goalM_.empty() ? nullptr : search();
  if (!path && !startM_.empty() && !goalM_.empty()) {
    // Most often the start or the goal sits in a pocket the roadmap does not
    // reach, so two of every three extra samples fall near them.
    ompl::RNG rng(derive_seed(ctx_->seed, 1));
    ob::State* work = si_->allocState();
    for (int k = 0; !path && !ptc; ++k) {
      const Eigen::Vector2d p = k % 3 == 0   ? CellSampler::draw_near(*ctx_, rng, ctx_->start_m, kNearRadius_m)
                                : k % 3 == 1 ? CellSampler::draw_near(*ctx_, rng, ctx_->goal_m, kNearRadius_m)
                                             : CellSampler::draw(*ctx_, rng, ctx_->component);
      set_point(work, p);
      added.push_back(addMilestone(si_->cloneState(work)));
      path = search();
    }
    si_->freeState(work);
  }
  if (path) {
    ob::PlannerSolution solution(path);  // the path holds copies of the states
    solution.setPlannerName(getName());
    pdef_->addSolutionPath(solution);
  }
  forget(added);
  for (const auto& [v, label] : labels) vertexComponentProperty_[v] = label;
  componentSize_ = sizes;
  componentCount_ = count;
  return path ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
}

}  // namespace aimbot::stack::global_planner
