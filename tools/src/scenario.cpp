#include "scenario.hpp"

#include <cmath>
#include <filesystem>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/sim/faults.hpp"
#include "aimbot/sim/sim_config_yaml.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/stack/planning/scan_plan_yaml.hpp"
#include "aimbot/stack/reconstruction_yaml.hpp"
#include "aimbot/stack/robot/robot_config_yaml.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;
using io::CheckedYaml;

std::string relative_to(const std::string& file, const std::string& p) {
  fs::path q(p);
  if (q.is_relative()) q = fs::path(file).parent_path() / q;
  return q.lexically_normal().string();
}

void read_capture(const CheckedYaml& y, CameraCapture& cap) {
  cap.every_m = y.number("capture_every_m", cap.every_m, 0.0, 100.0);
  cap.max_frames = y.integer("max_frames", cap.max_frames, 0, 100000);
  cap.pan_deg = y.number("pan_deg", cap.pan_deg, -180.0, 180.0);
  cap.tilt_deg = y.number("tilt_deg", cap.tilt_deg, -90.0, 90.0);
  cap.save_frames = y.boolean("save_frames", cap.save_frames);
}

}  // namespace

std::string default_robot_path() { return std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf"; }

namespace {

void read_scripted(const CheckedYaml& y, Scenario& s) {
  const CheckedYaml drive = y.child("scripted_drive");
  for (const auto& [x, yy] : drive.points("waypoints")) s.drive.waypoints_m.emplace_back(x, yy);
  s.drive.loops = drive.integer("loops", 1, 1, 1000);
  s.drive.speed_mps = drive.number("speed_mps", s.drive.speed_mps, 0.01, 5.0);
  s.drive.yaw_rate_dps = drive.number("yaw_rate_dps", s.drive.yaw_rate_dps, 1.0, 360.0);
  s.drive.reach_radius_m = drive.number("reach_radius_m", s.drive.reach_radius_m, 0.01, 5.0);
  if (!y.has("scripted_stops")) return;
  const CheckedYaml stops = y.child("scripted_stops");
  s.scan_settle_s = stops.number("settle_s", s.scan_settle_s, 0.0, 60.0);
  for (const CheckedYaml& st : stops.child_list("stops")) {
    ScanStop stop;
    stop.position_m = {st.number("x_m", -1e4, 1e4), st.number("y_m", -1e4, 1e4)};
    if (st.has("yaw_deg")) stop.yaw_rad = st.number("yaw_deg", -360.0, 360.0) * M_PI / 180.0;
    stop.shots_deg = st.points("shots");
    if (stop.shots_deg.empty()) throw input_error(s.path, st.where("shots"), "needs at least one [pan_deg, tilt_deg]");
    for (const auto& [pan, tilt] : stop.shots_deg)
      if (std::abs(pan) > 180.0 || std::abs(tilt) > 90.0) throw input_error(s.path, st.where("shots"), "pan must be within +-180 deg and tilt within +-90 deg");
    s.scripted_stops.push_back(stop);
  }
  if (s.scripted_stops.empty()) throw input_error(s.path, "scripted_stops.stops", "needs at least one stop");
  if (!s.drive.waypoints_m.empty()) throw input_error(s.path, "scripted_drive.waypoints", "give waypoints or scripted_stops, not both");
}

void read_tasks(const CheckedYaml& y, Scenario& s) {
  if (y.has("goals")) {
    const CheckedYaml g = y.child("goals");
    s.goals.enabled = true;
    s.goals.count = g.integer("count", s.goals.count, 1, 100000);
    s.goals.seed = static_cast<std::uint64_t>(g.number("seed", 0, 0, 9.0e15));
    s.goals.clearance_m = g.number("clearance_m", s.goals.clearance_m, 0.0, 5.0);
    s.goals.min_leg_m = g.number("min_leg_m", s.goals.min_leg_m, 0.0, 1000.0);
    s.goals.timeout_per_goal_s = g.number("timeout_per_goal_s", s.goals.timeout_per_goal_s, 1.0, 86400.0);
    s.goals.use_yaw = g.boolean("use_yaw", s.goals.use_yaw);
    for (const CheckedYaml& at : g.child_list("at")) {
      s.goals.fixed.push_back({at.number("x_m", -1e4, 1e4), at.number("y_m", -1e4, 1e4), at.number("yaw_deg", 0.0, -360.0, 360.0) * M_PI / 180.0});
    }
  }
  if (y.has("scan_tour")) {
    const CheckedYaml t = y.child("scan_tour");
    s.tour.enabled = true;
    s.tour.settle_s = t.number("settle_s", s.tour.settle_s, 0.0, 60.0);
    s.tour.config = stack::planning::default_plan_config(hal::load_robot_description(s.robot_path));
    if (t.has("config")) stack::planning::read_plan_config(t.child("config"), s.tour.config);
  }
  if (y.has("mission")) {
    s.mission.enabled = true;
    s.mission.options.scan_plan = stack::planning::default_plan_config(hal::load_robot_description(s.robot_path));
    // Shots planned for the depth the model fuses (farther is dropped), so a
    // wall is not counted as covered by a shot whose depth of it is never used.
    s.mission.options.scan_plan.camera.max_depth_m = stack::ReconstructionOptions{}.model_max_range_m;
    stack::robot::read_mission_options(y.child("mission"), s.mission.options);
    if (s.robot.localization.mode != stack::robot::LocalizationMode::kSlam)
      throw input_error(s.path, "mission", "a mission explores an unknown building: it needs stack.localization.mode: slam");
  }
  const int asked = (s.scripted() ? 1 : 0) + (s.goals.enabled ? 1 : 0) + (s.tour.enabled ? 1 : 0) + (s.mission.enabled ? 1 : 0);
  if (asked > 1) throw input_error(s.path, "goals", "give one of scripted_drive, scripted_stops, goals, scan_tour, mission");
  if (s.robot_drives() && s.capture.every_m > 0.0) throw input_error(s.path, "sensors.camera.capture_every_m", "scripted captures need a scripted drive");
}

// The simulator applies every fault; the run notes the first kidnapping for
// the localization judge and the scripted drive.
void read_faults(const CheckedYaml& y, Scenario& s) {
  s.sim.faults = sim::read_faults(y);
  for (const sim::Fault& f : s.sim.faults.faults)
    if (f.kind == sim::FaultKind::kKidnap) {
      s.kidnap.at_s = f.at_s;
      s.kidnap.resume_waypoint = f.resume_waypoint;
      break;
    }
}

void read_reconstruction(const CheckedYaml& y, Scenario& s) {
  const CheckedYaml recon = y.child("reconstruction");
  s.reconstruction.enabled = recon.boolean("enabled", false);
  s.reconstruction.surface_spacing_m = recon.number("surface_spacing_m", s.reconstruction.surface_spacing_m, 0.002, 0.5);
  stack::read_reconstruction_options(recon, s.reconstruction.options);
  for (const std::string& m : recon.strings("compare_methods"))
    s.reconstruction.compare_methods.push_back(stack::parse_registration_method(m, s.path + ": reconstruction.compare_methods"));
  s.reconstruction.compare_reregister_every = recon.integer("compare_reregister_every", 0, 0, 1000);
  // The robot saves the frames it is given (scripted captures) or the shots
  // it asked for (its own scan tour).
  auto& scans = s.robot.scans;
  // A mission takes its shots whether or not this run fuses them.
  if (s.mission.enabled && s.mission.options.scan && scans.mode == stack::robot::ScanSaving::kOff)
    scans.mode = stack::robot::ScanSaving::kRequested;
  if (s.reconstruction.enabled && scans.mode == stack::robot::ScanSaving::kOff)
    scans.mode = (s.tour.enabled || s.mission.enabled) ? stack::robot::ScanSaving::kRequested : stack::robot::ScanSaving::kEveryFrame;
  if (scans.mode != stack::robot::ScanSaving::kOff && !s.sim.camera.enabled)
    throw input_error(s.path, "stack.scans.save", "saving scans needs the camera (sensors.camera.enabled)");
}

}  // namespace

void check_backend_fits(const Scenario& s) {
  const std::string& path = s.path;
  if (s.backend == hal::BackendKind::kReplay && (s.robot_drives() || s.scripted()))
    throw input_error(path, "backend", "a log cannot be driven: replay scenarios take no drive, stops, goals or tour");
  if (!s.sim.faults.faults.empty() && s.backend != hal::BackendKind::kSim) throw input_error(path, "faults", "needs the simulator");
  if (s.ros2.enabled && s.backend == hal::BackendKind::kReplay)
    throw input_error(path, "ros2", "the replay backend does not start the ROS 2 bridge (sim and real do)");
  if (s.backend == hal::BackendKind::kReal) {
    if (s.scripted() || s.goals.enabled)
      throw input_error(path, "backend", "the real robot runs the robot program's own tasks (mission, scan_tour), not a scripted drive or goal harness");
    if (!s.obstacles.empty()) throw input_error(path, "obstacles", "needs the simulator");
  }
}

void enable_ros2(Scenario& s, int domain_id) {
  if (domain_id < 0 || domain_id > 232) throw InputError("command line: --ros2-domain: " + std::to_string(domain_id) + " is not a DDS domain for ROS 2 (0 to 232)");
  s.ros2.enabled = true;
  s.ros2.bridge.domain_id = domain_id;
  s.robot.drive = s.robot_drives();
  check_backend_fits(s);
}

Scenario load_scenario(const std::string& path) {
  const CheckedYaml y = CheckedYaml::load_file(path);
  Scenario s;
  s.path = path;
  s.name = y.string("name", fs::path(path).stem().string());
  s.description = y.string("description", "");
  const std::string backend_name = y.string("backend", "sim");
  if (!hal::parse_backend(backend_name, &s.backend)) throw input_error(path, "backend", "unknown backend '" + backend_name + "' (sim, replay, real)");
  if (s.backend == hal::BackendKind::kReplay) s.log_path = relative_to(path, y.string("log"));
  // The real backend may name the world its emulator simulates.
  if (s.backend == hal::BackendKind::kSim || (s.backend == hal::BackendKind::kReal && y.has("world")))
    s.world_path = relative_to(path, y.string("world"));
  if (y.has("devices") && y.has("devices_file")) throw input_error(path, "devices_file", "give devices inline or in a file, not both");
  if (y.has("devices")) s.devices = hal::real::read_real_devices(y.child("devices"), fs::path(path).parent_path().string());
  if (y.has("devices_file")) s.devices = hal::real::load_real_devices(relative_to(path, y.string("devices_file")));
  s.robot_path = y.has("robot") ? relative_to(path, y.string("robot")) : default_robot_path();
  s.sim.seed = static_cast<std::uint64_t>(y.number("seed", 1, 0, 9.0e15));
  s.duration_s = y.number("duration_s", s.duration_s, 0.01, 86400.0);
  s.sim.physics_rate_hz = y.number("physics_rate_hz", s.sim.physics_rate_hz, 50.0, 10000.0);

  const CheckedYaml start = y.child("start");
  s.start.x_m = start.number("x_m", 0.0, -1e4, 1e4);
  s.start.y_m = start.number("y_m", 0.0, -1e4, 1e4);
  s.start.yaw_rad = start.number("yaw_deg", 0.0, -360.0, 360.0) * M_PI / 180.0;

  const CheckedYaml sensors = y.child("sensors");
  sim::read_lidar_config(sensors.child("lidar"), s.sim.lidar);
  const CheckedYaml camera = sensors.child("camera");
  sim::read_camera_config(camera, s.sim.camera, s.sim.camera_rate_hz);
  read_capture(camera, s.capture);  // the harness's keys in the camera's block
  sim::read_imu_config(sensors.child("imu"), s.sim.imu);
  sim::read_drive_config(y.child("base"), s.sim.drive);
  stack::robot::read_robot_config(y.child("stack"), s.robot, &s.robot_initial_pose_given);
  read_scripted(y, s);
  read_tasks(y, s);
  read_faults(y, s);
  read_reconstruction(y, s);
  if (y.has("ros2")) hal::dds::read_ros2_config(y.child("ros2"), s.ros2);
  s.robot.drive = s.robot_drives();

  for (const CheckedYaml& o : y.child_list("obstacles")) s.obstacles.push_back(sim::read_obstacle(o));
  check_backend_fits(s);
  for (const CheckedYaml& c : y.child_list("criteria")) {
    CriterionSpec spec{c.string("metric"), c.string("op"), c.number("threshold", -1e18, 1e18)};
    static const char* ops[] = {"<", "<=", ">", ">=", "==", "!="};
    if (std::none_of(std::begin(ops), std::end(ops), [&](const char* op) { return spec.op == op; }))
      throw input_error(path, c.where("op"), "unknown operator '" + spec.op + "' (use < <= > >= == !=)");
    if (eval::is_wall_clock_metric(spec.metric))
      throw input_error(path, c.where("metric"), "'" + spec.metric + "' is a wall-clock figure: it is reported, never a pass criterion (measure speed in a benchmark)");
    s.criteria.push_back(spec);
  }
  if (y.has("plan")) read_plan_spec(y.child("plan"), hal::load_robot_description(s.robot_path), s.plan);
  y.reject_unknown_keys();
  return s;
}

}  // namespace aimbot::tools
