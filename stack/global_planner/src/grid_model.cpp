#include "grid_model.hpp"

#include <algorithm>

namespace aimbot::stack::global_planner {

GridModel::GridModel(const costmap::Costmap& inflated, const PathCostModel& model)
    : frame_(inflated.frame()), cells_(&inflated.cells()) {
  const double w = std::max(0.0, model.clearance_weight);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 256; ++c) {
    const bool unknown = c == costmap::kNoInformation;
    valid_[c] = c < costmap::kInscribedObstacle || (unknown && model.allow_unknown);
    const double cost = unknown ? std::clamp(model.unknown_cost, 0.0, 252.0) : static_cast<double>(c);
    multiplier_[c] = valid_[c] ? 1.0 + w * cost / 252.0 : kInf;
  }
}

bool GridModel::segment_valid(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const {
  return walk(a_m, b_m, [this](int col, int row, double) { return cell_valid(col, row); });
}

double GridModel::segment_cost(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) const {
  double cost = 0.0;
  const bool ok = walk(a_m, b_m, [&](int col, int row, double length_m) {
    if (!cell_valid(col, row)) return false;
    cost += length_m * multiplier(index(col, row));
    return true;
  });
  return ok ? cost : std::numeric_limits<double>::infinity();
}

}  // namespace aimbot::stack::global_planner
