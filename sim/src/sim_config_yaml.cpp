#include "aimbot/sim/sim_config_yaml.hpp"

#include "aimbot/hal/error.hpp"

namespace aimbot::sim {

using io::CheckedYaml;

void read_lidar_config(const CheckedYaml& y, LidarConfig& c) {
  c.enabled = y.boolean("enabled", c.enabled);
  c.rate_hz = y.number("rate_hz", c.rate_hz, 0.1, 100.0);
  c.fov_deg = y.number("fov_deg", c.fov_deg, 1.0, 360.0);
  c.resolution_deg = y.number("resolution_deg", c.resolution_deg, 0.05, 10.0);
  c.range_min_m = y.number("range_min_m", c.range_min_m, 0.0, 10.0);
  c.range_max_m = y.number("range_max_m", c.range_max_m, 0.5, 100.0);
  c.noise_std_m = y.number("noise_std_m", c.noise_std_m, 0.0, 1.0);
  c.dropout_prob = y.number("dropout_prob", c.dropout_prob, 0.0, 1.0);
  if (c.range_min_m >= c.range_max_m) throw input_error(y.file(), y.where("range_min_m"), "must be below range_max_m");
}

void read_camera_config(const CheckedYaml& y, CameraConfig& c, double& rate_hz) {
  c.enabled = y.boolean("enabled", c.enabled);
  rate_hz = y.number("rate_hz", rate_hz, 0.0, 60.0);
  c.width_px = y.integer("width_px", c.width_px, 8, 4096);
  c.height_px = y.integer("height_px", c.height_px, 8, 4096);
  if (c.width_px % 4 != 0 || c.height_px % 2 != 0)
    throw input_error(y.file(), y.where("width_px"), "width must be a multiple of 4 and height of 2");
  c.hfov_deg = y.number("hfov_deg", c.hfov_deg, 1.0, 170.0);
  c.vfov_deg = y.number("vfov_deg", c.vfov_deg, 1.0, 170.0);
  c.range_min_m = y.number("range_min_m", c.range_min_m, 0.0, 20.0);
  c.range_max_m = y.number("range_max_m", c.range_max_m, 0.1, 50.0);
  if (c.range_min_m >= c.range_max_m) throw input_error(y.file(), y.where("range_min_m"), "must be below range_max_m");
  c.depth_noise_k = y.number("depth_noise_k", c.depth_noise_k, 0.0, 0.1);
  c.disparity_subpixel = y.number("disparity_subpixel", c.disparity_subpixel, 0.0, 64.0);
  c.grazing_max_deg = y.number("grazing_max_deg", c.grazing_max_deg, 1.0, 90.0);
  c.edge_jump_m = y.number("edge_jump_m", c.edge_jump_m, 0.0, 10.0);
  c.auto_exposure = y.boolean("auto_exposure", c.auto_exposure);
  c.exposure_log_std = y.number("exposure_log_std", c.exposure_log_std, 0.0, 1.0);
  c.white_balance_std = y.number("white_balance_std", c.white_balance_std, 0.0, 0.5);
}

void read_imu_config(const CheckedYaml& y, ImuConfig& c) {
  c.enabled = y.boolean("enabled", c.enabled);
  c.rate_hz = y.number("rate_hz", c.rate_hz, 0.1, 1000.0);
  c.gyro_noise_std_radps = y.number("gyro_noise_std_radps", c.gyro_noise_std_radps, 0.0, 1.0);
  c.gyro_bias_std_radps = y.number("gyro_bias_std_radps", c.gyro_bias_std_radps, 0.0, 1.0);
  c.accel_noise_std_mps2 = y.number("accel_noise_std_mps2", c.accel_noise_std_mps2, 0.0, 10.0);
  c.mag_yaw_noise_std_deg = y.number("mag_yaw_noise_std_deg", c.mag_yaw_noise_std_deg, 0.0, 90.0);
  for (const CheckedYaml& z : y.child_list("magnetic_zones")) {
    MagneticZone m;
    m.x_min_m = z.number("x_min_m", -1e4, 1e4);
    m.x_max_m = z.number("x_max_m", -1e4, 1e4);
    m.y_min_m = z.number("y_min_m", -1e4, 1e4);
    m.y_max_m = z.number("y_max_m", -1e4, 1e4);
    m.yaw_offset_deg = z.number("yaw_offset_deg", -180.0, 180.0);
    if (m.x_min_m > m.x_max_m || m.y_min_m > m.y_max_m) throw input_error(z.file(), z.where("x_min_m"), "min above max");
    c.zones.push_back(m);
  }
}

void read_drive_config(const CheckedYaml& y, DriveConfig& c) {
  c.slip_std = y.number("slip_std", c.slip_std, 0.0, 0.5);
  c.slip_tau_s = y.number("slip_tau_s", c.slip_tau_s, 0.001, 100.0);
  c.right_wheel_radius_scale = y.number("right_wheel_radius_scale", c.right_wheel_radius_scale, 0.8, 1.2);
  c.track_scale = y.number("track_scale", c.track_scale, 0.8, 1.2);
}

MovingObstacle read_obstacle(const CheckedYaml& o) {
  MovingObstacle m;
  m.shape.radius_m = o.number("radius_m", m.shape.radius_m, 0.01, 5.0);
  m.shape.height_m = o.number("height_m", m.shape.height_m, 0.01, 5.0);
  m.speed_mps = o.number("speed_mps", m.speed_mps, 0.0, 5.0);
  m.yields = o.boolean("yields", m.yields);
  m.yield_gap_m = o.number("yield_gap_m", m.yield_gap_m, 0.0, 5.0);
  m.yield_patience_s = o.number("yield_patience_s", m.yield_patience_s, 0.0, 3600.0);
  for (const auto& [x, yy] : o.points("waypoints")) m.waypoints_m.emplace_back(x, yy);
  if (m.waypoints_m.empty()) throw input_error(o.file(), o.where("waypoints"), "needs at least one point");
  return m;
}

}  // namespace aimbot::sim
