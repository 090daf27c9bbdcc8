// Post-processing of a sampled path (private): cost-aware shortcutting, then
// cost-aware smoothing, both deterministic and both keeping every segment
// valid (GridModel), so the result is never worse than the input under the
// module's path cost.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "grid_model.hpp"

namespace aimbot::stack::global_planner {

// The cheapest path through a subsequence of the vertices (first and last
// kept), straight segments between them; exact over that choice.
std::vector<Eigen::Vector2d> shortcut(const GridModel& grid, const std::vector<Eigen::Vector2d>& path_m);

// Moves interior vertices (spacing_m apart after densifying) to lower the
// cost of their two segments: toward the neighbours' midpoint (smoothing)
// or a step along the axes (following the cost field), for a few sweeps.
void relax(const GridModel& grid, std::vector<Eigen::Vector2d>& path_m, double spacing_m, int sweeps);

// shortcut, coarse relax, shortcut, fine relax.
std::vector<Eigen::Vector2d> refine(const GridModel& grid, const std::vector<Eigen::Vector2d>& path_m);

}  // namespace aimbot::stack::global_planner
