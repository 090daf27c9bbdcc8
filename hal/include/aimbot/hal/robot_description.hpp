// The robot's geometry and limits, read from its URDF (liburdfdom).
// Contract: all transforms are rigid, in metres; the PTU chain is
// base_link -> ptu (fixed) -> ptu_attachment (pan about z) ->
// camera_link (tilt about y) -> camera_optical_frame (fixed).
#pragma once

#include <string>

#include <Eigen/Geometry>

namespace aimbot::hal {

// What the base can do: the drivers' and the simulator's hard limits, which
// the controller must plan within (it may use less). From the URDF's
// <aimbot_base> element (URDF has none for these).
struct BaseLimits {
  double max_linear_mps = 0.6;
  double max_angular_radps = 1.2;
  double max_linear_accel_mps2 = 1.0;
  double max_angular_accel_radps2 = 3.0;
};

struct RobotDescription {
  std::string source_path;
  double wheel_radius_m = 0.15;
  double track_m = 0.5;             // distance between the wheel contact points
  double base_link_height_m = 0.15; // base_footprint -> base_link z
  double body_radius_m = 0.3;       // collision envelope (cylinder)
  double body_height_m = 1.1;
  double body_center_z_m = 0.55;    // above the floor
  Eigen::Isometry3d T_base_laser = Eigen::Isometry3d::Identity();  // base_link -> laser
  Eigen::Isometry3d T_base_ptu = Eigen::Isometry3d::Identity();    // base_link -> ptu
  Eigen::Isometry3d T_ptu_pan = Eigen::Isometry3d::Identity();     // joint origin of ptu_pan
  Eigen::Isometry3d T_pan_tilt = Eigen::Isometry3d::Identity();    // joint origin of ptu_tilt
  Eigen::Isometry3d T_camlink_optical = Eigen::Isometry3d::Identity();
  double pan_min_rad = 0, pan_max_rad = 0, tilt_min_rad = 0, tilt_max_rad = 0;
  double ptu_speed_radps = 1.0;
  int encoder_counts_per_rev = 4000;  // per wheel revolution, from <aimbot_base>
  BaseLimits limits;

  // base_link -> camera_optical_frame for the given joint angles.
  Eigen::Isometry3d T_base_camera(double pan_rad, double tilt_rad) const;
  // base_footprint -> laser.
  Eigen::Isometry3d T_footprint_laser() const;
};

// Throws aimbot::InputError naming the file and the link/joint on a missing
// file, unparsable XML, a missing frame of the chain above, or a value out of
// its range (a wheel radius of 1e308 is an error, not a robot). The
// <aimbot_base> element is required; its attributes:
// encoder_counts_per_rev, max_linear_mps, max_angular_radps,
// max_linear_accel_mps2, max_angular_accel_radps2.
RobotDescription load_robot_description(const std::string& urdf_path);

}  // namespace aimbot::hal
