// Scan matcher performance (issue 3): one point-to-line ICP match of two
// 541-beam simulated LMS100 scans in seed_lab, 0.2 m and 8 degrees apart,
// from an odometry guess 5 cm and 2 degrees off (target well under 1 ms on
// one core).
//   BM_MatchScans       set_reference + match, what one odometry step costs;
//                       counters: iterations, error_mm, error_deg.
//   BM_MatchPrepared    match only, against a reference prepared once.
#include <cmath>

#include <benchmark/benchmark.h>

#include "aimbot/sim/sensors.hpp"
#include "aimbot/sim/world.hpp"
#include "aimbot/stack/scan_matcher.hpp"

namespace {

using namespace aimbot;

struct Pair {
  hal::LaserScan ref, cur;
  hal::Pose2 motion{0.2, 0.05, 8.0 * M_PI / 180.0};
  hal::Pose2 guess{0.25, 0.02, 6.0 * M_PI / 180.0};
};

const Pair& scans() {
  static const Pair p = [] {
    const sim::World world = sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/seed_lab.sdf");
    const sim::Scene scene(world, {});
    const sim::LidarModel lidar{sim::LidarConfig{}};
    sim::Rng rng(1);
    Pair out;
    const double x = 4.0, y = 3.0, yaw = 0.3;
    const Eigen::Isometry3d A = Eigen::Translation3d(x, y, 0.3) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d M = Eigen::Translation3d(out.motion.x_m, out.motion.y_m, 0.0) *
                                Eigen::AngleAxisd(out.motion.yaw_rad, Eigen::Vector3d::UnitZ());
    out.ref = lidar.scan(scene, A, 0.0, rng);
    out.cur = lidar.scan(scene, A * M, 0.04, rng);
    return out;
  }();
  return p;
}

void report(benchmark::State& state, const stack::ScanMatchResult& r) {
  const Pair& p = scans();
  state.counters["converged"] = r.converged;
  state.counters["iterations"] = r.iterations;
  state.counters["error_mm"] = 1e3 * std::hypot(r.delta.x_m - p.motion.x_m, r.delta.y_m - p.motion.y_m);
  state.counters["error_deg"] = std::abs(r.delta.yaw_rad - p.motion.yaw_rad) * 180.0 / M_PI;
}

void BM_MatchScans(benchmark::State& state) {
  const Pair& p = scans();
  stack::ScanMatchResult r;
  for (auto _ : state) {
    r = stack::match_scans(p.ref, p.cur, p.guess);
    benchmark::DoNotOptimize(r.delta);
  }
  report(state, r);
}
BENCHMARK(BM_MatchScans)->Unit(benchmark::kMicrosecond);

void BM_MatchPrepared(benchmark::State& state) {
  const Pair& p = scans();
  stack::ScanMatcher matcher;
  matcher.set_reference(p.ref);
  stack::ScanMatchResult r;
  for (auto _ : state) {
    r = matcher.match(p.cur, p.guess);
    benchmark::DoNotOptimize(r.delta);
  }
  report(state, r);
}
BENCHMARK(BM_MatchPrepared)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
