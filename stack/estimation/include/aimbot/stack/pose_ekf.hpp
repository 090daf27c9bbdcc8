// Planar pose EKF fusing wheel odometry, gyro yaw rate, magnetometer yaw and
// scan-matcher increments (Thrun, Burgard, Fox, "Probabilistic Robotics",
// 2005: EKF ch. 3.3, odometry motion model ch. 5.4; relative scan-match
// measurements by stochastic cloning after S. Roumeliotis, J. Burdick,
// "Stochastic cloning: a generalized framework for processing relative state
// measurements", ICRA 2002).
//
// State (odom frame, REP-105): x_m, y_m, yaw_rad of base_footprint and the
// gyro's z bias in rad/s (constant plus a slow random walk). The bias is a
// state because it is observable whenever the magnetometer or the scan
// matcher bounds the heading, and an unestimated 0.003 rad/s bias alone turns
// a 50 s straight into 8.6 degrees of heading error. No velocity states:
// every input is an increment, so none is needed, and velocities are never
// derived from stamp differences (stamps may arrive in bursts).
//
// Inputs, always in time order (no buffering or reordering):
// - predict_odometry(delta_base): the increment between two wheel-odometry
//   poses, in the earlier pose's base frame. Process noise grows with the
//   distance and rotation of the increment (UMBmark-like random walk).
// - update_gyro(rate, dt): the gyro is folded into the prediction of yaw.
//   Samples are integrated (rate * dt, dt the sample's own sampling
//   interval) and the next prediction uses them as a measurement of that
//   prediction's yaw increment (minus bias times the summed dt), fused with
//   the increment's own yaw in the augmented [state; increment] space.
// - update_magnetometer(yaw): absolute heading, chi-square gated; rejections
//   (magnetic interference, e.g. steel in walls) are counted.
// - mark_scan_reference / update_scan_match(delta_base, covariance): the
//   relative pose between the previous scan's stamp and this one, base frame.
//   With odometry, a clone of the pose at the reference scan makes it a proper
//   relative measurement; the current pose becomes the next reference. A huge
//   variance along a degenerate direction leaves that direction to odometry.
//
// Modes: kOdometryAndScanMatcher (default, the original robot's best pipeline),
// kScanMatcherOnly (no odometry: the scan increment drives the prediction, so
// in a featureless corridor the position along it is only what the matcher
// guessed, the way Hector SLAM failed there), kOdometryOnly (scan matches are
// ignored). Inputs the mode does not use return kIgnoredByMode.
//
// Failure: never throws on data. Non-finite inputs, non-positive dt and
// non-SPD covariances give kBadInput; absolute measurements stamped more than
// max_update_lag_s away from the state's time give kStale; gated outliers
// give kRejectedGate. Known limits: a heading that drifted beyond the gate
// rejects good magnetometer readings too until its variance has grown; with
// neither magnetometer nor scans, the bias is learned against odometry's yaw,
// so a systematic wheel error leaks into it (test_pose_ekf measures this).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"

