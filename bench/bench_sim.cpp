// Simulator performance (issue 2). Figures printed by Google Benchmark:
//   BM_CameraBareVsFull   the bare Embree primary-ray pass over 640x480 camera
//                         rays and the full RGB-D frame, measured alternately
//                         in one run; counter full_over_bare (target <= 2).
//   BM_LidarScan          one 541-beam scan (target <= 0.2 ms).
//   BM_CorridorDrive10min a 10-minute drive around corridor_loop with LiDAR,
//                         odometry and IMU (target >= 100x real time), and
//                         /camera_hz:5 with the camera at 5 Hz (>= 10x).
// Everything runs on one thread (Embree device "threads=1").
#include <chrono>
#include <cmath>

#include <benchmark/benchmark.h>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "scripted_harness.hpp"

namespace {

using namespace aimbot;
const std::string kSrc = AIMBOT_SOURCE_DIR;

const sim::World& seed_lab() {
  static const sim::World w = sim::load_world(kSrc + "/worlds/seed_lab.sdf");
  return w;
}

Eigen::Isometry3d camera_pose() {
  // From the room's middle toward the posters on the north wall, level.
  const auto robot = hal::load_robot_description(kSrc + "/robot/aimbot.urdf");
  Eigen::Isometry3d T_world_base = Eigen::Translation3d(4.0, 3.0, robot.base_link_height_m) *
                                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  return T_world_base * robot.T_base_camera(0.0, 0.0);
}

void BM_CameraBareVsFull(benchmark::State& state) {
  const sim::Scene scene(seed_lab(), {});
  const sim::RgbdModel cam{sim::CameraConfig{}};
  const Eigen::Isometry3d T = camera_pose();
  sim::Rng rng(1);
  std::vector<float> t;
  hal::RgbdFrame f;  // buffers reused across frames, as t is for the bare pass
  double bare_s = 0.0, full_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    cam.primary_rays_only(scene, T, t);
    const auto t1 = std::chrono::steady_clock::now();
    cam.render_into(scene, T, 0.0, rng, f);
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(t.data());
    benchmark::DoNotOptimize(f.depth_m.data());
    bare_s += std::chrono::duration<double>(t1 - t0).count();
    full_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["bare_ms"] = 1e3 * bare_s / n;
  state.counters["full_ms"] = 1e3 * full_s / n;
  state.counters["full_over_bare"] = full_s / bare_s;
}
BENCHMARK(BM_CameraBareVsFull)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_LidarScan(benchmark::State& state) {
  const sim::Scene scene(seed_lab(), {});
  const sim::LidarModel lidar{sim::LidarConfig{}};
  sim::Rng rng(1);
  const Eigen::Isometry3d T(Eigen::Translation3d(4.0, 3.0, 0.3));
  for (auto _ : state) {
    hal::LaserScan s = lidar.scan(scene, T, 0.0, rng);
    benchmark::DoNotOptimize(s.ranges_m.data());
  }
}
BENCHMARK(BM_LidarScan)->Unit(benchmark::kMicrosecond);

void BM_CorridorDrive10min(benchmark::State& state) {
  const sim::World world = sim::load_world(kSrc + "/worlds/corridor_loop.sdf");
  const auto robot = hal::load_robot_description(kSrc + "/robot/aimbot.urdf");
  const std::vector<Eigen::Vector2d> loop = {{29.0, 1.0}, {29.0, 11.5}, {1.0, 11.5}, {1.0, 1.0}};
  const double sim_s = 600.0;
  double wall_s = 0.0;
  for (auto _ : state) {
    sim::SimConfig cfg;
    cfg.camera_rate_hz = static_cast<double>(state.range(0));
    sim::Simulator s(world, robot, cfg, hal::Pose2{4.0, 1.0, 0.0});
    std::size_t wp = 0;
    std::int64_t tick_sum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (s.time() < sim_s) {
      const hal::Pose2 p = s.true_pose();
      if ((loop[wp] - Eigen::Vector2d(p.x_m, p.y_m)).norm() < 0.2) wp = (wp + 1) % loop.size();
      s.drive_base().command(tools::follow_waypoint(p, loop[wp], 0.5, 0.8));
      s.step();
      // Consume what a stack would read.
      tick_sum += s.drive_base().ticks().left;
      if (auto scan = s.laser().take_scan()) benchmark::DoNotOptimize(scan->ranges_m.data());
      if (auto imu = s.imu().take_sample()) benchmark::DoNotOptimize(imu->stamp);
      if (auto frame = s.camera().take_frame()) benchmark::DoNotOptimize(frame->depth_m.data());
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(tick_sum);
    state.counters["distance_m"] = s.true_distance_m();
    state.counters["collisions"] = s.collisions();
  }
  state.counters["real_time_factor"] = sim_s * static_cast<double>(state.iterations()) / wall_s;
}
BENCHMARK(BM_CorridorDrive10min)->ArgName("camera_hz")->Arg(0)->Arg(5)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
