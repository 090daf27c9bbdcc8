#include "commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"
#include "frame_io.hpp"
#include "scenario.hpp"

namespace aimbot::tools {

void sense(const SenseOptions& o) {
  io::make_output_dir(o.out_dir);
  const sim::World world = sim::load_world(o.world_path);
  const hal::RobotDescription robot = hal::load_robot_description(default_robot_path());
  sim::SimConfig config;
  config.seed = o.seed;
  sim::Simulator s(world, robot, config, hal::Pose2{o.x_m, o.y_m, o.yaw_deg * M_PI / 180.0});
  s.pan_tilt().command(o.pan_deg * M_PI / 180.0, o.tilt_deg * M_PI / 180.0);
  // Let the servos reach their angles (at most 0.21 s per 60 degrees).
  while (s.pan_tilt().state().moving) s.step();
  s.camera().request_capture();
  s.step();  // a fresh scan and IMU sample at the same pose (the base is still)
  const auto scan = s.laser().take_scan();
  const auto frame = s.camera().take_frame();
  const auto imu = s.imu().take_sample();
  if (scan) {
    write_scan_csv(*scan, o.out_dir + "/scan.csv");
    write_scan_png(*scan, o.out_dir + "/scan.png");
  }
  if (frame) {
    write_depth_png(*frame, o.out_dir + "/depth.png");
    write_colour_png(*frame, o.out_dir + "/colour.png");
    // Raw depth (no smoothing): the reading as the sensor gave it.
    io::write_pcd(o.out_dir + "/cloud.pcd", stack::rgbd_to_cloud(*frame, 1, stack::DepthSmoothing{0}), s.true_T_world_camera_at_last_frame());
  }
  if (imu) {
    std::ostringstream f;
    f << "stamp " << imu->stamp << "\nangular_velocity_radps " << imu->angular_velocity_radps.transpose()
      << "\nlinear_acceleration_mps2 " << imu->linear_acceleration_mps2.transpose() << "\norientation_xyzw "
      << imu->orientation.coeffs().transpose() << "\n";
    io::write_file_atomic(o.out_dir + "/imu.txt", f.str());
  }
  std::printf("wrote scan.csv scan.png depth.png colour.png cloud.pcd imu.txt to %s\n", o.out_dir.c_str());
}

void export_world(const std::string& world_path, const std::string& out_dir, double resolution_m, double spacing_m) {
  io::make_output_dir(out_dir);
  const sim::World world = sim::load_world(world_path);
  const hal::RobotDescription robot = hal::load_robot_description(default_robot_path());
  const sim::Scene scene(world, {});
  const double laser_z = robot.T_footprint_laser().translation().z();
  io::write_map(sim::occupancy_slice(scene, laser_z, resolution_m), out_dir + "/map.yaml");
  const auto points = sim::sample_surface(scene, spacing_m, 1);
  sim::write_surface_ply(points, out_dir + "/surface.ply");
  std::printf("wrote %s/map.yaml (+pgm, sliced at %.2f m) and surface.ply (%zu points)\n", out_dir.c_str(), laser_z,
              points.size());
}

}  // namespace aimbot::tools
