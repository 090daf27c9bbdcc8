// Which OMPL planner runs a query, configured and seeded (private).
#pragma once

#include <ompl/base/Planner.h>

#include "ompl_planner.hpp"
#include "ompl_space.hpp"

namespace aimbot::stack::global_planner {

// A per-query planner of tuning.algorithm on si (not kLazyPrmStar, the
// roadmap planner: nullptr); its own RNG, where OMPL exposes one, re-seeded
// from the query's seed.
ob::PlannerPtr make_ompl_algorithm(const OmplTuning& tuning, const ob::SpaceInformationPtr& si, OmplContext& ctx);

}  // namespace aimbot::stack::global_planner
