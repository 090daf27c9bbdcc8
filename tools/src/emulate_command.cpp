#include "emulate_command.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "aimbot/eval/map_metrics.hpp"
#include "aimbot/eval/report.hpp"
#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/map_io.hpp"
#include "aimbot/hal/real/real_backend.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/sim/devices/emulated_devices.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "child_process.hpp"
#include "mission_timeline.hpp"
#include "scenario.hpp"

namespace aimbot::tools {
namespace {

namespace fs = std::filesystem;

// The robot program, as it would run on the robot: another process, the
// same binary, the real backend. Its output goes to `log_path`.
pid_t start_robot(const std::string& scenario, const std::string& devices, const std::string& out, const std::string& log_path) {
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  try {
    return spawn_logged({exe, "run", scenario, "--backend", "real", "--devices", devices, "--out", out, "--quiet"}, log_path, "emulate");
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

// The robot's exit status once it ended, else -1.
int poll_exit(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, WNOHANG) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int stop_robot(pid_t pid) {
  ::kill(pid, SIGTERM);  // the robot stops its base and writes its results
  for (int i = 0; i < 300; ++i) {
    const int s = poll_exit(pid);
    if (s >= 0) return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return 137;
}

// The truth a judge needs, recorded while the world runs.
struct Truth {
  std::vector<hal::StampedPose> T_world_base;  // stamped on the monotonic clock
};

// Steps the world to the wall clock behind the device emulators until the
// robot process ends (or overstays duration_s by a minute).
int run_world(sim::Simulator& sim, sim::devices::EmulatedDevices& dev, pid_t robot, double duration_s, Truth& truth, bool quiet) {
  const double t0_s = hal::real::monotonic_s();
  double next_truth_s = 0.0, next_servo_s = 0.0, next_note_s = 30.0;
  for (;;) {
    if (const int s = poll_exit(robot); s >= 0) return s;
    const double target_s = hal::real::monotonic_s() - t0_s;
    if (target_s > duration_s + 60.0) {
      std::fprintf(stderr, "emulate: the robot overstayed its %.0f s: stopped\n", duration_s);
      return stop_robot(robot);
    }
    while (sim.time() < target_s) {
      sim.drive_base().command(dev.commanded_twist());
      if (sim.time() >= next_servo_s) {
        next_servo_s += 0.02;  // the servos' 50 Hz pulse
        if (const auto pt = dev.commanded_pan_tilt()) sim.pan_tilt().command(pt->first, pt->second);
      }
      sim.advance();
      if (auto scan = sim.laser().take_scan()) dev.publish_scan(*scan);
      if (auto sample = sim.imu().take_sample()) dev.publish_imu(*sample);
      dev.set_wheel_ticks(sim.drive_base().ticks());
      if (sim.time() >= next_truth_s) {
        next_truth_s += 0.02;
        truth.T_world_base.push_back(io::pose2_to_stamped(t0_s + sim.time(), sim.true_pose()));
      }
    }
    if (!quiet && sim.time() >= next_note_s) {
      next_note_s += 30.0;
      std::fprintf(stderr, "emulate: %.0f s, %u scans sent, %zu motor commands\n", sim.time(), dev.scans_sent(), dev.motor_commands());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

namespace {

// The robot's outputs against the truth. A missing output is a failure the
// criteria show, never a crash: the robot may have died.
eval::MetricsReport judge(const Scenario& sc, const sim::Simulator& sim, const hal::RobotDescription& robot, const Truth& truth,
                          int robot_status, const std::string& out_dir, std::vector<std::string>& images) {
  const std::string robot_out = out_dir + "/robot";
  eval::MetricsReport r;
  r.scenario = sc.name;
  r.set("robot_exit_status", robot_status);
  r.set("collisions", sim.collisions());
  r.set("true_path_m", sim.true_distance_m());
  const std::string metrics = robot_out + "/metrics.json";
  if (fs::is_regular_file(metrics)) {
    // What the robot reported of itself (its task, its devices' counters).
    for (const auto& [name, value] : eval::read_metrics_json(metrics).report.metrics)
      if (name != "collisions") r.set(name, value);
  }
  const std::string traj = robot_out + "/slam_trajectory.tum";
  const std::string map_yaml = robot_out + "/slam_map.yaml";
  if (!fs::is_regular_file(traj) || !fs::is_regular_file(map_yaml)) return r;
  const std::vector<hal::StampedPose> est = io::read_tum(traj);
  const eval::MatchedTrajectories m = eval::associate(truth.T_world_base, est, 0.02);
  if (m.reference.size() >= 3) {
    const eval::AteResult ate = eval::ate_se2(m);
    r.set("ate_rmse_m", ate.rmse_m);
    r.set("ate_max_m", ate.max_m);
    r.set("ate_matched_poses", ate.matched);
  }
  // The map frame is where SLAM began: the start pose, which the robot
  // keeps until its program first drives.
  const hal::OccupancyGrid map = io::read_map(map_yaml);
  Eigen::Isometry3d T_world_map = io::pose2_to_stamped(0.0, sc.start).T;
  const hal::OccupancyGrid truth_grid = sim::occupancy_slice(sim.scene(), robot.T_footprint_laser().translation().z(), 0.05);
  r.set("explored_fraction", eval::explored_fraction(reachable_free_area(sim, robot, sc.start), map, T_world_map));
  r.set("map_iou", eval::map_iou(truth_grid, map, T_world_map));
  eval::render_map_png(map, {{"SLAM trajectory (map frame)", est, {30, 60, 220}}}, out_dir + "/slam_map.png");
  images.push_back("slam_map.png");
  return r;
}

}  // namespace

int emulate_command(const std::string& scenario_path, const std::string& out_dir, bool quiet) {
  const Scenario sc = load_scenario(scenario_path);
  if (sc.backend != hal::BackendKind::kReal) throw input_error(sc.path, "backend", "emulate runs a scenario of the real backend (backend: real)");
  if (sc.world_path.empty()) throw input_error(sc.path, "world", "emulate needs the world it simulates");
  io::make_output_dir(out_dir);
  const std::string robot_out = out_dir + "/robot";
  for (const char* name : {"robot", "metrics.json", "report.html", "groundtruth.tum", "robot.log", "devices.yaml", "sysfs", "slam_map.png"})
    fs::remove_all(fs::path(out_dir) / name);
  const hal::RobotDescription robot = hal::load_robot_description(sc.robot_path);
  const sim::World world = sim::load_world(sc.world_path);
  sim::SimConfig config = sc.sim;
  config.camera_rate_hz = 0.0;  // no camera is emulated (sim/devices)
  sim::Simulator sim(world, robot, config, sc.start, {});
  sim::devices::EmulatedDevicesConfig dc;
  dc.folder = fs::absolute(out_dir).string();
  dc.scan_rate_hz = config.lidar.rate_hz;
  dc.imu = config.imu.enabled;
  std::unique_ptr<sim::devices::EmulatedDevices> dev;
  try {
    dev = std::make_unique<sim::devices::EmulatedDevices>(dc, robot);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("emulate: ") + e.what());
  }
  const std::string devices = out_dir + "/devices.yaml";
  io::write_file_atomic(devices, dev->devices_yaml());
  const pid_t pid = start_robot(sc.path, devices, robot_out, out_dir + "/robot.log");
  Truth truth;
  const int status = run_world(sim, *dev, pid, sc.duration_s, truth, quiet);
  dev.reset();
  io::write_tum(out_dir + "/groundtruth.tum", truth.T_world_base);
  std::vector<std::string> images;
  eval::MetricsReport r = judge(sc, sim, robot, truth, status, out_dir, images);
  for (const CriterionSpec& c : sc.criteria) r.criteria.push_back({c.metric, c.op, c.threshold, 0.0, false});
  eval::evaluate_criteria(r, sc.path);
  eval::write_metrics_json(r, out_dir + "/metrics.json", images);
  eval::write_report_html(out_dir + "/report.html", r, images, "AIMBot on emulated devices: " + sc.name);
  std::printf("scenario %s (emulated devices): %s\n", sc.name.c_str(), r.passed() ? "PASSED" : "FAILED");
  for (const auto& [k, v] : r.metrics) std::printf("  %-28s %.6g\n", k.c_str(), v);
  for (const auto& c : r.criteria)
    std::printf("  [%s] %s %s %g (value %g)\n", c.passed ? "pass" : "FAIL", c.metric.c_str(), c.op.c_str(), c.threshold, c.value);
  std::printf("report: %s/report.html\n", out_dir.c_str());
  return r.passed() ? 0 : 1;
}

}  // namespace aimbot::tools
