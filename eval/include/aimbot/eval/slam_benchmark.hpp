// The relation-based SLAM error of Kümmerle et al. 2009, "On measuring the
// accuracy of SLAM algorithms" (Autonomous Robots 27(4)).
//
// Definition (paper, eq. 1-2): for relations (i, j) with reference relative
// pose delta*_ij and the estimate's delta_ij = x_j (-) x_i (pose at t2
// expressed in the frame of the pose at t1),
//   epsilon = 1/N sum trans(delta_ij (-) delta*_ij)^2 + rot(delta_ij (-) delta*_ij)^2,
// where a (-) b = b^-1 * a (Lu-Milios inverse composition). Here, in SE(2):
//   e = rel_ref^-1 * rel_est,  trans error = |e.t| (m),  rot error = |wrap(e.yaw)|.
// |e.t| equals |t_est - t_ref| since both are expressed in the t1 frame. As in
// the paper's tables, the translational and rotational parts are reported
// separately rather than summed (their units differ): the mean and standard
// deviation of the absolute errors (m, deg) and of the squared errors
// (m^2, deg^2). Standard deviations are population ones (divide by N).
// Only x, y and yaw of each relation are used (the benchmark is planar).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "aimbot/hal/types.hpp"

namespace aimbot::eval {

// One line of a relations file "t1 t2 x y z roll pitch yaw": the robot pose
// at t2 in the frame of the robot pose at t1 (s, m, rad).
struct SlamRelation {
  double t1_s = 0.0;
  double t2_s = 0.0;
  hal::Pose2 delta;
};

// Reads a relations file. Blank lines and lines starting with '#' are skipped;
// spaces and tabs separate fields. Throws InputError "FILE: line N: what" on a
// wrong field count, a non-numeric or non-finite field, and
// "FILE: cannot open: ..." when unreadable.
std::vector<SlamRelation> read_slam_relations(const std::string& path);

struct SlamBenchmarkResult {
  std::size_t relations = 0;  // all relations given
  std::size_t matched = 0;    // both stamps found in the estimate
  std::size_t unmatched = 0;  // relations - matched: not in any statistic
  double trans_mean_m = 0.0;
  double trans_std_m = 0.0;
  double rot_mean_deg = 0.0;
  double rot_std_deg = 0.0;
  double trans_sq_mean_m2 = 0.0;
  double trans_sq_std_m2 = 0.0;
  double rot_sq_mean_deg2 = 0.0;
  double rot_sq_std_deg2 = 0.0;
  double trans_max_m = 0.0;        // largest translational error (NaN with no match)
  std::size_t trans_over_1m = 0;   // matched relations off by more than 1 m (a broken map)
};

// The metric above for an estimated trajectory (any order; only x, y and the
// yaw about +z of each pose are used). A relation matches when both t1 and t2
// have an estimated pose whose stamp is within max_dt_s (the nearest one is
// used); others count as unmatched. With no match every statistic is NaN.
// Requires max_dt_s >= 0 (LogicError otherwise).
SlamBenchmarkResult slam_benchmark(const std::vector<hal::StampedPose>& estimate,
                                   const std::vector<SlamRelation>& relations, double max_dt_s = 1e-3);

// One JSON object on one line (no trailing newline) with keys in this order:
// relations, matched, unmatched, trans_mean_m, trans_std_m, rot_mean_deg,
// rot_std_deg, trans_sq_mean_m2, trans_sq_std_m2, rot_sq_mean_deg2,
// rot_sq_std_deg2, trans_max_m, trans_over_1m. NaN is written as null.
std::string slam_benchmark_json(const SlamBenchmarkResult& result);

}  // namespace aimbot::eval
