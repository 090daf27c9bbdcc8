#include "run_scenario.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "aimbot/eval/report.hpp"
#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/stack/amcl.hpp"
#include "aimbot/stack/mapping_pipeline.hpp"
#include "aimbot/stack/wheel_odometry.hpp"
#include "aimbot/eval/map_metrics.hpp"
#include "drive_controller.hpp"
#include "frame_io.hpp"
#include "sensor_digest.hpp"
#include "scan_session.hpp"
#include "plan_scenario.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;

hal::StampedPose stamped(double t, const Eigen::Isometry3d& T) { return hal::StampedPose{t, T}; }

}  // namespace

eval::MetricsReport run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  fs::create_directories(opt.out_dir);
  sim::SimConfig config = sc.sim;
  if (opt.seed) config.seed = *opt.seed;

  const sim::World world = sim::load_world(sc.world_path);
  const hal::RobotDescription robot = hal::load_robot_description(sc.robot_path);
  sim::Simulator simulator(world, robot, config, sc.start, sc.obstacles);

  stack::WheelOdometry odometry({robot.wheel_radius_m, robot.track_m, config.drive.encoder_counts_per_rev});
  const double deg = M_PI / 180.0;
  simulator.pan_tilt().command(sc.capture.pan_deg * deg, sc.capture.tilt_deg * deg);

  std::vector<hal::StampedPose> truth, odom, camera_truth;
  std::unique_ptr<stack::MappingPipeline> slam;
  // The stack's wheel odometry (shared by the SLAM and localization feeds).
  stack::WheelOdometry stack_odometry({robot.wheel_radius_m, robot.track_m, config.drive.encoder_counts_per_rev});
  const Eigen::Isometry3d& T_bl = robot.T_base_laser;
  const hal::Pose2 T_base_laser{T_bl.translation().x(), T_bl.translation().y(),
                                std::atan2(T_bl.linear()(1, 0), T_bl.linear()(0, 0))};
  // Localization in the saved map (the world's ground-truth grid).
  const hal::OccupancyGrid grid = sim::occupancy_slice(simulator.scene(), robot.T_footprint_laser().translation().z(), 0.05);
  std::unique_ptr<stack::Amcl> amcl;
  std::unique_ptr<stack::MappingPipeline> amcl_feed;
  struct LocalizationLog {
    double converged_after_m = std::numeric_limits<double>::quiet_NaN();
    double recovered_after_m = std::numeric_limits<double>::quiet_NaN();
    double kidnap_distance_m = -1.0;
    double sum_sq = 0.0, max_m = 0.0;
    int tracked = 0;
    bool tracking = false;
  } loc;
  if (sc.localization.enabled) {
    amcl = std::make_unique<stack::Amcl>(grid, T_base_laser);
    if (sc.localization.global_start) amcl->initialize_global();
    else amcl->initialize(sc.start, Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.03 * 0.03).asDiagonal());
    stack::MappingPipelineOptions po;
    po.run_slam = false;
    amcl_feed = std::make_unique<stack::MappingPipeline>(T_base_laser, po);
  }
  if (sc.slam.enabled) {
    stack::MappingPipelineOptions po;
    po.use_odometry = sc.slam.use_odometry;
    po.slam.loop_closure = sc.slam.loop_closure;
    slam = std::make_unique<stack::MappingPipeline>(T_base_laser, po);
  }
  SensorDigest digest;
  FrameWriter frames(opt.out_dir + "/frames", sc.capture.save_frames);
  std::unique_ptr<ScanSession> scan_session;
  if (sc.reconstruction.enabled) scan_session = std::make_unique<ScanSession>(sc.reconstruction, simulator.scene(), config.camera, opt.out_dir, config.seed);
  std::unique_ptr<StopScanner> stops;
  std::vector<ScanStop> stop_list = sc.scan_stops;
  if (sc.scan_stops_from_plan) {
    // The robot's scan plan on its saved map (the world's grid), from its start.
    stack::planning::ScanPlanConfig plan_config = sc.plan.config;
    plan_config.start_m = Eigen::Vector2d(sc.start.x_m, sc.start.y_m);
    const stack::planning::ScanPlan plan = stack::planning::plan_scan(grid, plan_config);
    if (plan.status != stack::planning::PlanStatus::kOk)
      throw InputError(sc.path + ": scan_stops.from_plan: " + stack::planning::to_string(plan.status) + ": " + plan.message);
    stop_list = stops_from_plan(plan, true);
  }
  if (!stop_list.empty())
    stops = std::make_unique<StopScanner>(stop_list, sc.drive.speed_mps, sc.drive.yaw_rate_dps * M_PI / 180.0,
                                          sc.drive.reach_radius_m, sc.scan_settle_s);
  Eigen::Isometry3d T_footprint_base = Eigen::Isometry3d::Identity();
  T_footprint_base.translation().z() = robot.base_link_height_m;
  std::size_t waypoint = 0;
  int loop = 0;
  bool done = sc.drive.waypoints_m.empty() && !stops;
  double next_capture_m = 0.0;
  int captured = 0;
  // Ground truth and odometry are logged at 10 Hz (every 1/10 s of steps).
  const std::int64_t log_every = std::max<std::int64_t>(1, std::llround(0.1 / simulator.dt_s()));

  auto log_poses = [&] {
    truth.push_back(stamped(simulator.time(), simulator.true_T_world_base()));
    const hal::Pose2 o = odometry.update(simulator.drive_base().ticks());
    odom.push_back(io::pose2_to_stamped(simulator.time(), o));
  };
  log_poses();
  while (simulator.time() < sc.duration_s) {
    const hal::Pose2 pose = simulator.true_pose();
    if (!done && !stops) {
      const Eigen::Vector2d goal = sc.drive.waypoints_m[waypoint];
      if ((goal - Eigen::Vector2d(pose.x_m, pose.y_m)).norm() < sc.drive.reach_radius_m) {
        if (++waypoint == sc.drive.waypoints_m.size()) {
          waypoint = 0;
          done = ++loop >= sc.drive.loops;
        }
      }
    }
    if (stops) {
      const StopScanner::Step s = stops->update(pose, simulator.pan_tilt().state().moving, simulator.time());
      if (s.ptu_rad) simulator.pan_tilt().command(s.ptu_rad->first, s.ptu_rad->second);
      if (s.trigger) simulator.trigger_camera();
      done = stops->done();
      simulator.drive_base().command(s.command);
    } else {
      simulator.drive_base().command(done ? hal::Twist2{} : follow_waypoint(pose, sc.drive.waypoints_m[waypoint], sc.drive.speed_mps, sc.drive.yaw_rate_dps * M_PI / 180.0));
    }
    if (done && simulator.time() > 0.0) break;

    if (sc.capture.every_m > 0.0 && simulator.true_distance_m() >= next_capture_m &&
        (sc.capture.max_frames == 0 || captured < sc.capture.max_frames) && !simulator.pan_tilt().state().moving) {
      simulator.trigger_camera();
      camera_truth.push_back(stamped(simulator.time(), simulator.true_T_world_camera()));
      next_capture_m += sc.capture.every_m;
      ++captured;
    }
    simulator.step();
    digest.add(simulator.drive_base().ticks());
    auto scan = simulator.laser().take_scan();
    auto imu = simulator.imu().take_sample();
    // The stack's view: wheel odometry, IMU samples and scans.
    const hal::Pose2 odom_now =
        (slam || amcl || scan_session) && (scan || imu) ? stack_odometry.update(simulator.drive_base().ticks()) : stack_odometry.pose();
    if (slam && (scan || imu)) {
      slam->add_odometry(odom_now, simulator.time());
      if (imu) slam->add_imu(*imu);
      if (scan) slam->add_scan(*scan);
    }
    if (amcl && (scan || imu)) {
      amcl_feed->add_odometry(odom_now, simulator.time());
      if (imu) amcl_feed->add_imu(*imu);
      if (scan) {
        amcl_feed->add_scan(*scan);
        const hal::Pose2 feed = sc.localization.feed == "ekf" ? amcl_feed->fused_pose() : odom_now;
        const stack::LocalizationEstimate est = amcl->update(feed, *scan);
        // Evaluation: the estimate against the truth (never fed back).
        const hal::Pose2 truth_now = simulator.true_pose();
        const double err = std::hypot(est.T_map_base.x_m - truth_now.x_m, est.T_map_base.y_m - truth_now.y_m);
        const double yaw_err = std::abs(std::remainder(est.T_map_base.yaw_rad - truth_now.yaw_rad, 2 * M_PI));
        const bool good = est.converged && err <= 0.1 && yaw_err <= 3.0 * M_PI / 180.0;
        const double travelled = simulator.true_distance_m();
        if (loc.kidnap_distance_m < 0) {
          if (good && std::isnan(loc.converged_after_m)) loc.converged_after_m = travelled;
        } else if (good && std::isnan(loc.recovered_after_m)) {
          loc.recovered_after_m = travelled - loc.kidnap_distance_m;
        }
        loc.tracking = !std::isnan(loc.kidnap_distance_m < 0 ? loc.converged_after_m : loc.recovered_after_m);
        if (loc.tracking) {
          loc.sum_sq += err * err;
          loc.max_m = std::max(loc.max_m, err);
          ++loc.tracked;
        }
      }
    }
    if (amcl && sc.localization.kidnap_at_s >= 0 && loc.kidnap_distance_m < 0 &&
        simulator.time() >= sc.localization.kidnap_at_s) {
      simulator.teleport(sc.localization.kidnap_to);
      loc.kidnap_distance_m = simulator.true_distance_m();
      waypoint = std::min<std::size_t>(static_cast<std::size_t>(sc.localization.kidnap_resume_waypoint),
                                       sc.drive.waypoints_m.size() - 1);
    }
    if (scan) digest.add(*scan);
    if (imu) digest.add(*imu);
    if (auto frame = simulator.camera().take_frame()) {
      digest.add(*frame);
      frames.write(*frame);
      if (scan_session) {
        // The robot's estimate of where the camera was: its base pose (wheel
        // odometry or SLAM) through the TF chain at the PTU's reported angles.
        const hal::Pose2 base = sc.reconstruction.pose_source == "slam" ? slam->slam().current_pose() : stack_odometry.pose();
        const Eigen::Isometry3d T_est_base = io::pose2_to_stamped(0.0, base).T;
        scan_session->record(*frame, T_est_base * T_footprint_base * frame->T_base_camera,
                             simulator.true_T_world_camera_at_last_frame());
      }
    }
    if (simulator.step_index() % log_every == 0) log_poses();
  }
  log_poses();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  io::write_tum(opt.out_dir + "/groundtruth.tum", truth);
  io::write_tum(opt.out_dir + "/odometry.tum", odom);
  if (!camera_truth.empty()) io::write_tum(opt.out_dir + "/camera_groundtruth.tum", camera_truth);

  eval::MetricsReport report;
  report.scenario = sc.name;
  const auto matched = eval::associate(truth, odom, 1e-6);
  const eval::DriftResult drift = eval::drift_percent(matched);
  report.set("path_length_m", eval::path_length_m(truth));
  report.set("collisions", simulator.collisions());
  report.set("contact_time_s", simulator.contact_time_s());
  report.set("odometry_drift_pct", drift.percent);
  report.set("odometry_final_error_m", drift.final_error_m);
  report.set("odometry_ate_se2_m", eval::ate_se2(matched).rmse_m);
  report.set("drive_completed", done ? 1.0 : 0.0);
  report.set("sim_time_s", simulator.time());
  report.set("wall_time_s", wall_s);
  report.set("real_time_factor", simulator.time() / std::max(wall_s, 1e-9));
  report.set("lidar_scans", static_cast<double>(simulator.scans_taken()));
  report.set("camera_frames", static_cast<double>(simulator.frames_taken()));
  // The digest as two exact 32-bit halves (JSON numbers are doubles).
  report.set("sensor_digest_hi", static_cast<double>(digest.value() >> 32));
  report.set("sensor_digest_lo", static_cast<double>(digest.value() & 0xFFFFFFFFu));
  io::write_map(grid, opt.out_dir + "/groundtruth_map.yaml");
  if (amcl) {
    report.set("amcl_converged_after_m", loc.converged_after_m);
    if (sc.localization.kidnap_at_s >= 0) report.set("amcl_recovered_after_m", loc.recovered_after_m);
    report.set("amcl_tracking_rmse_m", loc.tracked ? std::sqrt(loc.sum_sq / loc.tracked) : std::numeric_limits<double>::quiet_NaN());
    report.set("amcl_tracking_max_m", loc.tracked ? loc.max_m : std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<eval::TrajectoryLayer> slam_layers;
  std::optional<hal::OccupancyGrid> robot_map;
  if (slam) {
    slam->finish();
    const auto est = slam->slam().trajectory();
    io::write_tum(opt.out_dir + "/slam_trajectory.tum", est);
    const hal::OccupancyGrid slam_map = slam->slam().map();
    robot_map = slam_map;
    io::write_map(slam_map, opt.out_dir + "/slam_map.yaml");
    // Scans (25 Hz) and truth (10 Hz) share a stamp every 0.2 s.
    const eval::AteResult ate = eval::ate_se2(eval::associate(truth, est, 1e-6));
    report.set("slam_ate_se2_m", ate.rmse_m);
    report.set("slam_ate_max_m", ate.max_m);
    // Against the cells the LiDAR could have seen from the driven path (a
    // hall seen only through its doors is not a mapping error).
    std::vector<hal::StampedPose> every_half_second;
    for (std::size_t i = 0; i < truth.size(); i += 5) every_half_second.push_back(truth[i]);
    const auto seen = eval::observable_cells(grid, every_half_second, robot.T_footprint_laser(),
                                             config.lidar.range_max_m,
                                             config.lidar.fov_deg * M_PI / 180.0, 0.5 * M_PI / 180.0);
    report.set("slam_map_iou", eval::map_iou(grid, slam_map, ate.T_ref_est, 1, &seen));
    report.set("slam_map_iou_all_cells", eval::map_iou(grid, slam_map, ate.T_ref_est));
    report.set("slam_loop_closures", static_cast<double>(slam->slam().stats().loop_closures));
    report.set("slam_loop_searches", static_cast<double>(slam->slam().stats().loop_searches));
    report.set("slam_loop_rejected", static_cast<double>(slam->slam().stats().loop_rejected));
    report.set("ekf_magnetometer_rejected", slam->ekf().counters().magnetometer_rejected);
    slam_layers.push_back({"SLAM: scan matcher + EKF + graph (aligned)", eval::transform(ate.T_ref_est, est), {30, 60, 220}});
    // The map the robot built, in its own frame, with its own trajectory.
    eval::render_map_png(slam_map, {{"SLAM trajectory (map frame)", est, {30, 60, 220}}}, opt.out_dir + "/slam_map.png");
  }
  if (scan_session) {
    // The estimate's frame (odom, or the SLAM map: the first scan's base
    // pose) starts at the robot's start pose in the world.
    scan_session->finish(truth.front().T, grid, robot_map ? &*robot_map : nullptr, robot.T_footprint_laser().translation().z(), report);
  }
  if (sc.plan.enabled)  // scan planning on the robot's map, else the true grid (plan_scenario.cpp)
    run_plan_in_scenario(sc.plan, robot_map ? *robot_map : grid, robot_map ? truth.front().T : Eigen::Isometry3d::Identity(),
                         robot_map.has_value(), sc.start, grid, simulator.scene(), config.camera, robot, opt.out_dir, report);
  for (const CriterionSpec& c : sc.criteria) report.criteria.push_back({c.metric, c.op, c.threshold, 0.0, false});
  eval::evaluate_criteria(report, sc.path);

  // Report: ground-truth map with the trajectories. Odometry lives in the
  // odom frame; the drawing puts it at the start pose to overlay the truth.
  const Eigen::Isometry3d T_world_odom = truth.front().T;
  std::vector<eval::TrajectoryLayer> layers = {{"ground truth", truth, {20, 140, 40}},
                                               {"wheel odometry", eval::transform(T_world_odom, odom), {210, 40, 40}}};
  layers.insert(layers.end(), slam_layers.begin(), slam_layers.end());
  eval::render_map_png(grid, layers, opt.out_dir + "/trajectories.png");
  eval::write_metrics_json(report, opt.out_dir + "/metrics.json");
  std::vector<std::string> images = {"trajectories.png"};
  if (slam) images.push_back("slam_map.png");
  if (sc.plan.enabled && fs::exists(opt.out_dir + "/plan.png")) images.push_back("plan.png");
  eval::write_report_html(opt.out_dir + "/report.html", report, images, "AIMBot scenario: " + sc.name);
  return report;
}

}  // namespace aimbot::tools