namespace aimbot::stack {

enum class PoseEkfMode { kOdometryAndScanMatcher, kScanMatcherOnly, kOdometryOnly };

struct PoseEkfConfig {
  PoseEkfMode mode = PoseEkfMode::kOdometryAndScanMatcher;
  hal::Pose2 initial_pose;  // odom frame
  double initial_position_std_m = 1e-3;
  double initial_yaw_std_rad = 1e-3;
  double initial_gyro_bias_std_radps = 0.005;
  // Odometry increment noise (variances per metre travelled / per radian
  // turned, in the increment's base frame): random wheel errors accumulate as
  // a random walk in distance; the heading term also covers a few per mille
  // of wheel-radius mismatch over tens of metres.
  double odom_along_var_m2_per_m = 1e-4;
  double odom_lateral_var_m2_per_m = 2.5e-5;
  double odom_yaw_var_rad2_per_m = 1e-3;
  double odom_yaw_var_rad2_per_rad = 2e-3;
  double odom_min_var = 1e-12;  // keeps the increment prior SPD at standstill
  // Gyro: angle random walk (white rate noise density) and bias random walk.
  double gyro_rate_noise_radps_per_sqrt_hz = 2e-4;
  double gyro_bias_walk_radps_per_sqrt_s = 1e-5;
  double gyro_max_dt_s = 0.5;  // a longer sample interval is a gap: bad input
  // Magnetometer: yaw noise, and the odom frame's x axis in the magnetometer's
  // frame (0 when odom starts aligned with magnetic/world yaw).
  double mag_yaw_std_rad = 1.0 * M_PI / 180.0;
  double mag_yaw_of_odom_rad = 0.0;
  // Chi-square gates (99 %): 1 dof for yaw, 3 dof for a scan increment.
  double mag_gate_chi2 = 6.635;
  double scan_gate_chi2 = 11.345;
  // Multiplies the scan matcher's covariance. sigma^2 (J^T J)^-1 ignores
  // correlated residuals and near-degenerate geometry, so it is optimistic
  // (Censi, "An accurate closed-form estimate of ICP's covariance", ICRA 2007).
  // Measured on corridor_loop's first straight (test_pose_ekf): scale 1 gates
  // out 183 of 1254 good scan-to-scan increments at 99 %, 4 gates out 23, 10 none.
  double scan_covariance_scale = 4.0;
  // Absolute readings must be stamped this close to the state's time. In
  // kScanMatcherOnly that time moves only with scans: keep it above their period.
  double max_update_lag_s = 0.05;
};

enum class UpdateStatus { kApplied, kRejectedGate, kIgnoredByMode, kStale, kNoReference, kBadInput };

struct UpdateResult {
  UpdateStatus status = UpdateStatus::kApplied;
  double mahalanobis_sq = 0.0;  // of the innovation, when one was formed
};

struct PoseEkfCounters {
  int predictions = 0;
  int magnetometer_applied = 0;
  int magnetometer_rejected = 0;  // gated out (interference)
  int scan_applied = 0;
  int scan_rejected = 0;
  int ignored_by_mode = 0;
  int stale = 0;
  int bad_input = 0;
};

class PoseEkf {
 public:
  static constexpr int kStateDim = 4;  // x, y, yaw, gyro bias
  explicit PoseEkf(const PoseEkfConfig& config = {});

  // Wheel-odometry increment ending at `stamp` (kIgnoredByMode in kScanMatcherOnly).
  UpdateResult predict_odometry(const hal::Pose2& delta_base, hal::Stamp stamp);
  // One gyro z sample (rad/s) over its sampling interval dt_s; consumed by the next prediction.
  UpdateResult update_gyro(double yaw_rate_radps, double dt_s);
  // Magnetometer yaw (rad, magnetometer frame) at `stamp`.
  UpdateResult update_magnetometer(double yaw_rad, hal::Stamp stamp);
  // The pose at `stamp` becomes the reference of the next scan match.
  UpdateResult mark_scan_reference(hal::Stamp stamp);
  // Increment from the reference scan to the scan at `stamp`, base frame;
  // afterwards this scan is the reference (also when gated out or stale, not
  // after kBadInput: then call mark_scan_reference).
  UpdateResult update_scan_match(const hal::Pose2& delta_base, const Eigen::Matrix3d& covariance, hal::Stamp stamp);

  hal::Pose2 pose() const;                           // odom frame
  Eigen::Matrix3d pose_covariance() const;           // of (x, y, yaw)
  Eigen::Matrix4d covariance() const;                // of the whole state
  double gyro_bias_radps() const { return mean_(3); }
  hal::Stamp stamp() const { return stamp_; }
  const PoseEkfCounters& counters() const { return counters_; }
  const PoseEkfConfig& config() const { return config_; }

  // State + pose clone (x, y, yaw at the reference scan), for tests.
  static constexpr int kAugDim = kStateDim + 3;
  using AugVector = Eigen::Matrix<double, kAugDim, 1>;
  using AugMatrix = Eigen::Matrix<double, kAugDim, kAugDim>;
  const AugMatrix& augmented_covariance() const { return cov_; }

 private:
  // Moves the state by an increment with prior N(u, Q_u) in base frame,
  // fusing the pending gyro integral into the increment's yaw first.
  void predict_increment(const Eigen::Vector3d& u, const Eigen::Matrix3d& Q_u, hal::Stamp stamp);
  void clone_pose();
  UpdateResult bad_input();

  PoseEkfConfig config_;
  AugVector mean_ = AugVector::Zero();
  AugMatrix cov_ = AugMatrix::Identity();
  bool has_clone_ = false;
  bool has_stamp_ = false;  // set by the first stamped input
  hal::Stamp stamp_ = 0.0;
  double gyro_sum_rad_ = 0.0;  // integral of measured rate since the last prediction
  double gyro_dt_s_ = 0.0;     // summed sample intervals of that integral
  PoseEkfCounters counters_;
};

}  // namespace aimbot::stack
