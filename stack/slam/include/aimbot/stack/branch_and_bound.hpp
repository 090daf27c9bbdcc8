// Exact correlative search over a window of metres by branch and bound (Hess,
// Kohler, Rapp & Andor, "Real-time loop closure in 2D LIDAR SLAM", ICRA 2016,
// Sec. V.C). Level h of a PrecomputedField holds, per cell, the maximum of the
// 2^h x 2^h fine cells at and beyond it in x and y, so one read scores an
// upper bound of 2^h x 2^h translations at once. Candidates are expanded best
// first and pruned when their bound cannot beat the best leaf found (or the
// caller's minimum score): the result is the maximum the exhaustive search
// over the same lattice would find, at a fraction of its reads.
//
// Frames: the field's (submap anchor) frame; points in the robot frame; poses
// T_grid_robot. Metres, radians. Likelihoods are quantized to 1/255; scores
// rank on those, and callers refine and rescore on the SubmapField itself.
// Never throws on data: no points, an empty field or nothing above the
// minimum score gives found = false.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/correlative_matcher.hpp"
#include "aimbot/stack/submap_field.hpp"

namespace aimbot::stack {

class PrecomputedField {
 public:
  // `levels` >= 1; level 0 is the field itself. Dense over the box of the
  // field's non-zero cells (grown by 2^(levels-1) - 1 cells towards -x, -y,
  // where level bounds still reach cells of the box). A field over more than
  // kMaxCells (a submap 200 m across at 5 cm: a pose gone wild) is left
  // empty, levels() 0, and searches in it find nothing: memory stays bounded.
  static constexpr long long kMaxCells = 1LL << 24;
  PrecomputedField(const SubmapField& fine, int levels);

  int levels() const { return static_cast<int>(grids_.size()); }
  double resolution_m() const { return resolution_m_; }
  // 0..255; 0 outside the box.
  std::uint8_t at(int level, int ix, int iy) const {
    const int x = ix - x0_, y = iy - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0;
    return grids_[static_cast<std::size_t>(level)][static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                                                    static_cast<std::size_t>(x)];
  }
  std::size_t memory_bytes() const;

 private:
  double resolution_m_ = 0.05;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<std::vector<std::uint8_t>> grids_;
};

struct BranchAndBoundResult {
  bool found = false;      // a lattice pose scoring at least min_score
  hal::Pose2 pose;         // T_grid_robot, on the search lattice
  double score = 0.0;      // mean quantized likelihood (0..1)
  std::size_t scored = 0;  // candidates scored (the search's cost)
};

// The best pose over centre +- window (translations in whole cells, rotations
// in steps of window.angular_step_rad, which must be > 0).
BranchAndBoundResult branch_and_bound(const PrecomputedField& field, const std::vector<Eigen::Vector2d>& points,
                                      const hal::Pose2& centre, const SearchWindow& window, double min_score);

}  // namespace aimbot::stack
