// OMPL's view of the grid (private: OMPL types never leave this module's
// .cpp files and private headers). An OmplContext (one per roadmap, or per
// query for the per-query planners) carries what the samplers, the validity
// checker, the motion validator and the objective share; every random draw
// comes from RNGs seeded from GlobalPlannerOptions::seed, never from OMPL's
// process-wide seed sequence.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "map_prep.hpp"

namespace aimbot::stack::global_planner {

namespace ob = ompl::base;

struct OmplContext {
  const GridModel* grid = nullptr;  // the current query's (re-pointed every query)
  const MapPrep* prep = nullptr;
  std::int32_t component = MapPrep::kNoComponent;  // the query's
  Eigen::Vector2d start_m, goal_m;
  double medial_fraction = 0.5;  // share of samples drawn on the medial axis
  std::uint64_t seed = 1;
  std::uint64_t samplers_made = 0;  // each sampler gets its own derived seed
  std::uint64_t samples_drawn = 0;  // the iteration budget counts these
  std::uint64_t sample_budget = 0;
  std::chrono::steady_clock::time_point deadline;
};

// splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014): independent 32-bit seeds from (seed, stream).
std::uint32_t derive_seed(std::uint64_t seed, std::uint64_t stream);

inline Eigen::Vector2d to_point(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}
inline void set_point(ob::State* s, const Eigen::Vector2d& p) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p.x();
  v->values[1] = p.y();
}

// Draws valid states directly: a valid cell (uniformly, or with probability
// medial_fraction a narrow-passage cell of the medial axis, weighted by
// 1 / clearance), then a uniform point inside it. No rejection, so narrow
// passages get their share. Cells of every component (a map's roadmap) or
// of the query's component only.
class CellSampler : public ob::StateSampler {
 public:
  CellSampler(const ob::StateSpace* space, OmplContext* ctx, bool query_component_only, std::uint32_t seed);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override;
  // One draw from component k (kNoComponent: all), for the informed sampler too.
  static Eigen::Vector2d draw(OmplContext& ctx, ompl::RNG& rng, std::int32_t k);
  // A valid point of the query's component within radius_m of centre_m
  // (uniform in the disc, by rejection; a component draw after many misses).
  static Eigen::Vector2d draw_near(OmplContext& ctx, ompl::RNG& rng, const Eigen::Vector2d& centre_m, double radius_m);

 private:
  OmplContext* ctx_;
  bool query_component_only_;
};

// Informed sampling (Gammell, Srinivasa & Barfoot, "Informed RRT*", IROS
// 2014) for this objective: the cost per metre is >= 1, so every state on a
// path cheaper than c lies in the ellipse |x - start| + |x - goal| < c. Draws
// from the component's cells and keeps those in the ellipse, or, when the
// ellipse is much smaller than the component, draws in the ellipse and keeps
// valid states of the component.
class CellInformedSampler : public ob::InformedSampler {
 public:
  CellInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls, OmplContext* ctx);
  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override;
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ob::Cost& current_cost) const override;

 private:
  double ellipse_area(double cost) const;
  bool in_band(const Eigen::Vector2d& p, double min_cost, double max_cost) const;
  OmplContext* ctx_;
  ompl::RNG rng_;
};

class GridValidityChecker : public ob::StateValidityChecker {
 public:
  GridValidityChecker(const ob::SpaceInformationPtr& si, const OmplContext* ctx) : ob::StateValidityChecker(si), ctx_(ctx) {}
  bool isValid(const ob::State* state) const override { return ctx_->grid->point_valid(to_point(state)); }

 private:
  const OmplContext* ctx_;
};

// Exact: a motion is valid iff every cell the segment touches is valid
// (GridModel::walk), so there are no gaps between checked points.
class GridMotionValidator : public ob::MotionValidator {
 public:
  GridMotionValidator(const ob::SpaceInformationPtr& si, const OmplContext* ctx) : ob::MotionValidator(si), ctx_(ctx) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override;

 private:
  const OmplContext* ctx_;
};

// The header's path cost: the integral of the per-metre multiplier along a
// motion; the cost-to-go and motion heuristics are Euclidean distances
// (admissible: the multiplier is >= 1).
class GridCostObjective : public ob::OptimizationObjective {
 public:
  GridCostObjective(const ob::SpaceInformationPtr& si, OmplContext* ctx);
  // The per-metre multiplier of the state's cell (what a metre here costs).
  ob::Cost stateCost(const ob::State* s) const override;
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override;
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override;
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override;

 private:
  OmplContext* ctx_;
};

}  // namespace aimbot::stack::global_planner
