#include "run_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "aimbot/io/atomic_file.hpp"
#include "aimbot/eval/navigation_metrics.hpp"
#include "aimbot/eval/report.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/hal/recorder.hpp"
#include "aimbot/hal/replay_backend.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/stack/robot/robot_program.hpp"
#include "backend_factory.hpp"
#include "frame_io.hpp"
#include "goal_harness.hpp"
#include "mission_resume.hpp"
#include "mission_timeline.hpp"
#include "observer.hpp"
#include "progress.hpp"
#include "ros2_link.hpp"
#include "run_outputs.hpp"
#include "run_real.hpp"
#include "scripted_harness.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double kSimPlannerHangGuardS = 60.0;

RunRecord make_record(const Scenario& sc, const RunOptions& opt, Clock::time_point wall_start, double sim_time_s) {
  RunRecord rec;
  rec.name = sc.name;
  rec.out_dir = opt.out_dir;
  rec.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  rec.sim_time_s = sim_time_s;
  return rec;
}

// What a run writes: a rerun into the same folder must not leave the last
// run's results beside its own. A resumed run keeps its scans and checkpoint.
void clear_previous_outputs(const std::string& dir, bool resuming) {
  io::make_output_dir(dir);
  for (const char* name : {"metrics.json", "report.html", "trajectories.png", "slam_map.png", "slam_map.yaml", "slam_map.pgm",
                           "slam_trajectory.tum", "groundtruth.tum", "odometry.tum", "robot_estimate.tum", "camera_groundtruth.tum", "plan.json",
                           "plan.png", "navigation.png", "events.txt", "goals.csv", "exploration.txt", "collisions.csv", "mission_map.png", "coverage_over_time.png", "pose_error_over_time.png", "residual_per_scan.png", "coverage_per_room.png", "wall_coverage.png", "model_view_1.png", "model_view_2.png",
                           "model_view_3.png", "error_view_1.png", "error_view_2.png", "error_view_3.png", "truth_view_1.png",
                           "truth_view_2.png", "truth_view_3.png", "scans", "reconstruction", "frames", "checkpoint",
                           "scans_after_checkpoint", "robot.bag"}) {
    const std::string n = name;
    if (resuming && (n == "scans" || n == "checkpoint" || n == "scans_after_checkpoint")) continue;
    fs::remove_all(fs::path(dir) / name);
  }
}

eval::MetricsReport run_replay(const Scenario& sc, const RunOptions& opt, const hal::RobotDescription& robot, BackendHandle& h,
                               const Clock::time_point wall_start) {
  stack::robot::RobotConfig cfg = sc.robot;
  cfg.drive = false;
  stack::robot::RobotProgram program(h.backend->interfaces(), robot, cfg);
  while (h.backend->advance()) program.tick();
  const hal::ReplayBackend& replay = *h.replay;
  program.finish();
  RunRecord rec = make_record(sc, opt, wall_start, replay.span_s());
  eval::MetricsReport report = score_replay(rec, program, replay.dropped_out_of_order());
  return finish_report(sc, rec, report);
}

// The walls a mission's camera could scan: the planner's camera height and
// tilts, the simulated camera's field of view, the range the model keeps,
// the true body.
ScanScoring::Scannable scannable_for(const Scenario& sc, const sim::CameraConfig& camera, const hal::OccupancyGrid& truth_grid,
                                     const hal::RobotDescription& robot, const hal::OccupancyGrid& reachable_area) {
  const auto& planned = sc.mission.options.scan_plan.camera;
  ScanScoring::Scannable s;
  s.camera.hfov_rad = camera.hfov_deg * M_PI / 180.0;
  s.camera.vfov_rad = camera.vfov_deg * M_PI / 180.0;
  s.camera.range_min_m = camera.range_min_m;
  // Within the range the model keeps: farther depth is never fused.
  s.camera.range_max_m = std::min(camera.range_max_m, sc.reconstruction.options.model_max_range_m);
  s.camera.height_m = planned.height_m;
  s.camera.wall_height_m = planned.wall_height_m;
  s.camera.tilts_rad = planned.tilts_rad;
  s.truth_grid = truth_grid;
  s.start_m = Eigen::Vector2d(sc.start.x_m, sc.start.y_m);
  s.robot_radius_m = robot.body_radius_m;
  s.reachable_area = reachable_area;
  return s;
}

}  // namespace

