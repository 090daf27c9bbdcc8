#include "ompl_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

namespace aimbot::stack::global_planner {

std::uint32_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z ^ (z >> 32)) | 1u;  // never 0: OMPL treats seed 0 specially
}

CellSampler::CellSampler(const ob::StateSpace* space, OmplContext* ctx, bool query_component_only, std::uint32_t seed)
    : ob::StateSampler(space), ctx_(ctx), query_component_only_(query_component_only) {
  rng_.setLocalSeed(seed);
}

Eigen::Vector2d CellSampler::draw(OmplContext& ctx, ompl::RNG& rng, std::int32_t k) {
  ++ctx.samples_drawn;
  const MapPrep& p = *ctx.prep;
  const bool all = k == MapPrep::kNoComponent;
  const std::size_t m0 = all ? 0 : p.medial_begin[k], m1 = all ? p.medial.size() : p.medial_begin[k + 1];
  const std::size_t c0 = all ? 0 : p.begin[k], c1 = all ? p.cells.size() : p.begin[k + 1];
  std::uint32_t cell;
  if (m1 > m0 && rng.uniform01() < ctx.medial_fraction) {
    const double lo = m0 > 0 ? p.medial_cdf[m0 - 1] : 0.0, hi = p.medial_cdf[m1 - 1];
    const auto first = p.medial_cdf.begin() + static_cast<std::ptrdiff_t>(m0);
    const auto last = p.medial_cdf.begin() + static_cast<std::ptrdiff_t>(m1);
    const auto it = std::min(std::upper_bound(first, last, rng.uniformReal(lo, hi)), last - 1);
    cell = p.medial[static_cast<std::size_t>(it - p.medial_cdf.begin())];
  } else {
    cell = p.cells[c0 + static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(c1 - c0) - 1))];
  }
  const auto& f = ctx.grid->frame();
  const int col = static_cast<int>(cell % f.width), row = static_cast<int>(cell / f.width);
  return f.origin_m + Eigen::Vector2d(col + rng.uniform01(), row + rng.uniform01()) * f.resolution_m;
}

Eigen::Vector2d CellSampler::draw_near(OmplContext& ctx, ompl::RNG& rng, const Eigen::Vector2d& centre_m, double radius_m) {
  for (int i = 0; i < 64; ++i) {
    const double r = radius_m * std::sqrt(rng.uniform01()), t = rng.uniformReal(0.0, 2.0 * M_PI);
    const Eigen::Vector2d p = centre_m + r * Eigen::Vector2d(std::cos(t), std::sin(t));
    const Eigen::Vector2i c = ctx.grid->cell_of(p);
    if (ctx.grid->contains(c) && ctx.prep->component_of(ctx.grid->index(c.x(), c.y())) == ctx.component) {
      ++ctx.samples_drawn;
      return p;
    }
  }
  return draw(ctx, rng, ctx.component);
}

void CellSampler::sampleUniform(ob::State* state) {
  set_point(state, draw(*ctx_, rng_, query_component_only_ ? ctx_->component : MapPrep::kNoComponent));
}

void CellSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  ++ctx_->samples_drawn;
  const Eigen::Vector2d c = to_point(near);
  set_point(state, c + Eigen::Vector2d(rng_.uniformReal(-distance, distance), rng_.uniformReal(-distance, distance)));
  space_->enforceBounds(state);
}

void CellSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  ++ctx_->samples_drawn;
  const Eigen::Vector2d c = to_point(mean);
  set_point(state, c + Eigen::Vector2d(rng_.gaussian(0.0, std_dev), rng_.gaussian(0.0, std_dev)));
  space_->enforceBounds(state);
}

CellInformedSampler::CellInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls, OmplContext* ctx)
    : ob::InformedSampler(pdef, max_calls), ctx_(ctx), rng_(derive_seed(ctx->seed, ctx->samplers_made++)) {}

double CellInformedSampler::ellipse_area(double cost) const {
  if (!std::isfinite(cost)) return std::numeric_limits<double>::infinity();
  const double a = 0.5 * cost, c = 0.5 * (ctx_->goal_m - ctx_->start_m).norm();
  return a > c ? M_PI * a * std::sqrt(a * a - c * c) : 0.0;
}

double CellInformedSampler::getInformedMeasure(const ob::Cost& current_cost) const {
  const double res = ctx_->grid->resolution_m();
  const double component_area = double(ctx_->prep->component_size(ctx_->component)) * res * res;
  return std::min(component_area, ellipse_area(current_cost.value()));
}

