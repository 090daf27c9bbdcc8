// A LazyPRM* roadmap that answers many queries on one map (private).
//
// Kavraki, Svestka, Latombe & Overmars, "Probabilistic Roadmaps for Path
// Planning in High-Dimensional Configuration Spaces" (IEEE T-RA 1996): a
// roadmap is built once and reused by every query; here with Bohlin &
// Kavraki's lazy PRM structure ("Path Planning Using Lazy PRM", ICRA 2000)
// and the k* = e (1 + 1/d) log n neighbours of Karaman & Frazzoli's PRM*
// ("Sampling-based Algorithms for Optimal Motion Planning", IJRR 2011).
//
// grow() adds samples from the map's sampler until its condition holds.
// solve() adds the query's start and goal (and, while they stay apart,
// samples of the query's component drawn from a query-seeded sampler until
// its condition holds), searches the roadmap once, publishes the path, then
// removes every milestone it added and restores the component labels: the
// roadmap after a query equals the roadmap before it, so no answer depends
// on the queries that came earlier.
#pragma once

#include <vector>

#include <ompl/geometric/planners/prm/LazyPRMstar.h>

#include "ompl_space.hpp"

namespace aimbot::stack::global_planner {

class QueryRoadmap final : public ompl::geometric::LazyPRMstar {
 public:
  QueryRoadmap(const ob::SpaceInformationPtr& si, OmplContext* ctx);
  ~QueryRoadmap() override;  // frees every milestone's state
  void grow(const ob::PlannerTerminationCondition& ptc);
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;

 private:
  ob::PathPtr search();
  void forget(const std::vector<Vertex>& added);
  OmplContext* ctx_;
};

}  // namespace aimbot::stack::global_planner
