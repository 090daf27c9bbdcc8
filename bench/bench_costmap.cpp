// Costmap performance (issue 11), one core. Figures printed by Google Benchmark
// (counters `ms` are this thread's CPU time per call, steadier than wall
// time on a shared machine):
//   BM_Inflate2000       Inflator::inflate on a 2000 x 2000 office-like grid
//                        (5 cm cells, inflation radius 0.8 m): counters ms and
//                        vs_nav2 = ms / 48.9 (Nav2's documented single-threaded
//                        time for 4M cells; target <= 10 ms).
//   BM_InflateWillow     the same on the real Willow Garage map (AIMBOT_DATA_DIR)
//                        split to 5 cm cells and tiled 2 x 2 (counter `cells`).
//   BM_InflateNav2Style  Nav2's own algorithm (InflationLayer::updateCosts: a
//                        wavefront from the lethal cells in distance bins,
//                        4-connected, each cell keeping its source obstacle)
//                        re-implemented here on the office grid, for a
//                        same-machine ratio: ours_vs_nav2_style.
//   BM_DepthLayer        one 640 x 480 Xtion frame of worlds/office_tables.sdf
//                        (rendered by sim::RgbdModel) at stride 1 and 2
//                        (target <= 5 ms at the default stride 2).
//   BM_ObstacleLayerScan one 541-beam LMS100 scan of the same world.
//   BM_LocalUpdate       a LocalCostmap step: recenter + scan + depth frame +
//                        combine + inflate of the 6 x 6 m window.
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>

#include "aimbot/io/map_io.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"

namespace {

using namespace aimbot;
using namespace aimbot::stack::costmap;
const std::string kSrc = AIMBOT_SOURCE_DIR;
constexpr double kNav2Inflation4M_ms = 48.9;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Times `f` per iteration in thread CPU time; sets the `ms` counter.
template <typename F>
double run_timed(benchmark::State& state, F&& f) {
  double s = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu_s();
    f();
    s += thread_cpu_s() - t0;
  }
  const double ms = 1e3 * s / static_cast<double>(state.iterations());
  state.counters["ms"] = ms;
  return ms;
}

// Rooms of 4-8 m between 10 cm walls with 1 m doors, desks and chair legs.
Costmap office_grid(int side_cells) {
  GridFrame f;
  f.width = f.height = side_cells;
  f.resolution_m = 0.05;
  Costmap c(f, kFreeSpace);
  std::mt19937 rng(11);
  auto box = [&](int x0, int y0, int x1, int y1) {
    for (int y = std::max(0, y0); y < std::min(side_cells, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(side_cells, x1); ++x) c.at(x, y) = kLethalObstacle;
  };
  std::uniform_int_distribution<int> room(80, 160), door(10, 60), small(0, 1000000);
  std::vector<int> xs{0}, ys{0};
  while (xs.back() < side_cells) xs.push_back(xs.back() + room(rng));
  while (ys.back() < side_cells) ys.push_back(ys.back() + room(rng));
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const int x0 = xs[i], x1 = xs[i + 1], y0 = ys[j], y1 = ys[j + 1];
      const int dx = x0 + door(rng), dy = y0 + door(rng);
      box(x0, y0, dx, y0 + 2), box(dx + 20, y0, x1, y0 + 2);  // south wall with a door
      box(x0, y0, x0 + 2, dy), box(x0, dy + 20, x0 + 2, y1);  // west wall with a door
      for (int k = 0; k < 3; ++k) {  // desks along the walls, chair legs
        const int w = x1 - x0, h = y1 - y0;
        const int bx = x0 + 6 + small(rng) % std::max(1, w - 40), by = y0 + 6 + small(rng) % std::max(1, h - 30);
        box(bx, by, bx + 32, by + 16);
        for (int leg = 0; leg < 4; ++leg) {
          const int lx = x0 + 4 + small(rng) % std::max(1, w - 8), ly = y0 + 4 + small(rng) % std::max(1, h - 8);
          box(lx, ly, lx + 1, ly + 1);
        }
      }
    }
  return c;
}

void inflate_bench(benchmark::State& state, const Costmap& in) {
  Inflator inflator(InflationOptions{0.30, 0.80, 4.0});
  Costmap out;
  inflator.inflate(in, out);  // buffers sized once
  const double ms = run_timed(state, [&] {
    inflator.inflate(in, out);
    benchmark::DoNotOptimize(out.cells().data());
  });
  state.counters["vs_nav2"] = ms / kNav2Inflation4M_ms;
  std::size_t lethal = 0, near = 0;
  for (std::size_t i = 0; i < in.cells().size(); ++i) {
    lethal += in.cells()[i] == kLethalObstacle;
    near += in.cells()[i] != kLethalObstacle && out.cells()[i] != in.cells()[i];
  }
  const auto n = static_cast<double>(in.cells().size());
  state.counters["cells"] = n;
  state.counters["lethal_frac"] = static_cast<double>(lethal) / n;
  state.counters["inflated_frac"] = static_cast<double>(near) / n;
}

