#include "aimbot/stack/pose_ekf.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "aimbot/hal/pose2.hpp"

namespace aimbot::stack {
namespace {

constexpr int kX = 0, kY = 1, kYaw = 2, kBias = 3, kClone = 4;  // indices into the augmented state

bool finite(const hal::Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }

Eigen::Matrix2d rot(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

// d R(yaw) / d yaw.
Eigen::Matrix2d rot_dot(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << -s, -c, c, -s).finished();
}

bool is_spd(const Eigen::Matrix3d& m) {
  if (!m.allFinite() || (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + m.cwiseAbs().maxCoeff()))
    return false;
  return Eigen::LLT<Eigen::Matrix3d>(m).info() == Eigen::Success;
}

// Kalman update in Joseph form: positive semi-definite by construction, so
// rounding cannot make it indefinite when a 1e4 variance (a degenerate scan
// direction) meets 1e-8 ones; the short form (I - KH) P has no such guarantee.
template <int N, int M>
void kalman_update(Eigen::Matrix<double, N, 1>& mean, Eigen::Matrix<double, N, N>& cov,
                   const Eigen::Matrix<double, M, N>& H, const Eigen::Matrix<double, M, 1>& innovation,
                   const Eigen::Matrix<double, M, M>& R, const Eigen::Matrix<double, M, M>& S) {
  const Eigen::Matrix<double, N, M> K = cov * H.transpose() * S.inverse();
  mean += K * innovation;
  const Eigen::Matrix<double, N, N> IKH = Eigen::Matrix<double, N, N>::Identity() - K * H;
  cov = IKH * cov * IKH.transpose() + K * R * K.transpose();
  cov = 0.5 * (cov + cov.transpose()).eval();
}

}  // namespace

PoseEkf::PoseEkf(const PoseEkfConfig& config) : config_(config) {
  mean_(kX) = config.initial_pose.x_m;
  mean_(kY) = config.initial_pose.y_m;
  mean_(kYaw) = hal::wrap_angle(config.initial_pose.yaw_rad);
  cov_.setIdentity();  // the clone block stays decoupled until the first clone
  cov_(kX, kX) = cov_(kY, kY) = config.initial_position_std_m * config.initial_position_std_m;
  cov_(kYaw, kYaw) = config.initial_yaw_std_rad * config.initial_yaw_std_rad;
  cov_(kBias, kBias) = config.initial_gyro_bias_std_radps * config.initial_gyro_bias_std_radps;
}

UpdateResult PoseEkf::bad_input() {
  ++counters_.bad_input;
  return {UpdateStatus::kBadInput, 0.0};
}

hal::Pose2 PoseEkf::pose() const { return {mean_(kX), mean_(kY), mean_(kYaw)}; }
Eigen::Matrix3d PoseEkf::pose_covariance() const { return cov_.topLeftCorner<3, 3>(); }
Eigen::Matrix4d PoseEkf::covariance() const { return cov_.topLeftCorner<4, 4>(); }

UpdateResult PoseEkf::predict_odometry(const hal::Pose2& delta_base, hal::Stamp stamp) {
  if (config_.mode == PoseEkfMode::kScanMatcherOnly) {
    ++counters_.ignored_by_mode;
    return {UpdateStatus::kIgnoredByMode, 0.0};
  }
  if (!finite(delta_base) || !std::isfinite(stamp)) return bad_input();
  // Variance proportional to the increment's length and turn: independent
  // random wheel errors add up as a random walk, so the sum over many small
  // increments equals that of one large one and the rate does not matter.
  const double ds = std::hypot(delta_base.x_m, delta_base.y_m);
  const double dyaw = std::abs(delta_base.yaw_rad);
  const Eigen::Vector3d var(config_.odom_along_var_m2_per_m * ds + config_.odom_min_var,
                            config_.odom_lateral_var_m2_per_m * ds + config_.odom_min_var,
                            config_.odom_yaw_var_rad2_per_m * ds + config_.odom_yaw_var_rad2_per_rad * dyaw +
                                config_.odom_min_var);
  predict_increment({delta_base.x_m, delta_base.y_m, delta_base.yaw_rad}, var.asDiagonal(), stamp);
  return {UpdateStatus::kApplied, 0.0};
}

UpdateResult PoseEkf::update_gyro(double yaw_rate_radps, double dt_s) {
  if (!std::isfinite(yaw_rate_radps) || !std::isfinite(dt_s) || dt_s <= 0.0 || dt_s > config_.gyro_max_dt_s)
    return bad_input();
  // Integrated, not applied: the yaw increment it measures is the one the
  // next prediction makes (see predict_increment).
  gyro_sum_rad_ += yaw_rate_radps * dt_s;
  gyro_dt_s_ += dt_s;
  return {UpdateStatus::kApplied, 0.0};
}

void PoseEkf::predict_increment(const Eigen::Vector3d& u, const Eigen::Matrix3d& Q_u, hal::Stamp stamp) {
  // Augment the state with the increment u ~ N(u, Q_u): z = [state; clone; u].
  constexpr int N = kAugDim + 3, kU = kAugDim;
  Eigen::Matrix<double, N, 1> z;
  z << mean_, u;
  Eigen::Matrix<double, N, N> P = Eigen::Matrix<double, N, N>::Zero();
  P.topLeftCorner<kAugDim, kAugDim>() = cov_;
  P.bottomRightCorner<3, 3>() = Q_u;
  const double T = gyro_dt_s_;
  if (T > 0.0) {
    // Gyro integral = u_yaw + bias * T + white noise: a linear measurement
    // of the increment's yaw and the bias, fused before the increment is
    // applied, so the gyro and the odometry (or scan) yaw are not counted twice.
    Eigen::Matrix<double, 1, N> H = Eigen::Matrix<double, 1, N>::Zero();
    H(kU + 2) = 1.0;
    H(kBias) = T;
    const double noise = config_.gyro_rate_noise_radps_per_sqrt_hz;
    const Eigen::Matrix<double, 1, 1> R(noise * noise * T);
    const Eigen::Matrix<double, 1, 1> nu(gyro_sum_rad_ - (z(kU + 2) + z(kBias) * T));
    const Eigen::Matrix<double, 1, 1> S = H * P * H.transpose() + R;
    kalman_update<N, 1>(z, P, H, nu, R, S);
  }
  gyro_sum_rad_ = gyro_dt_s_ = 0.0;

  // Compose the pose with the increment (base frame of the earlier pose).
  const double yaw = z(kYaw);
  const Eigen::Vector2d du(z(kU), z(kU + 1));
  Eigen::Matrix<double, kAugDim, N> G = Eigen::Matrix<double, kAugDim, N>::Zero();
  G.leftCols<kAugDim>().setIdentity();
  G.block<2, 1>(kX, kYaw) = rot_dot(yaw) * du;
  G.block<2, 2>(kX, kU) = rot(yaw);
  G(kYaw, kU + 2) = 1.0;
  const Eigen::Vector2d p = Eigen::Vector2d(z(kX), z(kY)) + rot(yaw) * du;
  mean_ = z.head<kAugDim>();
  mean_(kX) = p.x();
  mean_(kY) = p.y();
  mean_(kYaw) = hal::wrap_angle(yaw + z(kU + 2));
  cov_ = G * P * G.transpose();
  // The bias walks with the time the gyro covered (its sample intervals,
  // not stamp differences).
  const double walk = config_.gyro_bias_walk_radps_per_sqrt_s;
  cov_(kBias, kBias) += walk * walk * T;
  cov_ = 0.5 * (cov_ + cov_.transpose()).eval();
  stamp_ = has_stamp_ ? std::max(stamp_, stamp) : stamp;
  has_stamp_ = true;
  ++counters_.predictions;
}

UpdateResult PoseEkf::update_magnetometer(double yaw_rad, hal::Stamp stamp) {
  if (!std::isfinite(yaw_rad) || !std::isfinite(stamp)) return bad_input();
  if (has_stamp_ && std::abs(stamp - stamp_) > config_.max_update_lag_s) {
    ++counters_.stale;
    return {UpdateStatus::kStale, 0.0};
  }
  Eigen::Matrix<double, 1, kAugDim> H = Eigen::Matrix<double, 1, kAugDim>::Zero();
  H(kYaw) = 1.0;
  const Eigen::Matrix<double, 1, 1> R(config_.mag_yaw_std_rad * config_.mag_yaw_std_rad);
  const Eigen::Matrix<double, 1, 1> nu(hal::wrap_angle(yaw_rad - config_.mag_yaw_of_odom_rad - mean_(kYaw)));
  const Eigen::Matrix<double, 1, 1> S = H * cov_ * H.transpose() + R;
  const double d2 = nu(0) * nu(0) / S(0);
  // An interference zone shifts the reading by tens of degrees: far outside
  // what the heading's own uncertainty allows, so the gate catches it.
  if (d2 > config_.mag_gate_chi2) {
    ++counters_.magnetometer_rejected;
    return {UpdateStatus::kRejectedGate, d2};
  }
  kalman_update<kAugDim, 1>(mean_, cov_, H, nu, R, S);
  mean_(kYaw) = hal::wrap_angle(mean_(kYaw));
  mean_(kClone + 2) = hal::wrap_angle(mean_(kClone + 2));
  if (!has_stamp_) stamp_ = stamp;
  has_stamp_ = true;
  ++counters_.magnetometer_applied;
  return {UpdateStatus::kApplied, d2};
}

void PoseEkf::clone_pose() {
  // The clone is the same random variable as the pose now: copy its mean,
  // its covariance and its cross-covariances (Roumeliotis & Burdick eq. 6).
  mean_.segment<3>(kClone) = mean_.head<3>();
  cov_.block<3, kAugDim>(kClone, 0) = cov_.block<3, kAugDim>(kX, 0);
  cov_.block<kAugDim, 3>(0, kClone) = cov_.block<kAugDim, 3>(0, kX);
  cov_.block<3, 3>(kClone, kClone) = cov_.block<3, 3>(kX, kX);
  has_clone_ = true;
}

UpdateResult PoseEkf::mark_scan_reference(hal::Stamp stamp) {
  if (config_.mode == PoseEkfMode::kOdometryOnly) {
    ++counters_.ignored_by_mode;
    return {UpdateStatus::kIgnoredByMode, 0.0};
  }
  if (!std::isfinite(stamp)) return bad_input();
  // Without odometry the increments chain directly: no clone is needed.
  if (config_.mode == PoseEkfMode::kOdometryAndScanMatcher) clone_pose();
  if (has_stamp_ && std::abs(stamp - stamp_) > config_.max_update_lag_s) {
    ++counters_.stale;
    return {UpdateStatus::kStale, 0.0};
  }
  return {UpdateStatus::kApplied, 0.0};
}

UpdateResult PoseEkf::update_scan_match(const hal::Pose2& delta_base, const Eigen::Matrix3d& covariance,
                                        hal::Stamp stamp) {
  if (config_.mode == PoseEkfMode::kOdometryOnly) {
    ++counters_.ignored_by_mode;
    return {UpdateStatus::kIgnoredByMode, 0.0};
  }
  if (!finite(delta_base) || !std::isfinite(stamp) || !is_spd(covariance)) return bad_input();
  const Eigen::Matrix3d R = 0.5 * config_.scan_covariance_scale * (covariance + covariance.transpose());
  if (config_.mode == PoseEkfMode::kScanMatcherOnly) {
    // The increment is the motion model: nothing else says how we moved.
    predict_increment({delta_base.x_m, delta_base.y_m, delta_base.yaw_rad}, R, stamp);
    ++counters_.scan_applied;
    return {UpdateStatus::kApplied, 0.0};
  }
  if (!has_clone_) {
    clone_pose();
    return {UpdateStatus::kNoReference, 0.0};
  }
  if (has_stamp_ && std::abs(stamp - stamp_) > config_.max_update_lag_s) {
    ++counters_.stale;
    clone_pose();
    return {UpdateStatus::kStale, 0.0};
  }
  // h = clone^-1 (+) pose: the current pose in the reference pose's frame.
  const double cyaw = mean_(kClone + 2);
  const Eigen::Vector2d dp(mean_(kX) - mean_(kClone), mean_(kY) - mean_(kClone + 1));
  const Eigen::Matrix2d Rt = rot(cyaw).transpose();
  Eigen::Matrix<double, 3, kAugDim> H = Eigen::Matrix<double, 3, kAugDim>::Zero();
  H.block<2, 2>(0, kX) = Rt;
  H.block<2, 2>(0, kClone) = -Rt;
  H.block<2, 1>(0, kClone + 2) = rot_dot(cyaw).transpose() * dp;
  H(2, kYaw) = 1.0;
  H(2, kClone + 2) = -1.0;
  const Eigen::Vector2d h_t = Rt * dp;
  const Eigen::Vector3d nu(delta_base.x_m - h_t.x(), delta_base.y_m - h_t.y(),
                           hal::wrap_angle(delta_base.yaw_rad - (mean_(kYaw) - cyaw)));
  const Eigen::Matrix3d S = H * cov_ * H.transpose() + R;
  const double d2 = nu.dot(S.ldlt().solve(nu));
  UpdateResult result{UpdateStatus::kRejectedGate, d2};
  if (d2 > config_.scan_gate_chi2) {
    ++counters_.scan_rejected;
  } else {
    kalman_update<kAugDim, 3>(mean_, cov_, H, nu, R, S);
    mean_(kYaw) = hal::wrap_angle(mean_(kYaw));
    ++counters_.scan_applied;
    result.status = UpdateStatus::kApplied;
  }
  clone_pose();  // incremental matching: this scan is the next reference
  return result;
}

}  // namespace aimbot::stack