bool CellInformedSampler::in_band(const Eigen::Vector2d& p, double min_cost, double max_cost) const {
  const double s = (p - ctx_->start_m).norm() + (p - ctx_->goal_m).norm();
  return s < max_cost && s >= min_cost;
}

bool CellInformedSampler::sampleUniform(ob::State* state, const ob::Cost& max_cost) {
  return sampleUniform(state, ob::Cost(0.0), max_cost);
}

bool CellInformedSampler::sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) {
  const double lo = min_cost.value(), hi = max_cost.value();
  const double res = ctx_->grid->resolution_m();
  const double component_area = double(ctx_->prep->component_size(ctx_->component)) * res * res;
  constexpr int kTries = 2000;
  if (ellipse_area(hi) < 0.25 * component_area) {
    // Uniform in the ellipse (a disc point stretched and turned), kept when
    // valid and in the query's component.
    const double a = 0.5 * hi, c = 0.5 * (ctx_->goal_m - ctx_->start_m).norm(), b = std::sqrt(a * a - c * c);
    const Eigen::Vector2d centre = 0.5 * (ctx_->start_m + ctx_->goal_m);
    const Eigen::Vector2d u = c > 0 ? Eigen::Vector2d((ctx_->goal_m - ctx_->start_m) / (2 * c)) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d v(-u.y(), u.x());
    for (int i = 0; i < kTries; ++i) {
      ++ctx_->samples_drawn;
      const double r = std::sqrt(rng_.uniform01()), t = rng_.uniformReal(0.0, 2.0 * M_PI);
      const Eigen::Vector2d p = centre + u * (a * r * std::cos(t)) + v * (b * r * std::sin(t));
      const Eigen::Vector2i cell = ctx_->grid->cell_of(p);
      if (!ctx_->grid->contains(cell)) continue;
      if (ctx_->prep->component_of(ctx_->grid->index(cell.x(), cell.y())) != ctx_->component) continue;
      if (!in_band(p, lo, hi)) continue;
      set_point(state, p);
      return true;
    }
  } else {
    for (int i = 0; i < kTries; ++i) {
      const Eigen::Vector2d p = CellSampler::draw(*ctx_, rng_, ctx_->component);
      if (!in_band(p, lo, hi)) continue;
      set_point(state, p);
      return true;
    }
  }
  // Give up on the band but still return a valid state of the component.
  set_point(state, CellSampler::draw(*ctx_, rng_, ctx_->component));
  return true;
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return ctx_->grid->segment_valid(to_point(s1), to_point(s2));
}

bool GridMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& last_valid) const {
  const Eigen::Vector2d a = to_point(s1), b = to_point(s2);
  const double length_m = (b - a).norm();
  double travelled_m = 0.0;
  const GridModel& grid = *ctx_->grid;
  const bool ok = grid.walk(a, b, [&](int col, int row, double l) {
    if (!grid.cell_valid(col, row)) return false;
    travelled_m += l;
    return true;
  });
  if (ok) return true;
  // Back off a little from the first invalid cell's boundary so the last
  // valid state lies strictly inside a valid cell.
  const double t = length_m > 0 ? std::max(0.0, (travelled_m - 1e-6) / length_m) : 0.0;
  if (last_valid.first) set_point(last_valid.first, a + t * (b - a));
  last_valid.second = t;
  return false;
}

GridCostObjective::GridCostObjective(const ob::SpaceInformationPtr& si, OmplContext* ctx)
    : ob::OptimizationObjective(si), ctx_(ctx) {
  description_ = "grid path cost";
  setCostToGoHeuristic(&ob::goalRegionCostToGo);
}

ob::Cost GridCostObjective::stateCost(const ob::State* s) const {
  const Eigen::Vector2i c = ctx_->grid->cell_of(to_point(s));
  if (!ctx_->grid->contains(c)) return infiniteCost();
  return ob::Cost(ctx_->grid->multiplier(ctx_->grid->index(c.x(), c.y())));
}

ob::Cost GridCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(ctx_->grid->segment_cost(to_point(s1), to_point(s2)));
}

ob::Cost GridCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((to_point(s1) - to_point(s2)).norm());
}

ob::InformedSamplerPtr GridCostObjective::allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                                    unsigned int max_calls) const {
  return std::make_shared<CellInformedSampler>(pdef, max_calls, ctx_);
}

}  // namespace aimbot::stack::global_planner
