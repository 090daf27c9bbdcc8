// The simulator's settings from YAML (a scenario's `sensors:`, `base:` and
// `obstacles:` blocks), every key checked; errors name the file and key.
// Keys left to the caller in a block (a harness's capture keys in
// `sensors.camera`) are checked by its reject_unknown_keys().
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/sim/physics.hpp"
#include "aimbot/sim/sensors.hpp"

namespace aimbot::sim {

void read_lidar_config(const io::CheckedYaml& y, LidarConfig& c);
// rate_hz: frames per second (0: only on request).
void read_camera_config(const io::CheckedYaml& y, CameraConfig& c, double& rate_hz);
void read_imu_config(const io::CheckedYaml& y, ImuConfig& c);
void read_drive_config(const io::CheckedYaml& y, DriveConfig& c);
MovingObstacle read_obstacle(const io::CheckedYaml& y);

}  // namespace aimbot::sim
