// Scan-to-map matching on a likelihood field: exhaustive correlative search
// (Olson, "Real-time correlative scan matching", ICRA 2009) over a window
// around a predicted pose, then Gauss-Newton refinement on the bilinearly
// interpolated field with a pull toward the search result (as Cartographer's
// real-time matcher + Ceres refinement, Hess et al. ICRA 2016).
//
// Frames: `points` are the scan's endpoints in the robot frame whose pose in
// the grid's frame is sought; poses are T_grid_robot. Metres, radians.
// Failure: never throws on data; too few points or a score below the
// caller's threshold is reported in the result, not hidden.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/probability_grid.hpp"

namespace aimbot::stack {

// Per cell, exp(-d^2 / (2 sigma^2)) of the distance d to the nearest
// occupied cell of the source grid (0 beyond 3 sigma and outside), and d
// itself truncated at 3 sigma (the refinement minimizes it: a chamfer
// distance whose gradient has unit length, so its Hessian is an honest
// information matrix).
class SubmapField {
 public:
  SubmapField(const ProbabilityGrid& grid, double sigma_m, float occupied_log_odds = 0.4f);
  // A coarser field whose cells hold the maximum of factor x factor cells, so
  // a coarse score bounds every fine score beneath it.
  SubmapField max_pooled(int factor) const;

  double resolution_m() const { return resolution_m_; }
  float at(int ix, int iy) const {
    const int x = ix - x0_, y = iy - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }
  // Bilinear distance (m) at a point and its gradient; max distance outside.
  // (Kept for diagnostics; refinement uses nearest_surfel.)
  double distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const;
  double max_distance_m() const { return max_distance_m_; }
  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const float* row(int iy) const { return &cells_[static_cast<std::size_t>(iy - y0_) * static_cast<std::size_t>(width_)]; }

 private:
  SubmapField() = default;
  double resolution_m_ = 0.05;
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  double max_distance_m_ = 0.15;
  std::vector<float> cells_;     // likelihood
  std::vector<float> distance_;  // truncated distance (m); empty when max-pooled
 public:
  // The surface element nearest to a cell: the mean hit point of the nearest
  // occupied cell and the normal of the surface there (zero when too few
  // neighbours to fit one). Refinement measures point-to-line distances to it,
  // which is exact below the cell size (a distance field sampled at cell
  // centres is biased by up to half a cell).
  struct Surfel {
    Eigen::Vector2f point = Eigen::Vector2f::Zero();
    Eigen::Vector2f normal = Eigen::Vector2f::Zero();
    bool usable = true;
  };
  const Surfel* nearest_surfel(const Eigen::Vector2d& p) const;

 private:
  std::vector<Surfel> surfels_;
  std::vector<std::int32_t> nearest_;  // per cell: index into surfels_, -1 none
};

struct SearchWindow {
  double linear_m = 0.2;          // +- in x and y
  double angular_rad = 0.12;      // +-
  double angular_step_rad = 0.0;  // 0: about one cell at the scan's far end
};

struct MatchOptions {
  SearchWindow window;
  // Cartographer-style preference for the prediction in the search (scores
  // are multiplied by exp(-(w_t |dt|^2 + w_r |dth|^2))) and in refinement.
  double translation_weight = 10.0;  // 1/m^2
  double rotation_weight = 10.0;     // 1/rad^2
  // Refinement prior at the prediction, information of (x, y) and yaw.
  double prior_translation_info = 100.0;  // 1/m^2 (sigma 0.1 m)
  double prior_rotation_info = 10.0;      // 1/rad^2 (sigma 0.3 rad)
  int refine_iterations = 10;
  int min_points = 10;
};

struct MatchResult {
  bool ok = false;                    // enough points and a finite result
  hal::Pose2 pose;                    // T_grid_robot
  double score = 0.0;                 // mean likelihood of the points (0..1)
  // Of (x, y, yaw): the refinement's Hessian of the points alone (the prior
  // is not included: odometry enters the pose graph as its own edges).
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};

MatchResult match_scan(const SubmapField& field, const std::vector<Eigen::Vector2d>& points,
                       const hal::Pose2& prediction, const MatchOptions& options);

// Loop-closure search over a wide window: coarse search on a max-pooled field,
// then a fine search around the best coarse candidates, then refinement.
// `translation_weight` / `rotation_weight` as in MatchOptions (0 for loop
// closures: no preference for the prediction).
MatchResult match_scan_wide(const SubmapField& fine, const SubmapField& coarse,
                            const std::vector<Eigen::Vector2d>& points, const hal::Pose2& prediction,
                            const SearchWindow& window, int candidates, double translation_weight = 0.0,
                            double rotation_weight = 0.0,
                            const Eigen::Vector3d& prior_info = Eigen::Vector3d::Zero());

}  // namespace aimbot::stack
