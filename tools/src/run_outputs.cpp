#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "aimbot/eval/map_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/eval/navigation_metrics.hpp"
#include "aimbot/eval/report.hpp"
#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/io/tum.hpp"
#include "mission_timeline.hpp"
#include "mission_outputs.hpp"
#include "plan_command.hpp"
#include "plan_scenario.hpp"

namespace aimbot::tools {
namespace {

using stack::robot::LocalizationMode;

void score_base(const Observer& obs, const sim::Simulator& sim, const RunRecord& rec, eval::MetricsReport& r) {
  const auto matched = eval::associate(obs.truth(), obs.wheel_odometry(), 1e-6);
  const eval::DriftResult drift = eval::drift_percent(matched);
  r.set("path_length_m", eval::path_length_m(obs.truth()));
  r.set("collisions", sim.collisions());
  r.set("table_top_contacts", sim.overhang_collisions());
  r.set("contact_time_s", sim.contact_time_s());
  r.set("odometry_drift_pct", drift.percent);
  r.set("odometry_final_error_m", drift.final_error_m);
  r.set("odometry_ate_se2_m", eval::ate_se2(matched).rmse_m);
  r.set("drive_completed", rec.task_completed ? 1.0 : 0.0);
  r.set("sim_time_s", sim.time());
  r.set("run_wall_s", rec.wall_s);
  r.set("real_time_factor", sim.time() / std::max(rec.wall_s, 1e-9));
  r.set("lidar_scans", static_cast<double>(sim.scans_taken()));
  r.set("camera_frames", static_cast<double>(sim.frames_taken()));
  r.set("faults_injected", static_cast<double>(sim.faults_injected()));
  // The digest as two exact 32-bit halves (JSON numbers are doubles).
  r.set("sensor_digest_hi", static_cast<double>(sim.reading_digest() >> 32));
  r.set("sensor_digest_lo", static_cast<double>(sim.reading_digest() & 0xFFFFFFFFu));
}

// SLAM against the truth; returns the robot's final map.
hal::OccupancyGrid score_slam(const stack::robot::RobotProgram& program, const Observer& obs, const hal::OccupancyGrid& truth_grid,
                              const sim::SimConfig& config, const hal::RobotDescription& robot, RunRecord& rec,
                              std::vector<eval::TrajectoryLayer>& layers, eval::MetricsReport& r) {
  const stack::MappingPipeline& p = *program.localizer().pipeline();
  const auto est = p.slam().trajectory();
  io::write_tum(rec.out_dir + "/slam_trajectory.tum", est);
  const hal::OccupancyGrid map = p.slam().map();
  io::write_map(map, rec.out_dir + "/slam_map.yaml");
  // Scans (25 Hz) and truth (10 Hz) share a stamp every 0.2 s.
  const eval::AteResult ate = eval::ate_se2(eval::associate(obs.truth(), est, 1e-6));
  r.set("slam_ate_se2_m", ate.rmse_m);
  r.set("slam_ate_max_m", ate.max_m);
  // Against the cells the LiDAR could have seen from the driven path (a hall
  // seen only through its doors is not a mapping error).
  std::vector<hal::StampedPose> every_half_second;
  for (std::size_t i = 0; i < obs.truth().size(); i += 5) every_half_second.push_back(obs.truth()[i]);
  const auto seen = eval::observable_cells(truth_grid, every_half_second, robot.T_footprint_laser(), config.lidar.range_max_m,
                                           config.lidar.fov_deg * M_PI / 180.0, 0.5 * M_PI / 180.0);
  r.set("slam_map_iou", eval::map_iou(truth_grid, map, ate.T_ref_est, 1, &seen));
  r.set("slam_map_iou_all_cells", eval::map_iou(truth_grid, map, ate.T_ref_est));
  r.set("slam_loop_closures", static_cast<double>(p.slam().stats().loop_closures));
  r.set("slam_loop_searches", static_cast<double>(p.slam().stats().loop_searches));
  r.set("slam_loop_rejected", static_cast<double>(p.slam().stats().loop_rejected));
  // Lost and found: the scans it did not place are not in its trajectory,
  // so the ATE above scores where it said it knew where it was.
  r.set("slam_lost_events", static_cast<double>(p.slam().stats().lost_events));
  r.set("slam_lost_scans", static_cast<double>(p.slam().stats().lost_scans));
  r.set("slam_relocalizations", static_cast<double>(p.slam().stats().relocalizations));
  r.set("slam_lost_at_end", p.slam().lost() ? 1.0 : 0.0);
  r.set("ekf_magnetometer_rejected", p.ekf().counters().magnetometer_rejected);
  layers.push_back({"SLAM: scan matcher + EKF + graph (aligned)", eval::transform(ate.T_ref_est, est), {30, 60, 220}});
  eval::render_map_png(map, {{"SLAM trajectory (map frame)", est, {30, 60, 220}}}, rec.out_dir + "/slam_map.png");
  rec.images.push_back("slam_map.png");
  return map;
}

// One line per goal: where it was, how it ended, the errors and the path.
void write_goals(const std::vector<eval::GoalOutcome>& outcomes, const std::string& path) {
  std::string text = "goal_x_m,goal_y_m,goal_yaw_deg,result,position_error_m,yaw_error_deg,localization_error_m,driven_m,shortest_m,shortest_tight_m,time_s\n";
  char line[256];
  for (const eval::GoalOutcome& o : outcomes) {
    std::snprintf(line, sizeof line, "%.3f,%.3f,%.1f,%s,%.4f,%.2f,%.4f,%.3f,%.3f,%.3f,%.2f\n", o.goal.x_m, o.goal.y_m, o.goal.yaw_rad * 180.0 / M_PI,
                  o.result.c_str(), o.position_error_m, o.yaw_error_rad * 180.0 / M_PI, o.localization_error_m, o.driven_m, o.shortest_m,
                  o.shortest_tight_m, o.time_s);
    text += line;
  }
  io::write_file_atomic(path, text);
}

// One line per collision the simulator counted: when, where, which kind.
void write_contacts(const Observer& obs, const std::string& path) {
  std::string text = "time_s,x_m,y_m,yaw_deg,kind\n";
  char line[128];
  for (const Observer::Contact& c : obs.contacts()) {
    std::snprintf(line, sizeof line, "%.2f,%.3f,%.3f,%.1f,%s\n", c.time_s, c.pose.x_m, c.pose.y_m, c.pose.yaw_rad * 180.0 / M_PI,
                  c.table_top ? "table_top" : "body");
    text += line;
  }
  io::write_file_atomic(path, text);
}

void write_events(const stack::robot::RobotProgram& program, const std::string& path) {
  std::string text;
  char line[64];
  for (const auto& e : program.navigator().events()) {
    std::snprintf(line, sizeof line, "%10.2f  ", e.stamp);
    text += line + e.what + "\n";
  }
  io::write_file_atomic(path, text);
}

}  // namespace

eval::MetricsReport score_sim(const Scenario& sc, RunRecord& rec, const sim::Simulator& sim, const hal::RobotDescription& robot,
                              const hal::OccupancyGrid& truth_grid, const stack::robot::RobotProgram& program,
                              const Observer& obs, const GoalHarness* goals, const ScanScoring* scoring,
                              const stack::planning::ScanPlan* tour_plan, const MissionTimeline* timeline,
                              const JudgeCheckpoint* resumed) {
  eval::MetricsReport r;
  r.scenario = sc.name;
  io::write_tum(rec.out_dir + "/groundtruth.tum", obs.truth());
  io::write_tum(rec.out_dir + "/odometry.tum", obs.wheel_odometry());
  io::write_tum(rec.out_dir + "/robot_estimate.tum", obs.robot_map_poses());
  if (!obs.camera_truth().empty()) io::write_tum(rec.out_dir + "/camera_groundtruth.tum", obs.camera_truth());
  score_base(obs, sim, rec, r);
  const LocalizationMode mode = program.localizer().mode();
  // The robot's map frame in the world: the saved map's is the world's;
  // SLAM's and odometry's start at the start pose.
  const Eigen::Isometry3d T_world_map = mode == LocalizationMode::kAmcl ? Eigen::Isometry3d::Identity() : obs.truth().front().T;
  if (obs.scored_localization()) {
    obs.localization().report(r, "amcl");
    const auto& loc = program.localizer();
    r.set("amcl_map_refined_fraction", loc.refinements_tried() ? static_cast<double>(loc.refined_scans()) / loc.refinements_tried() : 0.0);
  }
  std::vector<eval::TrajectoryLayer> layers = {{"ground truth", obs.truth(), {20, 140, 40}},
                                               {"wheel odometry", eval::transform(obs.truth().front().T, obs.wheel_odometry()), {210, 40, 40}}};
  rec.images.insert(rec.images.begin(), "trajectories.png");
  std::optional<hal::OccupancyGrid> robot_map;
  if (mode == LocalizationMode::kSlam)
    robot_map = score_slam(program, obs, truth_grid, sc.sim, robot, rec, layers, r);
  if (mode != LocalizationMode::kOdometry && sc.robot_drives())
    layers.push_back({"robot's estimate", eval::transform(T_world_map, obs.robot_map_poses()), {230, 140, 0}});
  if (goals) {
    eval::report_navigation(goals->outcomes(), program.navigator().recoveries(), sim.true_distance_m(), r);
    write_goals(goals->outcomes(), rec.out_dir + "/goals.csv");
    const auto& nav = program.navigator();
    r.set("nav_plans", nav.plans());
    r.set("nav_plan_mean_wall_s", nav.planner_calls() ? nav.plan_wall_s_sum() / nav.planner_calls() : 0.0);
    r.set("nav_plan_max_wall_s", nav.plan_wall_s_max());
  }
  if (sc.robot_drives()) write_events(program, rec.out_dir + "/events.txt");
  write_contacts(obs, rec.out_dir + "/collisions.csv");
  if (tour_plan || (program.mission() && program.scan_tour())) {
    const auto* t = program.scan_tour();
    r.set("tour_goals", static_cast<double>(tour_plan ? tour_plan->goals.size() : t->stops().size()));
    r.set("tour_stops_reached", t ? t->stats().stops_reached : 0);
    r.set("tour_stops_skipped", t ? t->stats().stops_skipped : 0);
    r.set("tour_stops_moved", t ? t->stats().stops_moved : 0);
    r.set("tour_shots", t ? t->stats().shots_taken : 0);
    r.set("tour_shots_failed", t ? t->stats().shots_failed : 0);
    r.set("tour_shots_retried", t ? t->stats().shots_retried : 0);
  }
  if (tour_plan && tour_plan->status == stack::planning::PlanStatus::kOk) {
    // What the planner expected of its shots (2D wall cells of the robot's
    // map), beside what the judge finds they saw (recon_scannable_seen).
    r.set("plan_predicted_coverage_2d", tour_plan->predicted_coverage_2d);
    r.set("plan_coverable_walls_fraction",
          tour_plan->total_walls > 0 ? static_cast<double>(tour_plan->coverable_walls) / tour_plan->total_walls : std::nan(""));
    if (robot_map) {
      // Drawn on the robot's final map (the plan was made on the map at the
      // end of exploration; the tour's scans add little to it).
      io::write_file_atomic(rec.out_dir + "/plan.json", plan_json(*tour_plan, "slam_map.yaml"));
      io::write_file_atomic(rec.out_dir + "/plan.png", render_plan_png(*robot_map, *tour_plan, std::nullopt));
      rec.images.push_back("plan.png");
    }
  }
  if (scoring)
    scoring->finish(T_world_map, truth_grid, robot_map ? &*robot_map : nullptr, robot.T_footprint_laser().translation().z(), r, &rec.images);
  if (const stack::robot::Mission* mission = program.mission(); mission && robot_map) {
    AIMBOT_CHECK(timeline != nullptr, "a mission run keeps its timeline");
    score_mission(*mission, program.scan_tour(), obs, *timeline, sim, robot, *robot_map, T_world_map, truth_grid, sc, rec.out_dir, r, rec.images);
    // The mission's figures under the names its issue gives them.
    // Completeness of all the scannable wall surface, not only of what the
    // shots saw.
    for (const auto& [alias, name] : {std::pair{"ate_rmse_m", "slam_ate_se2_m"}, std::pair{"recon_completeness", "recon_wall_completeness"}})
      if (const auto v = r.get(name)) r.set(alias, *v);
    // A resumed run: the wall time of all its lives.
    r.set("wall_time_s", rec.wall_s + (resumed ? resumed->wall_s : 0.0));
    r.set("mission_resumes", program.resumes());
  }
  if (sc.plan.enabled) {
    run_plan_in_scenario(sc.plan, robot_map ? *robot_map : truth_grid, robot_map ? obs.truth().front().T : Eigen::Isometry3d::Identity(),
                         robot_map.has_value(), sc.start, truth_grid, sim.scene(), sc.sim.camera, robot, rec.out_dir, r);
    if (std::filesystem::exists(rec.out_dir + "/plan.png")) rec.images.push_back("plan.png");
  }
  eval::render_map_png(truth_grid, layers, rec.out_dir + "/trajectories.png");
  return r;
}

eval::MetricsReport score_replay(RunRecord& rec, const stack::robot::RobotProgram& program, std::size_t dropped_records) {
  eval::MetricsReport r;
  r.scenario = rec.name;
  r.set("log_span_s", rec.sim_time_s);
  r.set("run_wall_s", rec.wall_s);
  r.set("replay_dropped_out_of_order", static_cast<double>(dropped_records));
  score_own_slam(rec, program, r);
  return r;
}

void score_own_slam(RunRecord& rec, const stack::robot::RobotProgram& program, eval::MetricsReport& r) {
  if (const stack::MappingPipeline* p = program.localizer().pipeline(); p && program.localizer().mode() == LocalizationMode::kSlam) {
    const auto est = p->slam().trajectory();
    io::write_tum(rec.out_dir + "/slam_trajectory.tum", est);
    const hal::OccupancyGrid map = p->slam().map();
    io::write_map(map, rec.out_dir + "/slam_map.yaml");
    eval::render_map_png(map, {{"SLAM trajectory (map frame)", est, {30, 60, 220}}}, rec.out_dir + "/slam_map.png");
    rec.images.push_back("slam_map.png");
    r.set("slam_scans", static_cast<double>(p->slam().stats().scans));
    r.set("slam_keyframes", static_cast<double>(p->slam().stats().keyframes));
    r.set("slam_loop_closures", static_cast<double>(p->slam().stats().loop_closures));
    r.set("slam_path_length_m", eval::path_length_m(est));
  }
}

eval::MetricsReport finish_report(const Scenario& sc, const RunRecord& rec, eval::MetricsReport r) {
  for (const CriterionSpec& c : sc.criteria) r.criteria.push_back({c.metric, c.op, c.threshold, 0.0, false});
  eval::evaluate_criteria(r, sc.path);
  eval::write_metrics_json(r, rec.out_dir + "/metrics.json", rec.images);
  eval::write_report_html(rec.out_dir + "/report.html", r, rec.images, "AIMBot scenario: " + sc.name);
  return r;
}

}  // namespace aimbot::tools
