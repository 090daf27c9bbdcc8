// What the planners derive once per costmap and reuse while it is unchanged:
// the connected components of valid cells (a hopeless query is answered from
// two labels, never by searching), each component's cells as one contiguous
// list (sampling free cells directly, not by rejection), the distance of every
// cell to the nearest lethal cell (the reported clearance), and the
// narrow-passage cells of the valid space's medial axis, weighted for
// sampling.
//
// Connectivity is 4-neighbour: a straight segment through a cell corner
// touches both side cells (GridModel::walk), so two valid cells meeting only
// at a corner are not connected for any planner here.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "grid_model.hpp"

namespace aimbot::stack::global_planner {

struct MapPrep {
  static constexpr std::int32_t kNoComponent = -1;
  std::vector<std::int32_t> label;          // per cell: component id, kNoComponent if invalid
  // Cells of component k: cells[begin[k] .. begin[k + 1]) (cell indices,
  // ascending); medial cells likewise in medial / medial_begin.
  std::vector<std::uint32_t> cells, begin, medial, medial_begin;
  // Sampling weight of the medial cells, cumulative over the whole list
  // (a component's share is the difference across its range).
  std::vector<double> medial_cdf;
  std::uint64_t generation = 0;             // changes whenever the cache rebuilds
  std::vector<float> clearance_m;           // per cell: centre to nearest lethal cell centre (inf: none)

  std::int32_t component_of(std::size_t cell) const { return label[cell]; }
  std::size_t component_size(std::int32_t k) const { return begin[k + 1] - begin[k]; }
  std::size_t medial_size(std::int32_t k) const { return medial_begin[k + 1] - medial_begin[k]; }
};

MapPrep prepare_map(const GridModel& grid);

// A one-entry cache keyed by the costmap's frame, cells and allow_unknown
// (compared exactly, so a changed map is never served stale data). Its
// content is a pure function of that key: results never depend on which
// queries ran before.
class PrepCache {
 public:
  const MapPrep& get(const GridModel& grid, bool allow_unknown);

 private:
  costmap::GridFrame frame_;
  bool allow_unknown_ = false;
  std::vector<std::uint8_t> cells_;
  std::unique_ptr<MapPrep> prep_;
  std::uint64_t generations_ = 0;
};

// The smallest clearance over the cells a polyline crosses.
double path_clearance_m(const GridModel& grid, const MapPrep& prep, const std::vector<Eigen::Vector2d>& path_m);

}  // namespace aimbot::stack::global_planner
