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
#include "aimbot/stack/submap_field.hpp"

namespace aimbot::stack {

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

class PrecomputedField;

// Loop-closure search over a window of metres: the exact best lattice pose by
// branch and bound on `precomputed` (built from `fine`, branch_and_bound.hpp)
// at the finest rotation step, then refinement on `fine`. Not ok when no pose
// scores `min_score` on the lattice.
MatchResult match_scan_global(const SubmapField& fine, const PrecomputedField& precomputed,
                              const std::vector<Eigen::Vector2d>& points, const hal::Pose2& prediction,
                              const SearchWindow& window, double min_score);

}  // namespace aimbot::stack
