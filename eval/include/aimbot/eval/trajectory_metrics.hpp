// Trajectory error metrics: the only place ground truth meets estimates.
//
// Conventions: a trajectory is a vector of hal::StampedPose (stamp in s, T =
// pose of the body in the trajectory's own world frame, metres). "reference"
// is ground truth, "estimate" is what the stack produced. Alignment returns
// T_ref_est, which maps estimate-world coordinates into reference-world ones.
// Every metric over an empty set returns NaN values with a zero count (so a
// criterion on it fails) instead of throwing.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

// Sum of distances between consecutive positions, in file order (m).
double path_length_m(const std::vector<hal::StampedPose>& poses);

// Pairs of poses taken at (nearly) the same time; reference[i] and
// estimate[i] belong together, ordered by estimate stamp.
struct MatchedTrajectories {
  std::vector<hal::StampedPose> reference;
  std::vector<hal::StampedPose> estimate;
  std::size_t size() const { return reference.size(); }
};

// Timestamp association as in TUM's associate.py: every pair with
// |t_ref - (t_est + est_offset_s)| <= max_dt_s is a candidate; candidates are
// taken greedily by increasing difference, each pose used at most once.
// Inputs need not be sorted. Requires max_dt_s >= 0.
MatchedTrajectories associate(const std::vector<hal::StampedPose>& reference,
                              const std::vector<hal::StampedPose>& estimate, double max_dt_s,
                              double est_offset_s = 0.0);

// Rigid alignment without scale minimising sum |p_ref - T * p_est|^2 over
// matched positions (Umeyama 1991 / Horn 1987).
// SE(3): full rotation and translation. SE(2): rotation about +z and
// translation in x, y only (z of the result is untouched).
// Identity with no pairs; translation only with fewer than 3 pairs (SE(3)).
Eigen::Isometry3d align_se3(const MatchedTrajectories& m);
Eigen::Isometry3d align_se2(const MatchedTrajectories& m);

// Applies T to every pose (T * pose), keeping stamps.
std::vector<hal::StampedPose> transform(const Eigen::Isometry3d& T, const std::vector<hal::StampedPose>& poses);

// Absolute trajectory error: statistics of |p_ref - T_ref_est * p_est| (m).
struct AteResult {
  double rmse_m = 0.0;
  double mean_m = 0.0;
  double median_m = 0.0;
  double max_m = 0.0;
  int matched = 0;
  Eigen::Isometry3d T_ref_est = Eigen::Isometry3d::Identity();  // the alignment used
};

// ATE after SE(3) alignment, 3D position error.
AteResult ate_se3(const MatchedTrajectories& m);
// ATE after SE(2) alignment; the error is in the x-y plane only (z ignored),
// which is what matters for a ground robot.
AteResult ate_se2(const MatchedTrajectories& m);

// Relative pose error over a fixed step, as TUM's evaluate_rpe.py:
// E_i = (Q_i^-1 Q_j)^-1 (P_i^-1 P_j) with Q reference, P estimate and j the
// pair delta_frames later, or the first pair whose estimate stamp is at
// least delta_s later. Translation norm (m) and rotation angle (deg).
struct RpeResult {
  double trans_rmse_m = 0.0;
  double trans_mean_m = 0.0;
  double trans_median_m = 0.0;
  double trans_max_m = 0.0;
  double rot_rmse_deg = 0.0;
  int pairs = 0;
};
RpeResult rpe_frames(const MatchedTrajectories& m, int delta_frames);
RpeResult rpe_seconds(const MatchedTrajectories& m, double delta_s);

// Drift without alignment: both trajectories re-expressed relative to their
// own first matched pose (T_0^-1 T_k); final_error_m is the distance between
// the two relative positions at the last matched pair; percent =
// 100 * final_error_m / ref_path_length_m (path of the matched reference).
// NaN percent if the reference path is shorter than 1 mm.
struct DriftResult {
  double final_error_m = 0.0;
  double ref_path_length_m = 0.0;
  double percent = 0.0;
};
DriftResult drift_percent(const MatchedTrajectories& m);

// Position error without alignment (both trajectories in one frame, e.g. a
// localization estimate in the world's map): RMSE, maximum and last.
struct PositionErrors {
  double rmse_m = 0.0, max_m = 0.0, final_m = 0.0;
};
PositionErrors position_errors(const MatchedTrajectories& m);

}  // namespace aimbot::eval