void BM_Inflate2000(benchmark::State& state) { inflate_bench(state, office_grid(2000)); }
BENCHMARK(BM_Inflate2000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Willow Garage (0.10 m) as 5 cm cells (each cell split in 2 x 2), tiled 2 x 2.
void BM_InflateWillow(benchmark::State& state) {
  const char* env = std::getenv("AIMBOT_DATA_DIR");
  const std::string path = std::string(env && *env ? env : AIMBOT_DATA_DIR_DEFAULT) + "/maps/willow-2010-02-18-0.10.yaml";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("not found: " + path + " (set AIMBOT_DATA_DIR)").c_str());
    return;
  }
  const Costmap map = costmap_from_occupancy(io::read_map(path));
  const GridFrame& m = map.frame();
  GridFrame f = m;
  f.width = 4 * m.width;
  f.height = 4 * m.height;
  f.resolution_m = m.resolution_m / 2;
  Costmap in(f, kNoInformation);
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) in.at(c, r) = map.at((c / 2) % m.width, (r / 2) % m.height);
  inflate_bench(state, in);
}
BENCHMARK(BM_InflateWillow)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Nav2's inflation (nav2_costmap_2d/src/inflation_layer.cpp, updateCosts and
// enqueue), without its ROS plumbing: cells are visited in order of their
// distance (bins of squared distance in cells) to the lethal cell the
// wavefront came from.
class Nav2StyleInflation {
 public:
  explicit Nav2StyleInflation(const Inflator& costs) : costs_(costs) {}
  void inflate(const Costmap& in, Costmap& out) {
    out = in;
    const GridFrame& f = in.frame();
    const int r = static_cast<int>(costs_.options().inflation_radius_m / f.resolution_m);
    if (lut_.empty()) {
      bins_.resize(static_cast<std::size_t>(r * r) + 1);
      for (int d2 = 0; d2 <= r * r; ++d2) lut_.push_back(costs_.cost_at_distance(std::sqrt(d2) * f.resolution_m));
    }
    seen_.assign(f.size(), 0);
    for (int row = 0; row < f.height; ++row)
      for (int col = 0; col < f.width; ++col)
        if (in.at(col, row) == kLethalObstacle) bins_[0].push_back({col, row, col, row});
    for (auto& bin : bins_) {
      for (std::size_t i = 0; i < bin.size(); ++i) {  // enqueue may append to this bin
        const Cell c = bin[i];
        const std::size_t idx = f.index(c.x, c.y);
        if (seen_[idx]) continue;
        seen_[idx] = 1;
        const int d2 = (c.x - c.sx) * (c.x - c.sx) + (c.y - c.sy) * (c.y - c.sy);
        const std::uint8_t cost = lut_[static_cast<std::size_t>(d2)], old = out.cells()[idx];
        out.cells()[idx] = old == kNoInformation ? (cost >= kInscribedObstacle ? cost : old) : std::max(old, cost);
        if (c.x > 0) enqueue(f, c.x - 1, c.y, c, r);
        if (c.y > 0) enqueue(f, c.x, c.y - 1, c, r);
        if (c.x < f.width - 1) enqueue(f, c.x + 1, c.y, c, r);
        if (c.y < f.height - 1) enqueue(f, c.x, c.y + 1, c, r);
      }
      bin.clear();
    }
  }

 private:
  struct Cell {
    int x, y, sx, sy;
  };
  void enqueue(const GridFrame& f, int x, int y, const Cell& from, int r) {
    if (seen_[f.index(x, y)]) return;
    const int d2 = (x - from.sx) * (x - from.sx) + (y - from.sy) * (y - from.sy);
    if (d2 > r * r) return;
    bins_[static_cast<std::size_t>(d2)].push_back({x, y, from.sx, from.sy});
  }
  const Inflator& costs_;
  std::vector<std::uint8_t> lut_, seen_;
  std::vector<std::vector<Cell>> bins_;
};

