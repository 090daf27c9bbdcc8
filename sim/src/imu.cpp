#include <cmath>

#include "aimbot/sim/sensors.hpp"

namespace aimbot::sim {

ImuModel::ImuModel(const ImuConfig& config, Rng& rng) : config_(config) {
  gyro_bias_radps_ = rng.normal() * config.gyro_bias_std_radps;
}

hal::ImuSample ImuModel::sample(const ImuTruth& truth, hal::Stamp stamp, Rng& rng) const {
  hal::ImuSample s;
  s.stamp = stamp;
  s.angular_velocity_radps = truth.angular_velocity_radps;
  for (int i = 0; i < 3; ++i) s.angular_velocity_radps[i] += rng.normal() * config_.gyro_noise_std_radps;
  s.angular_velocity_radps.z() += gyro_bias_radps_;
  // An accelerometer at rest reads +g upward (specific force).
  s.linear_acceleration_mps2 = truth.linear_acceleration_mps2 + Eigen::Vector3d(0, 0, 9.80665);
  for (int i = 0; i < 3; ++i) s.linear_acceleration_mps2[i] += rng.normal() * config_.accel_noise_std_mps2;

  double yaw = truth.yaw_rad + rng.normal() * config_.mag_yaw_noise_std_deg * M_PI / 180.0;
  for (const MagneticZone& z : config_.zones) {
    if (truth.x_m >= z.x_min_m && truth.x_m <= z.x_max_m && truth.y_m >= z.y_min_m && truth.y_m <= z.y_max_m)
      yaw += z.yaw_offset_deg * M_PI / 180.0;
  }
  // The base is planar: roll and pitch are zero up to the gravity estimate.
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::remainder(yaw, 2.0 * M_PI), Eigen::Vector3d::UnitZ()));
  return s;
}

}  // namespace aimbot::sim
