#include <cmath>
#include <limits>

#include "aimbot/hal/error.hpp"
#include "aimbot/sim/sensors.hpp"

namespace aimbot::sim {

LidarModel::LidarModel(const LidarConfig& config) : config_(config) {
  AIMBOT_CHECK(config.resolution_deg > 0.0 && config.fov_deg > 0.0, "lidar config must be validated by the loader");
  const int beams = static_cast<int>(std::lround(config.fov_deg / config.resolution_deg)) + 1;
  const double start = -0.5 * config.fov_deg * M_PI / 180.0;
  const double step = config.resolution_deg * M_PI / 180.0;
  for (int i = 0; i < beams; ++i) {
    const double a = start + step * i;
    directions_laser_.emplace_back(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.0f);
  }
}

hal::LaserScan LidarModel::scan(const Scene& scene, const Eigen::Isometry3d& T_world_laser, hal::Stamp stamp,
                                Rng& rng) const {
  const int n = beam_count();
  hal::LaserScan s;
  s.stamp = stamp;
  s.angle_min_rad = static_cast<float>(-0.5 * config_.fov_deg * M_PI / 180.0);
  s.angle_max_rad = static_cast<float>(0.5 * config_.fov_deg * M_PI / 180.0);
  s.angle_increment_rad = static_cast<float>(config_.resolution_deg * M_PI / 180.0);
  s.scan_time_s = static_cast<float>(1.0 / config_.rate_hz);
  // All beams are cast from one pose: the LMS100's rotation during a scan
  // (40 ms at 25 Hz) is below its noise at our speeds. time_increment is kept
  // so consumers may de-skew.
  s.time_increment_s = static_cast<float>((config_.resolution_deg / 360.0) / config_.rate_hz);
  s.range_min_m = static_cast<float>(config_.range_min_m);
  s.range_max_m = static_cast<float>(config_.range_max_m);
  s.ranges_m.resize(static_cast<std::size_t>(n));
  s.intensities.resize(static_cast<std::size_t>(n));

  const Eigen::Matrix3f R = T_world_laser.linear().cast<float>();
  const Eigen::Vector3f origin = T_world_laser.translation().cast<float>();
  std::vector<Eigen::Vector3f> origins(static_cast<std::size_t>(n), origin);
  std::vector<Eigen::Vector3f> dirs(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) dirs[static_cast<std::size_t>(i)] = R * directions_laser_[static_cast<std::size_t>(i)];
  std::vector<RayHit> hits(static_cast<std::size_t>(n));
  scene.raycaster().cast(origins.data(), dirs.data(), n, 0.0f, static_cast<float>(config_.range_max_m), true,
                         hits.data());

  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i) {
    const RayHit& h = hits[static_cast<std::size_t>(i)];
    float range = h.distance_m;
    float intensity = 0.0f;
    if (std::isfinite(range)) {
      if (config_.noise_std_m > 0.0) range += static_cast<float>(rng.normal() * config_.noise_std_m);
      const Eigen::Vector3f a = scene.albedo(h);
      const float cos_inc = std::abs(h.normal_world.dot(dirs[static_cast<std::size_t>(i)]));
      intensity = 1000.0f * (0.2126f * a.x() + 0.7152f * a.y() + 0.0722f * a.z()) * cos_inc;
      if (range < config_.range_min_m) range = std::numeric_limits<float>::quiet_NaN();
      else if (range > config_.range_max_m) range = inf;
    }
    // Draw both events for every beam so the random stream's position never
    // depends on what was hit (keeps runs comparable across worlds).
    const bool dropout = rng.bernoulli(config_.dropout_prob);
    const bool spurious_max = rng.bernoulli(config_.max_range_prob);
    if (dropout) range = std::numeric_limits<float>::quiet_NaN();
    else if (spurious_max) range = inf;
    if (!std::isfinite(range)) intensity = 0.0f;
    s.ranges_m[static_cast<std::size_t>(i)] = range;
    s.intensities[static_cast<std::size_t>(i)] = intensity;
  }
  return s;
}

}  // namespace aimbot::sim
