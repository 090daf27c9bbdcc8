#include "compare_pose_command.hpp"

#include <cmath>
#include <cstdio>

#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/stack/amcl.hpp"
#include "aimbot/stack/graph_slam.hpp"
#include "aimbot/stack/mapping_pipeline.hpp"
#include "aimbot/stack/pose_ekf.hpp"
#include "aimbot/stack/scan_matcher.hpp"
#include "aimbot/stack/wheel_odometry.hpp"
#include "scripted_harness.hpp"
#include "scenario.hpp"

namespace aimbot::tools {
namespace {

using stack::between;
using stack::compose;
using stack::inverse;

struct Track {
  const char* name;
  std::vector<hal::StampedPose> poses;
  void add(double t, const hal::Pose2& p) { poses.push_back(io::pose2_to_stamped(t, p)); }
};

stack::PoseEkfConfig ekf_config(stack::PoseEkfMode mode) {
  stack::PoseEkfConfig c;
  c.mode = mode;
  return c;
}

}  // namespace

int compare_pose_command(const std::string& scenario_path) {
  const Scenario sc = load_scenario(scenario_path);
  const sim::World world = sim::load_world(sc.world_path);
  const hal::RobotDescription robot = hal::load_robot_description(sc.robot_path);
  sim::SimConfig cfg = sc.sim;
  cfg.camera.enabled = false;
  sim::Simulator s(world, robot, cfg, sc.start, sc.obstacles);

  const Eigen::Isometry3d T_fl = robot.T_footprint_laser();
  const hal::Pose2 mount{T_fl.translation().x(), T_fl.translation().y(), std::atan2(T_fl(1, 0), T_fl(0, 0))};
  // Every estimator starts at the odom origin (it does not know the start).
  stack::WheelOdometry odo({robot.wheel_radius_m, robot.track_m, robot.encoder_counts_per_rev});
  odo.update(s.drive_base().ticks());
  stack::PoseEkf ekf(ekf_config(stack::PoseEkfMode::kOdometryAndScanMatcher));
  stack::ScanMatcher matcher;
  stack::GraphSlam slam;
  // The original robot's best pipeline: scan matcher + EKF + graph SLAM.
  stack::MappingPipeline pipeline(mount);
  // Localization in the saved (here: ground-truth) map from the known start,
  // fed by three odometry sources, as the original robot's AMCL comparison.
  const sim::Scene scene(world, {});
  const hal::OccupancyGrid map = sim::occupancy_slice(scene, T_fl.translation().z(), 0.05);
  const Eigen::Matrix3d start_cov = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.03 * 0.03).asDiagonal();
  stack::Amcl amcl_odo(map, mount), amcl_sm(map, mount), amcl_ekf(map, mount);
  for (stack::Amcl* a : {&amcl_odo, &amcl_sm, &amcl_ekf}) a->initialize(sc.start, start_cov);
  Track l_odo{"AMCL fed by wheel odometry", {}}, l_sm{"AMCL fed by the scan matcher alone", {}},
      l_ekf{"AMCL fed by the EKF (scan matcher + odometry + IMU)", {}};
  hal::Pose2 matcher_pose;  // scan matcher alone: chained increments, zero-motion guesses
  Track truth{"ground truth", {}}, t_odo{"wheel odometry", {}}, t_sm{"scan matcher alone (no odometry)", {}},
      t_ekf{"EKF odometry + scan matcher + IMU", {}}, t_slam{"graph SLAM (odometry + submaps + loops)", {}};
  bool have_reference = false;
  hal::Pose2 odo_last = odo.pose(), odo_at_scan = odo.pose();
  double imu_last = -1.0;
  std::size_t waypoint = 0;
  int loop = 0;
  bool done = sc.drive.waypoints_m.empty();
  while (s.time() < sc.duration_s && !done) {
    const hal::Pose2 p = s.true_pose();
    if ((sc.drive.waypoints_m[waypoint] - Eigen::Vector2d(p.x_m, p.y_m)).norm() < sc.drive.reach_radius_m &&
        ++waypoint == sc.drive.waypoints_m.size()) {
      waypoint = 0;
      done = ++loop >= sc.drive.loops;
    }
    s.drive_base().command(done ? hal::Twist2{}
                                : follow_waypoint(p, sc.drive.waypoints_m[waypoint], sc.drive.speed_mps,
                                                  sc.drive.yaw_rate_dps * M_PI / 180.0));
    s.step();
    const auto imu = s.imu().take_sample();
    auto scan = s.laser().take_scan();
    if (!imu && !scan) continue;
    if (imu && imu_last >= 0) ekf.update_gyro(imu->angular_velocity_radps.z(), imu->stamp - imu_last);
    if (imu) {
      imu_last = imu->stamp;
      const Eigen::Matrix3d R = imu->orientation.toRotationMatrix();
      ekf.update_magnetometer(std::atan2(R(1, 0), R(0, 0)), imu->stamp);
    }
    const hal::Pose2 odo_now = odo.update(s.drive_base().ticks());
    pipeline.add_odometry(odo_now, s.time());
    if (imu) pipeline.add_imu(*imu);
    if (scan) pipeline.add_scan(*scan);
    ekf.predict_odometry(between(odo_last, odo_now), s.time());
    odo_last = odo_now;
    if (!scan) continue;
    slam.add_scan(*scan, mount, odo_now);
    if (have_reference) {
      const hal::Pose2 guess = compose(compose(inverse(mount), between(odo_at_scan, odo_now)), mount);
      const stack::ScanMatchResult r = matcher.match(*scan, guess), r0 = matcher.match(*scan, {});
      if (r0.converged) matcher_pose = compose(matcher_pose, compose(compose(mount, r0.delta), inverse(mount)));
      if (r.converged) {
        const stack::BaseIncrement b = stack::laser_increment_to_base(r.delta, r.covariance, mount);
        ekf.update_scan_match(b.delta_base, b.covariance, scan->stamp);
      } else {
        ekf.mark_scan_reference(scan->stamp);
      }
    } else {
      ekf.mark_scan_reference(scan->stamp);
    }
    matcher.set_reference(*scan);
    have_reference = true;
    odo_at_scan = odo_now;
    const double t = scan->stamp;
    truth.add(t, s.true_pose());
    t_odo.add(t, odo_now);
    t_sm.add(t, matcher_pose);
    t_ekf.add(t, ekf.pose());
    t_slam.add(t, slam.current_pose());
    l_odo.add(t, amcl_odo.update(odo_now, *scan).T_map_base);
    l_sm.add(t, amcl_sm.update(matcher_pose, *scan).T_map_base);
    l_ekf.add(t, amcl_ekf.update(ekf.pose(), *scan).T_map_base);
  }
  slam.finish();
  pipeline.finish();
  // Graph SLAM's final (optimized) poses replace its online ones.
  const auto slam_final = slam.trajectory();
  std::printf("scenario %s: %.1f m driven, %zu scans\n", sc.name.c_str(), eval::path_length_m(truth.poses), truth.poses.size());
  std::printf("| estimator | ATE (SE2-aligned) RMSE | final position error (no alignment) | final heading error |\n|---|---|---|---|\n");
  auto row = [&](const char* name, const std::vector<hal::StampedPose>& est) {
    const auto m = eval::associate(truth.poses, est, 1e-6);
    const eval::AteResult ate = eval::ate_se2(m);
    const eval::DriftResult d = eval::drift_percent(m);
    const Eigen::Matrix3d Rt = truth.poses.back().T.linear() * truth.poses.front().T.linear().transpose();
    const Eigen::Matrix3d Re = est.back().T.linear() * est.front().T.linear().transpose();
    const double dyaw = std::abs(std::remainder(std::atan2(Re(1, 0), Re(0, 0)) - std::atan2(Rt(1, 0), Rt(0, 0)), 2 * M_PI));
    std::printf("| %s | %.3f m | %.3f m (%.2f %%) | %.2f deg |\n", name, ate.rmse_m, d.final_error_m, d.percent, dyaw * 180 / M_PI);
  };
  row(t_odo.name, t_odo.poses);
  row(t_sm.name, t_sm.poses);
  row(t_ekf.name, t_ekf.poses);
  row(t_slam.name, slam_final);
  row("scan matcher + EKF + graph SLAM (the pipeline)", pipeline.slam().trajectory());
  std::printf("\n| localization (map frame, no alignment) | RMSE | max error | final error |\n|---|---|---|---|\n");
  auto loc_row = [&](const Track& tr) {
    // Truth rows are in the world frame; the map is the world's.
    const eval::PositionErrors e = eval::position_errors(eval::associate(truth.poses, tr.poses, 1e-6));
    std::printf("| %s | %.3f m | %.3f m | %.3f m |\n", tr.name, e.rmse_m, e.max_m, e.final_m);
  };
  loc_row(l_odo);
  loc_row(l_sm);
  loc_row(l_ekf);
  return 0;
}

}  // namespace aimbot::tools
