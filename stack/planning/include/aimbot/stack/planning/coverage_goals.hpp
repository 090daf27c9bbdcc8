// Goals placed by what the camera can see ("then better" than MPGG): greedy
// set cover of the wall cells by candidate viewpoints on a grid over the
// reachable free space, each seeing (360°, pan + base) the walls its rays hit
// within the full-column range window. Rooms whose walls are farther than
// any wall-distance band are covered as long as a wall is within range.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/planning/camera_model.hpp"
#include "aimbot/stack/planning/coverage_grid.hpp"

namespace aimbot::stack::planning {

struct CoverageGoalConfig {
  double candidate_spacing_m = 0.3;
  double target_coverage = 0.995;  // of the walls any candidate sees
  int min_gain_cells = 2;          // stop when the best candidate adds fewer
  double ray_step_deg = 0.5;
  // Candidates at least this far from walls are preferred on ties (clearance).
  double preferred_clearance_m = 0.5;
  // A wall cell counts as seen only within this angle of its normal, for
  // the goals and for the shots' headings (the sides of posts and cabinets
  // then need views of their own). 180: any hit counts (the default; the
  // README says what 70 did to the missions).
  double max_incidence_deg = 180.0;
};

struct CoverageGoals {
  std::vector<Eigen::Vector2d> goals;
  int coverable_walls = 0;  // wall cells some candidate sees
  int covered_walls = 0;    // ... that the chosen goals see
  int total_walls = 0;
  std::vector<char> coverable;  // per wall cell: 1 if some candidate sees it
};

CoverageGoals generate_coverage_goals(const CoverageGrid& grid, const PreparedMap& map, const RangeWindow& window,
                                      const CoverageGoalConfig& config);

}  // namespace aimbot::stack::planning
