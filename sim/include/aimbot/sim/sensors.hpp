// Sensor models: a SICK LMS100 LiDAR, an ASUS Xtion RGB-D camera and an IMU
// with a magnetometer. Each is a config (plain values, checked by the
// scenario loader) plus a pure function of the scene, the sensor pose and an
// Rng, so readings are reproducible from the seed.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "aimbot/hal/types.hpp"
#include "aimbot/sim/rng.hpp"
#include "aimbot/sim/scene.hpp"

namespace aimbot::sim {

struct LidarConfig {
  bool enabled = true;
  double rate_hz = 25.0;
  double fov_deg = 270.0;
  double resolution_deg = 0.5;   // 541 beams over 270 degrees
  double range_min_m = 0.05;
  double range_max_m = 18.0;
  double noise_std_m = 0.012;    // LMS100 statistical error (1 sigma)
  double dropout_prob = 0.002;   // beam returns NaN
  double max_range_prob = 0.001; // spurious no-return (+inf)
};

class LidarModel {
 public:
  explicit LidarModel(const LidarConfig& config);
  int beam_count() const { return static_cast<int>(directions_laser_.size()); }
  // One scan from `T_world_laser`. Noise-free when config noise terms are 0.
  hal::LaserScan scan(const Scene& scene, const Eigen::Isometry3d& T_world_laser, hal::Stamp stamp, Rng& rng) const;

 private:
  LidarConfig config_;
  std::vector<Eigen::Vector3f> directions_laser_;
};

struct CameraConfig {
  bool enabled = true;
  int width_px = 640;
  int height_px = 480;
  double hfov_deg = 58.0;
  double vfov_deg = 45.0;
  double range_min_m = 0.5;
  double range_max_m = 4.0;
  double depth_noise_k = 0.0015;  // sigma_z = k * z^2 (Khoshelham & Elberink 2012)
  double baseline_m = 0.075;      // for disparity quantization
  double disparity_subpixel = 8;  // 1/8 pixel steps; 0 turns quantization off
  double grazing_max_deg = 78.0;  // beyond this incidence the pixel is invalid
  double edge_jump_m = 0.10;      // depth jump to a neighbour that invalidates a pixel
  double light_ambient = 0.45;    // shading = ambient + (1 - ambient) * |cos|
  bool auto_exposure = true;      // per-frame gain and white balance
  double exposure_log_std = 0.12; // log-normal gain
  double white_balance_std = 0.04;
};

// Colour gains applied to one frame (evaluation code may log them).
struct ColourGains {
  float exposure = 1.0f;
  Eigen::Vector3f white_balance = Eigen::Vector3f::Ones();
};

class RgbdModel {
 public:
  explicit RgbdModel(const CameraConfig& config);
  const hal::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // `T_world_optical` is the optical frame (z forward, x right, y down).
  hal::RgbdFrame render(const Scene& scene, const Eigen::Isometry3d& T_world_optical, hal::Stamp stamp, Rng& rng,
                        ColourGains* gains_out = nullptr) const;
  // The same into `frame`, reusing its buffers (no allocation when it already
  // has the right size): for callers that render many frames.
  void render_into(const Scene& scene, const Eigen::Isometry3d& T_world_optical, hal::Stamp stamp, Rng& rng,
                   hal::RgbdFrame& frame, ColourGains* gains_out = nullptr) const;
  // The bare pass a benchmark compares against: the same rays, distance only.
  void primary_rays_only(const Scene& scene, const Eigen::Isometry3d& T_world_optical, std::vector<float>& t) const;
  // Ground truth for evaluation: the exact depth (m) of every pixel, row
  // major: no noise, quantization or validity gates; +inf where nothing is
  // hit within 1.5 x range_max_m.
  void true_depth(const Scene& scene, const Eigen::Isometry3d& T_world_optical, std::vector<float>& depth_m) const;

  // A factor on every later frame's exposure (an injected fault; 1 = none).
  void set_exposure_scale(float scale) { exposure_scale_ = scale; }

 private:
  CameraConfig config_;
  hal::CameraIntrinsics intrinsics_;
  std::vector<Eigen::Vector3f> directions_optical_;  // z = 1, in tile order
  std::vector<int> pixel_of_ray_;                    // tile order -> row-major index
  std::vector<float> inv_norm_;                      // 1 / |direction|
  std::vector<float> z_of_disparity_step_;           // depth of each 1/sub px step
  float exposure_scale_ = 1.0f;
};

// An area where the magnetometer's yaw is pulled off by steel in the walls.
struct MagneticZone {
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
  double yaw_offset_deg = 0;
};

struct ImuConfig {
  bool enabled = true;
  double rate_hz = 100.0;
  double gyro_noise_std_radps = 0.002;
  double gyro_bias_std_radps = 0.003;  // initial bias drawn once per run
  double accel_noise_std_mps2 = 0.05;
  double mag_yaw_noise_std_deg = 0.5;
  std::vector<MagneticZone> zones;
};

struct ImuTruth {
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  // body frame
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();  // body frame, gravity excluded
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

class ImuModel {
 public:
  ImuModel(const ImuConfig& config, Rng& rng);  // draws the run's gyro bias
  hal::ImuSample sample(const ImuTruth& truth, hal::Stamp stamp, Rng& rng) const;
  double gyro_bias_radps() const { return gyro_bias_radps_; }

 private:
  ImuConfig config_;
  double gyro_bias_radps_ = 0.0;
};

}  // namespace aimbot::sim