void BM_InflateNav2Style(benchmark::State& state) {
  const Costmap in = office_grid(2000);
  Inflator inflator(InflationOptions{0.30, 0.80, 4.0});
  Nav2StyleInflation nav2(inflator);
  Costmap out, ours;
  nav2.inflate(in, out);
  double ours_s = 0.0;
  const double nav2_ms = run_timed(state, [&] {
    nav2.inflate(in, out);
    benchmark::DoNotOptimize(out.cells().data());
    const double t0 = thread_cpu_s();  // ours, alternated with it under the same load
    inflator.inflate(in, ours);
    ours_s += thread_cpu_s() - t0;
  });
  const double ours_ms = 1e3 * ours_s / static_cast<double>(state.iterations());
  state.counters["ms"] = nav2_ms - ours_ms;
  state.counters["ours_ms"] = ours_ms;
  state.counters["ours_vs_nav2_style"] = ours_ms / (nav2_ms - ours_ms);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < out.cells().size(); ++i) differ += out.cells()[i] != ours.cells()[i];
  state.counters["cells_differing"] = static_cast<double>(differ);
}
BENCHMARK(BM_InflateNav2Style)->Unit(benchmark::kMillisecond)->Iterations(5);

struct OfficeScene {
  sim::World world = sim::load_world(kSrc + "/worlds/office_tables.sdf");
  sim::Scene scene{world, {}};
};
const OfficeScene& office() {
  static const OfficeScene s;
  return s;
}

// Camera 1.1 m up at (x, y) turned 0.3 rad right of +x (from (0.9, 2.6)
// toward table A1 and the chair A1), 30 deg down.
Eigen::Isometry3d camera_pose(double x, double y) {
  Eigen::Matrix3d R_camlink_optical;
  R_camlink_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_camlink_optical;
  T.translation() = Eigen::Vector3d(x, y, 1.1);
  return T;
}

hal::RgbdFrame office_frame() {
  const sim::RgbdModel cam{sim::CameraConfig{}};
  sim::Rng rng(3);
  return cam.render(office().scene, camera_pose(0.9, 2.6), 0.0, rng);
}

hal::LaserScan office_scan(double x, double y) {
  const sim::LidarModel lidar{sim::LidarConfig{}};
  sim::Rng rng(4);
  return lidar.scan(office().scene, Eigen::Isometry3d(Eigen::Translation3d(x, y, 0.3)), 0.0, rng);
}

GridFrame office_frame_grid() {
  GridFrame f;
  f.width = 220;
  f.height = 160;
  f.resolution_m = 0.05;
  f.origin_m = Eigen::Vector2d(-0.5, -0.5);
  return f;
}

void BM_DepthLayer(benchmark::State& state) {
  const hal::RgbdFrame frame = office_frame();
  DepthLayerOptions o;
  o.stride_px = static_cast<int>(state.range(0));
  DepthLayer layer(office_frame_grid(), o);
  const Eigen::Isometry3d T = camera_pose(0.9, 2.6);
  run_timed(state, [&] {
    layer.add_frame(frame, T);
    benchmark::DoNotOptimize(layer.costs().cells().data());
  });
  std::size_t lethal = 0, valid = 0;
  for (const auto v : layer.costs().cells()) lethal += v == kLethalObstacle;
  for (const float z : frame.depth_m) valid += z > 0.0f;
  state.counters["lethal_cells"] = static_cast<double>(lethal);
  state.counters["valid_px"] = static_cast<double>(valid);
}
BENCHMARK(BM_DepthLayer)->ArgName("stride")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_ObstacleLayerScan(benchmark::State& state) {
  const hal::LaserScan scan = office_scan(0.9, 3.5);
  ObstacleLayer layer(office_frame_grid(), ObstacleLayerOptions{});
  run_timed(state, [&] {
    layer.add_scan(scan, hal::Pose2{0.9, 3.5, 0.0});
    benchmark::DoNotOptimize(layer.costs().cells().data());
  });
  state.counters["beams"] = static_cast<double>(scan.ranges_m.size());
}
BENCHMARK(BM_ObstacleLayerScan)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

void BM_LocalUpdate(benchmark::State& state) {
  const hal::RgbdFrame frame = office_frame();
  const hal::LaserScan scan = office_scan(0.9, 2.6);
  LocalCostmap local{CostmapOptions{}};
  double x = 0.9;
  run_timed(state, [&] {
    x = x > 1.5 ? 0.9 : x + 0.02;  // small moves: whole-cell shifts every few steps
    local.recenter(Eigen::Vector2d(x, 2.6));
    local.add_scan(scan, hal::Pose2{0.9, 2.6, 0.0});
    local.add_depth(frame, camera_pose(0.9, 2.6), 0.0);
    local.update();
    benchmark::DoNotOptimize(local.inflated().cells().data());
  });
}
BENCHMARK(BM_LocalUpdate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
