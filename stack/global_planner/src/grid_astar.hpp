// The grid A* baseline: the optimal 8-connected path under the module's cost
// model, the yardstick the OMPL planner is measured against.
// A step between neighbouring cells a, b costs its length times
// (1 + w * (c_a + c_b) / 2 / 252), exactly what path_cost() gives the segment
// between their centres. A diagonal step needs both side cells valid (the
// segment through the shared corner touches them), so every step is a valid
// motion for path_cost() and the OMPL planner alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner_common.hpp"

namespace aimbot::stack::global_planner {

class GridAStar {
 public:
  // kOk with start, the cell centres from start's cell to goal's, goal; or
  // kTimeout when the wall-time cap ran out first.
  PlanStatus search(const GridModel& grid, const MapPrep& prep, const Query& q, std::vector<Eigen::Vector2d>* path_m,
                    std::string* message);

 private:
  struct Open {
    double f, g;
    std::uint32_t cell;
  };
  // Buffers kept between queries (sized to the map): g and parent are valid
  // for a cell only when its stamp equals the current query's.
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_, stamp_;
  std::vector<Open> heap_;
  std::uint32_t query_ = 0;
};

}  // namespace aimbot::stack::global_planner