eval::MetricsReport run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall_start = Clock::now();
  sim::SimConfig config = sc.sim;
  if (opt.seed) config.seed = *opt.seed;
  std::optional<Resume> resume;
  if (opt.resume) {
    if (!sc.mission.enabled) throw InputError(sc.path + ": --resume: only a mission (a `mission:` block) resumes");
    if (!sc.obstacles.empty()) throw InputError(sc.path + ": --resume: a mission with moving obstacles cannot resume yet");
    if (opt.record) throw InputError(sc.path + ": --resume: a recording cannot be continued (record the whole run again)");
    if (sc.backend != hal::BackendKind::kSim) throw InputError(sc.path + ": --resume: only a simulated mission resumes (its judge's checkpoint holds the world)");
    resume = load_resume(sc, config.seed, opt.out_dir);
    if (!resume)
      std::fprintf(stderr, "%s: no checkpoint yet (the run ended before its tour began): the mission starts again\n", opt.out_dir.c_str());
  }
  clear_previous_outputs(opt.out_dir, resume.has_value());
  // The real robot's devices file may name its own description.
  const bool real_urdf = sc.backend == hal::BackendKind::kReal && sc.devices && !sc.devices->urdf.empty();
  const hal::RobotDescription robot = hal::load_robot_description(real_urdf ? sc.devices->urdf : sc.robot_path);
  // A resumed run's world goes on where it was.
  BackendHandle backend = make_backend(sc, robot, config.seed, resume ? &resume->judge.true_pose : nullptr);
  if (backend.replay) return run_replay(sc, opt, robot, backend, wall_start);
  if (backend.real) return run_real(sc, opt, robot, backend, wall_start);
  sim::Simulator& sim = *backend.sim;
  if (resume) sim.resume(resume->judge.sim);
  // The saved map a robot localizes in is the world's true grid, exported as
  // a map_server file and read back like any saved map.
  const hal::OccupancyGrid truth_grid = sim::occupancy_slice(sim.scene(), robot.T_footprint_laser().translation().z(), 0.05);
  const std::string map_path = opt.out_dir + "/groundtruth_map.yaml";
  io::write_map(truth_grid, map_path);
  stack::robot::RobotConfig cfg = sc.robot;
  cfg.scans.folder = opt.out_dir + "/scans";
  cfg.scans.epoch_unix_s = kScenarioEpochUnixS;
  // Simulated time stands still while the program plans, so the planner's
  // wall-time cap (the real robot's guard against a long stall) would only
  // make a simulated run depend on how busy the machine is: here it guards
  // against a hang only. Its iteration budget bounds the search either way.
  cfg.navigation.planner.wall_time_cap_s = std::max(cfg.navigation.planner.wall_time_cap_s, kSimPlannerHangGuardS);
  const bool amcl = cfg.localization.mode == stack::robot::LocalizationMode::kAmcl;
  // The user tells the robot where it starts (RViz's "2D pose estimate").
  if (amcl && !sc.robot_initial_pose_given) cfg.localization.initial_pose = sc.start;
  std::optional<hal::OccupancyGrid> saved_map;
  if (amcl || (sc.tour.enabled && cfg.localization.mode != stack::robot::LocalizationMode::kSlam)) saved_map = io::read_map(map_path);
  if (sc.mission.enabled) cfg.checkpoint_folder = checkpoint_dir(opt.out_dir);
  std::optional<hal::Recorder> recorder;
  if (opt.record) recorder.emplace(opt.out_dir + "/robot.bag", sim.interfaces());
  stack::robot::RobotProgram program(recorder ? recorder->interfaces() : sim.interfaces(), robot, cfg, saved_map);
  if (resume) program.resume_mission(sc.mission.options, resume->robot);
  Observer observer(sim, program, amcl);
  if (resume) observer.restore(resume->judge.observer);

  std::unique_ptr<ScriptedHarness> scripted;
  if (sc.scripted() || sc.capture.every_m > 0.0 || (!sc.robot_drives()))
    scripted = std::make_unique<ScriptedHarness>(sc.drive, sc.capture, sc.scripted_stops, sc.scan_settle_s, sim);
  std::unique_ptr<eval::TruthPaths> truth_paths, tight_paths;
  std::unique_ptr<GoalHarness> goals;
  // The robot's map frame from the world: the saved map is in world
  // coordinates; SLAM and odometry start at the start pose.
  const hal::Pose2 T_map_world = saved_map ? hal::Pose2{} : inverse(sc.start);
  if (sc.goals.enabled) {
    // Goals and shortest paths on what the body can hit (table tops too),
    // with the 5 cm safety margin any robot keeps, and without it.
    const hal::OccupancyGrid body = sim::body_obstacles(sim.scene(), 0.05, robot.body_height_m, 0.05);
    truth_paths = std::make_unique<eval::TruthPaths>(body, robot.body_radius_m + 0.05);
    tight_paths = std::make_unique<eval::TruthPaths>(body, robot.body_radius_m);
    goals = std::make_unique<GoalHarness>(sc.goals, *truth_paths, *tight_paths, sc.start, T_map_world, config.seed, sc.obstacles,
                                          robot.body_radius_m);
    if (goals->planned_goals() == 0) throw InputError(sc.path + ": goals: no reachable goal with that clearance in this world");
  }
  std::optional<stack::planning::ScanPlan> tour_plan;
  std::unique_ptr<ScanScoring> scoring;
  if (sc.reconstruction.enabled)
    scoring = std::make_unique<ScanScoring>(sc.reconstruction, sim.scene(), config.camera, cfg.scans.folder, opt.out_dir, config.seed);
  std::unique_ptr<MissionTimeline> timeline;
  if (sc.mission.enabled)
    timeline = std::make_unique<MissionTimeline>(reachable_free_area(sim, robot, sc.start),
                                                 Eigen::Translation3d(sc.start.x_m, sc.start.y_m, 0.0) *
                                                     Eigen::AngleAxisd(sc.start.yaw_rad, Eigen::Vector3d::UnitZ()));
  if (scoring && sc.mission.enabled) scoring->score_scannable(scannable_for(sc, config.camera, truth_grid, robot, timeline->reachable_area()));
  if (resume) {
    timeline->restore(resume->judge.coverage);
    if (scoring) scoring->restore(resume->judge.scan_truth, resume->judge.surface_seen);
  }
  int judged_checkpoint = resume ? resume->robot.sequence : 0;
  FrameWriter frames(opt.out_dir + "/frames", sc.capture.save_frames);
  std::size_t frames_seen = 0;
  bool kidnapped = false, done = false;
  ProgressDisplay progress(stderr, ProgressDisplay::detect(stderr, opt.quiet));
  double progress_sim_s = -1.0;
  const std::unique_ptr<Ros2Link> ros2 = Ros2Link::start(sc, robot);  // simulated time as it is

  while (sim.time() < sc.duration_s) {
    if (progress.shown() && sim.time() - progress_sim_s >= 0.1) {
      progress_sim_s = sim.time();
      ProgressState ps = describe_progress(program, goals.get());
      ps.sim_s = sim.time();
      ps.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
      progress.update(ps);
    }
    if (scripted) {
      scripted->step();
      done = scripted->done() && sim.time() > 0.0;
    }
    if (goals) {
      goals->step(program, sim);
      done = goals->done();
    }
    if (sc.tour.enabled) {
      // With SLAM the robot plans on the map it built turning in place.
      if (!saved_map && sim.time() == 0.0) program.survey_surroundings();
      if (!tour_plan && (saved_map || (!program.surveying() && program.current_map()))) {
        tour_plan = program.plan_scan_tour(sc.tour.config, sc.tour.settle_s);
        if (tour_plan->status != stack::planning::PlanStatus::kOk)
          throw InputError(sc.path + ": scan_tour: " + stack::planning::to_string(tour_plan->status) + ": " + tour_plan->message);
      }
      done = tour_plan && program.scan_tour_done();
    }
    if (sc.mission.enabled) {
      if (!program.mission()) program.start_mission(sc.mission.options);
      done = program.mission()->finished();
    }
    if (done) break;
    backend.backend->advance();
    program.tick();
    if (ros2) ros2->tick(program, sim.time());
    observer.observe();
    if (timeline) timeline->observe(program, sim.time());
    if (program.checkpoint_sequence() != judged_checkpoint) {
      judged_checkpoint = program.checkpoint_sequence();
      write_judge_checkpoint(checkpoint_dir(opt.out_dir),
                             judge_state(sc, config.seed, sim, program, observer, *timeline, scoring.get(), resume ? &resume->judge : nullptr,
                                         std::chrono::duration<double>(Clock::now() - wall_start).count()));
    }
    // (A resumed simulator counts the frames before the restart but holds none.)
    if (sim.frames_taken() != frames_seen && sim.last_rendered_frame()) {
      frames_seen = sim.frames_taken();
      frames.write(*sim.last_rendered_frame());
      if (scoring) scoring->rendered(*sim.last_rendered_frame(), sim.true_T_world_camera_at_last_frame());
    }
    if (scoring) scoring->saved(program.saved_scan_stamps());
    if (!kidnapped && sc.kidnap.at_s >= 0 && sim.time() >= sc.kidnap.at_s) {
      kidnapped = true;  // the simulator carried the robot away
      observer.kidnapped();
      if (scripted) scripted->resume_at(static_cast<std::size_t>(sc.kidnap.resume_waypoint));
    }
  }
  progress.finish();
  program.finish();  // (writes the frames it still held)
  if (scoring) scoring->saved(program.saved_scan_stamps());
  if (recorder) recorder->close();  // InputError when the bag could not be written
  observer.close();

  RunRecord rec = make_record(sc, opt, wall_start, sim.time());
  rec.task_completed = done;
  const stack::planning::ScanPlan* plan = tour_plan ? &*tour_plan : nullptr;
  if (program.mission() && program.mission()->scan_plan()) plan = &*program.mission()->scan_plan();
  eval::MetricsReport report = score_sim(sc, rec, sim, robot, truth_grid, program, observer, goals.get(), scoring.get(), plan, timeline.get(),
                                         resume ? &resume->judge : nullptr);
  return finish_report(sc, rec, report);
}

}  // namespace aimbot::tools
