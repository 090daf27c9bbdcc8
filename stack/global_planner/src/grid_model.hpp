// The planner's view of an inflated costmap: which cells a robot centre may
// occupy, what a metre through each cell costs, and the exact walk of the
// cells a straight segment crosses. Everything the planners and path_cost()
// agree on lives here, so the OMPL planner, the grid A* and path_cost() use
// one validity rule and one cost model.
//
// Validity: cost < kInscribedObstacle, or kNoInformation with allow_unknown.
// Cost per metre in a cell: 1 + w * c / 252 (unknown: c = unknown_cost), never
// below 1 for w >= 0, so Euclidean length is an admissible cost-to-go.
// A negative clearance_weight is treated as 0 (it would make that heuristic
// inadmissible and reward hugging walls).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "aimbot/stack/costmap/costmap.hpp"
#include "aimbot/stack/global_planner/global_planner.hpp"

namespace aimbot::stack::global_planner {

class GridModel {
 public:
  GridModel(const costmap::Costmap& inflated, const PathCostModel& model);

  const costmap::GridFrame& frame() const { return frame_; }
  const std::vector<std::uint8_t>& cells() const { return *cells_; }
  double resolution_m() const { return frame_.resolution_m; }

  // Continuous grid coordinates (cells) of a point, and its cell (floor);
  // computed here so the module needs nothing from costmap's .cpp files.
  Eigen::Vector2d to_grid(const Eigen::Vector2d& p_m) const { return (p_m - frame_.origin_m) / frame_.resolution_m; }
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2d g = to_grid(p_m);
    return {static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y()))};
  }
  Eigen::Vector2d center_of(int col, int row) const {
    return frame_.origin_m + Eigen::Vector2d(col + 0.5, row + 0.5) * frame_.resolution_m;
  }
  bool contains(const Eigen::Vector2i& c) const { return frame_.contains(c.x(), c.y()); }
  std::size_t index(int col, int row) const { return frame_.index(col, row); }

  bool cell_valid(int col, int row) const { return frame_.contains(col, row) && valid_[(*cells_)[index(col, row)]]; }
  bool index_valid(std::size_t i) const { return valid_[(*cells_)[i]]; }
  bool point_valid(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2i c = cell_of(p_m);
    return cell_valid(c.x(), c.y());
  }
  // Cost per metre in cell i (infinite for an invalid cell).
  double multiplier(std::size_t i) const { return multiplier_[(*cells_)[i]]; }

  // Calls visit(col, row, length_m) for every cell the closed segment a-b
  // touches, in order; length_m is the part of the segment inside the cell.
  // Where the segment passes exactly through a cell corner the two side cells
  // are visited with length 0 (conservative: a corner touch counts as
  // touching both). Cells outside the grid are visited too (the caller
  // decides). Stops early and returns false when visit returns false.
  template <class Visit>
  bool walk(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, Visit&& visit) const;

  // Every touched cell valid (the end point's own cell included).
  bool segment_valid(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const;
  // The integral of the cost per metre along the segment; infinite if invalid.
  double segment_cost(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const;

 private:
  costmap::GridFrame frame_;
  const std::vector<std::uint8_t>* cells_;
  std::array<bool, 256> valid_{};
  std::array<double, 256> multiplier_{};
};

template <class Visit>
bool GridModel::walk(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m, Visit&& visit) const {
  // Amanatides & Woo, "A fast voxel traversal algorithm for ray tracing"
  // (Eurographics 1987): step cell to cell at the next boundary crossing, so
  // no cell the segment crosses is skipped (unlike fixed-step sampling).
  const Eigen::Vector2d ua = to_grid(a_m), ub = to_grid(b_m), d = ub - ua;
  const double length_m = (b_m - a_m).norm();
  int cx = static_cast<int>(std::floor(ua.x())), cy = static_cast<int>(std::floor(ua.y()));
  const int ex = static_cast<int>(std::floor(ub.x())), ey = static_cast<int>(std::floor(ub.y()));
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int sx = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0), sy = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  const double dtx = sx != 0 ? 1.0 / std::abs(d.x()) : kInf, dty = sy != 0 ? 1.0 / std::abs(d.y()) : kInf;
  double tx = sx > 0 ? (cx + 1 - ua.x()) * dtx : (sx < 0 ? (ua.x() - cx) * dtx : kInf);
  double ty = sy > 0 ? (cy + 1 - ua.y()) * dty : (sy < 0 ? (ua.y() - cy) * dty : kInf);
  // A tie within this many segment fractions is a corner crossing.
  constexpr double kCornerEps = 1e-9;
  double t = 0.0;
  int steps_left = std::abs(ex - cx) + std::abs(ey - cy) + 2;
  while (true) {
    const double tn = std::min({tx, ty, 1.0});
    if (!visit(cx, cy, (tn - t) * length_m)) return false;
    if (tn >= 1.0 || (cx == ex && cy == ey) || --steps_left <= 0) break;
    if (std::abs(tx - ty) <= kCornerEps) {
      if (!visit(cx + sx, cy, 0.0) || !visit(cx, cy + sy, 0.0)) return false;
      cx += sx;
      cy += sy;
      t = tn;
      tx += dtx;
      ty += dty;
    } else if (tx < ty) {
      cx += sx;
      t = tx;
      tx += dtx;
    } else {
      cy += sy;
      t = ty;
      ty += dty;
    }
  }
  // The remainder (non-zero only when float rounding ended the walk early)
  // belongs to the end cell.
  if (cx != ex || cy != ey) return visit(ex, ey, 0.0);
  return true;
}

// Squared distance in metres between two points.
inline double squared_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).squaredNorm(); }

}  // namespace aimbot::stack::global_planner
