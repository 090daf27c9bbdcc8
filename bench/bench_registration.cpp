// Pairwise registration, side by side in one run on one core: our Fast
// method, the colour-ICP paper's method and PCL GICP (the reconstruction
// robot), on the Stanford bunny (bun045 -> bun000, ground truth bun.conf) and
// on a simulated RGB-D pair (seed_lab, ground truth = the true camera poses).
// Prints one row per registration and a summary with the speed ratio.
// `icl`: seven pairs rendered in apartment.sdf's living room with the ICL-NUIM
// Kinect noise model instead of our simulator's (icl_nuim_pairs.hpp).
// Usage: bench_registration [all|bunny|rgbd|rgbd_smoothed|icl [fast|fast_geom|fast_knn|color_icp|gicp|gicp_wide]] (default all, every method).
// Data dir: AIMBOT_DATA_DIR. AIMBOT_BENCH_COLOUR_WEIGHT / AIMBOT_BENCH_COLOUR_FLOOR override fast's colour_weight /
// colour_gradient_floor (for tuning), AIMBOT_BENCH_DENOISE_RATIO its fast_denoise_thickness_ratio (-1: off); AIMBOT_BENCH_ICL_NOISE="shift,disparity,distortion,colour[,ambient[,fb_steps_cm]]" the icl noise,
// AIMBOT_BENCH_ICL_NO_EXPOSURE: no exposure change between its frames; AIMBOT_BENCH_ICL_SEED=N: other noise
// draws; AIMBOT_BENCH_ICL_VECTORS: print each error as a vector (analysis).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>

#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/stanford_conf.hpp"
#include "aimbot/stack/registration.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/sim/simulator.hpp"
#include "icl_nuim_pairs.hpp"

namespace {

namespace fs = std::filesystem;
using aimbot::stack::RegistrationMethod;
using aimbot::stack::RegistrationOptions;

// Thread CPU time: the one-core cost, robust to other load on the machine.
double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

aimbot::stack::RegistrationResult timed(const aimbot::hal::PointCloud& source, const aimbot::hal::PointCloud& target,
                                        const Eigen::Isometry3d& init, const RegistrationOptions& o, double& cpu) {
  const double t0 = cpu_ms();
  auto r = aimbot::stack::register_clouds(source, target, init, o);
  cpu = cpu_ms() - t0;
  return r;
}

struct Errors {
  double rot_deg, trans_mm;
};

Errors errors(const Eigen::Isometry3d& est, const Eigen::Isometry3d& gt) {
  const Eigen::Isometry3d d = gt.inverse() * est;
  return {Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI, (est.translation() - gt.translation()).norm() * 1000.0};
}


struct Summary {
  std::vector<double> rot, trans, ms;
  int failed = 0;
};
std::map<std::string, Summary> g_summary;
std::string g_only;  // optional method filter (argv[2])

void row(const std::string& pair, const char* method, double voxel_m, const std::string& start,
         const aimbot::stack::RegistrationResult& r, double cpu, const Eigen::Isometry3d& gt) {
  // A fallback result is scored as returned (the initial guess): honest.
  const Errors e = errors(r.T_target_source, gt);
  std::printf("%-7s %-9s %5.1f  %-10s %8.3f %9.3f %8.1f %8.1f  %-3s %5.2f %5d  %s%s%s\n", pair.c_str(), method, voxel_m * 1000,
              start.c_str(), e.rot_deg, e.trans_mm, cpu, r.seconds * 1000, r.converged ? "yes" : "NO", r.inlier_ratio,
              r.iterations, r.failure.c_str(), r.failure.empty() || r.note.empty() ? "" : "; ", r.note.c_str());
  char key[128];
  std::snprintf(key, sizeof key, "%-7s %-9s %5.1f", pair.c_str(), method, voxel_m * 1000);
  Summary& s = g_summary[key];
  s.rot.push_back(e.rot_deg);
  s.trans.push_back(e.trans_mm);
  s.ms.push_back(cpu);
  if (!r.converged) ++s.failed;
}

void header() {
  std::printf("%-7s %-9s %5s  %-10s %8s %9s %8s %8s  %-3s %5s %5s  %s\n", "pair", "method", "vox", "start", "rot_deg",
              "trans_mm", "cpu_ms", "wall_ms", "ok", "inl", "iter", "failure / note");
}

// The configurations compared. `gicp` is PCL GICP with the robot's adaptive
// distance (5 mm, x1.5 until converged); `gicp_wide` is PCL GICP started at the
// bound (one attempt): PCL's best case, for the speed ratio at equal accuracy.
// color_icp gets 200 iterations: the paper iterates to convergence.
// fast_geom is the Fast method with its colour term off (geometric GICP);
// on the bunny (no colour) it is the same as fast. fast_knn is fast_geom with
// the finest target covariances from 8 nearest centroids (RGB-D only).
struct Config {
  const char* label;
  RegistrationMethod method;
  bool wide = false;
  bool geometric = false;
  bool knn = false;
};
const Config kConfigs[] = {{"fast", RegistrationMethod::Fast},
                           {"fast_geom", RegistrationMethod::Fast, false, true},
                           {"fast_knn", RegistrationMethod::Fast, false, true, true},
                           {"color_icp", RegistrationMethod::ColorIcp},
                           {"gicp", RegistrationMethod::PclGicp},
                           {"gicp_wide", RegistrationMethod::PclGicp, true}};

RegistrationOptions options_for(const Config& c, double voxel_m, double max_corr_m) {
  RegistrationOptions o;
  o.method = c.method;
  o.voxel_m = voxel_m;
  o.max_correspondence_m = max_corr_m;
  if (c.method == RegistrationMethod::ColorIcp) o.max_iterations = 200;
  if (c.wide) o.gicp_start_correspondence_m = max_corr_m;
  if (c.knn) o.knn_fine_max_points_per_cell = 1e9;  // always search
  if (c.geometric) o.colour_weight = 0.0;
  else if (const char* w = std::getenv("AIMBOT_BENCH_COLOUR_WEIGHT"); w && c.method == RegistrationMethod::Fast)
    o.colour_weight = std::atof(w);
  if (const char* f = std::getenv("AIMBOT_BENCH_COLOUR_FLOOR"); f && c.method == RegistrationMethod::Fast)
    o.colour_gradient_floor = std::atof(f);
  if (const char* d = std::getenv("AIMBOT_BENCH_DENOISE_RATIO"); d && c.method == RegistrationMethod::Fast)
    o.fast_denoise_thickness_ratio = std::atof(d);
  return o;
}

void bench_bunny(const fs::path& dir) {
  const fs::path reg = dir / "registration";
  if (!fs::exists(reg / "bun000.ply") || !fs::exists(reg / "bun045.ply") || !fs::exists(reg / "bun.conf")) {
    std::printf("bunny: SKIPPED (no %s/bun000.ply, bun045.ply, bun.conf; set AIMBOT_DATA_DIR)\n", reg.c_str());
    return;
  }
  const auto target = aimbot::io::read_cloud((reg / "bun000.ply").string()).cloud;
  const auto source = aimbot::io::read_cloud((reg / "bun045.ply").string()).cloud;
  const auto conf = aimbot::io::read_stanford_conf((reg / "bun.conf").string());
  const Eigen::Isometry3d gt = conf.at("bun000.ply").inverse() * conf.at("bun045.ply");
  std::printf("bunny bun045 (%zu points) -> bun000 (%zu points), true rotation %.2f deg; no colour: color_icp runs "
              "geometry only\n", source.size(), target.size(), Eigen::AngleAxisd(gt.linear()).angle() * 180 / M_PI);
  std::vector<std::pair<std::string, Eigen::Isometry3d>> starts = {{"identity", Eigen::Isometry3d::Identity()}};
  std::mt19937 rng(42);
  std::normal_distribution<double> n01;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Vector3d dir3 = Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Isometry3d P = Eigen::Translation3d(0.05 * dir3) * Eigen::AngleAxisd(10.0 * M_PI / 180, axis);
    starts.emplace_back("gt+5cm10d" + std::to_string(k), P * gt);
  }
  header();
  for (const double voxel : {0.002, 0.005}) {
    for (const auto& c : kConfigs) {
      if ((!g_only.empty() && g_only != c.label) || c.geometric) continue;  // no colour: fast_geom = fast
      for (const auto& [name, init] : starts) {
        RegistrationOptions o = options_for(c, voxel, 0.05);  // a third of the bunny
        o.max_rmse_m = 0.005;
        double cpu = 0;
        const auto r = timed(source, target, init, o, cpu);
        row("bunny", c.label, voxel, name, r, cpu, gt);
      }
    }
  }
}

// One RGB-D frame of the simulator as a cloud in the optical frame, with the
// true camera pose (ground truth, bench only): raw depth (as `aimbot sense`
// takes it), or smoothed as the robot makes its scans (rgbd_cloud.hpp).
std::pair<aimbot::hal::PointCloud, Eigen::Isometry3d> capture(const aimbot::sim::World& world,
                                                              const aimbot::hal::RobotDescription& robot, double x_m,
                                                              double y_m, double yaw_deg, std::uint64_t seed, bool smoothed) {
  aimbot::sim::SimConfig config;
  config.seed = seed;
  aimbot::sim::Simulator s(world, robot, config, aimbot::hal::Pose2{x_m, y_m, yaw_deg * M_PI / 180.0});
  s.camera().request_capture();
  s.step();
  const auto f = s.camera().take_frame();
  if (smoothed) return {aimbot::stack::rgbd_to_cloud(*f), s.true_T_world_camera_at_last_frame()};
  aimbot::hal::PointCloud c;
  const auto& k = f->intrinsics;
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
      const float z = f->depth_m[i];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      c.points.emplace_back(static_cast<float>((u - k.cx_px) / k.fx_px * z), static_cast<float>((v - k.cy_px) / k.fy_px * z), z);
      c.colors.emplace_back(f->rgb[3 * i], f->rgb[3 * i + 1], f->rgb[3 * i + 2]);
    }
  return {c, s.true_T_world_camera_at_last_frame()};
}

void bench_rgbd(bool smoothed) {
  const char* pair = smoothed ? "rgbd_s" : "rgbd";
  const auto world = aimbot::sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/seed_lab.sdf");
  const auto robot = aimbot::hal::load_robot_description(std::string(AIMBOT_SOURCE_DIR) + "/robot/aimbot.urdf");
  // Facing the north-east corner (walls, posters, furniture); the second pose
  // 14 cm and 8 deg on.
  const auto [ca, Ta] = capture(world, robot, 5.8, 4.2, 40.0, 1, smoothed);
  const auto [cb, Tb] = capture(world, robot, 5.92, 4.28, 48.0, 2, smoothed);
  const Eigen::Isometry3d gt = Ta.inverse() * Tb;  // b (source) -> a (target)
  struct { aimbot::hal::PointCloud cloud; } fa{ca}, fb{cb};
  // Kept for `aimbot register` by hand (VIEWPOINT = true camera pose).
  const fs::path keep = fs::temp_directory_path() / "aimbot_bench_registration";
  fs::create_directories(keep);
  aimbot::io::write_pcd((keep / (std::string(pair) + "_target.pcd")).string(), ca, Ta);
  aimbot::io::write_pcd((keep / (std::string(pair) + "_source.pcd")).string(), cb, Tb);
  std::printf("%s seed_lab 640x480 (%s depth): source %zu points, target %zu points; true motion %.1f mm, %.2f deg; start = identity\n",
              pair, smoothed ? "smoothed" : "raw", fb.cloud.size(), fa.cloud.size(), gt.translation().norm() * 1000, Eigen::AngleAxisd(gt.linear()).angle() * 180 / M_PI);
  header();
  for (const auto& c : kConfigs)
    for (int rep = 0; rep < 3; ++rep) {
      if (!g_only.empty() && g_only != c.label) continue;
      const RegistrationOptions o = options_for(c, 0.02, 0.3);
      double cpu = 0;
      const auto r = timed(fb.cloud, fa.cloud, Eigen::Isometry3d::Identity(), o, cpu);
      row(pair, c.label, 0.02, "identity", r, cpu, gt);
    }
}

// The seven ICL-NUIM-like pairs, every method once per pair from identity
// (2 cm voxels, 0.3 m search as on the seed_lab pair).
void bench_icl() {
  const auto world = aimbot::sim::load_world(std::string(AIMBOT_SOURCE_DIR) + "/worlds/apartment.sdf");
  const aimbot::sim::Scene scene(world, {});
  aimbot::bench::IclNoise noise;
  if (const char* n = std::getenv("AIMBOT_BENCH_ICL_NOISE"))  // "shift,disparity,distortion,colour" (analysis)
    std::sscanf(n, "%lf,%lf,%lf,%lf,%lf,%lf", &noise.lateral_shift_px, &noise.disparity_noise, &noise.distortion,
                &noise.colour_noise, &noise.light_ambient, &noise.fb_steps_cm);
  if (std::getenv("AIMBOT_BENCH_ICL_NO_EXPOSURE")) noise.exposure_change = false;
  if (const char* s = std::getenv("AIMBOT_BENCH_ICL_SEED")) noise.seed_offset = std::strtoull(s, nullptr, 10);
  std::printf("icl: apartment living room, ICL-NUIM noise (shift %.2f px, disparity sigma %.3f of 1/8 px, distortion %.3f, "
              "colour sigma %.1f); start = identity\n", noise.lateral_shift_px, noise.disparity_noise, noise.distortion,
              noise.colour_noise);
  const auto pairs = aimbot::bench::icl_pairs();
  header();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto [target, source] = aimbot::bench::icl_pair_clouds(scene, pairs[p], noise);
    const Eigen::Isometry3d gt = pairs[p].T_world_target.inverse() * pairs[p].T_world_source;
    const std::string start = "pair" + std::to_string(p);
    // Kept for `aimbot register` by hand (VIEWPOINT = true camera pose).
    const fs::path keep = fs::temp_directory_path() / "aimbot_bench_registration";
    fs::create_directories(keep);
    aimbot::io::write_pcd((keep / ("icl_" + start + "_target.pcd")).string(), target, pairs[p].T_world_target);
    aimbot::io::write_pcd((keep / ("icl_" + start + "_source.pcd")).string(), source, pairs[p].T_world_source);
    std::printf("%s: source %zu points, target %zu points; true motion %.1f mm, %.2f deg, exposure %.3f\n", start.c_str(),
                source.size(), target.size(), gt.translation().norm() * 1000, Eigen::AngleAxisd(gt.linear()).angle() * 180 / M_PI,
                pairs[p].exposure_source);
    for (const auto& c : kConfigs) {
      if (!g_only.empty() && g_only != c.label) continue;
      const RegistrationOptions o = options_for(c, 0.02, 0.3);
      double cpu = 0;
      const auto r = timed(source, target, Eigen::Isometry3d::Identity(), o, cpu);
      row("icl", c.label, 0.02, start, r, cpu, gt);
      if (std::getenv("AIMBOT_BENCH_ICL_VECTORS")) {  // error in the target camera frame (analysis)
        const Eigen::Vector3d dt = (r.T_target_source.translation() - gt.translation()) * 1000;
        const Eigen::AngleAxisd da(gt.linear().transpose() * r.T_target_source.linear());
        std::printf("   dt_mm %.2f %.2f %.2f  drot_deg %.3f axis %.2f %.2f %.2f\n", dt.x(), dt.y(), dt.z(), da.angle() * 180 / M_PI,
                    da.axis().x(), da.axis().y(), da.axis().z());
      }
    }
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);  // one core for PCL too
  const std::string which = argc > 1 ? argv[1] : "all";
  if (argc > 2) g_only = argv[2];
  const char* env = std::getenv("AIMBOT_DATA_DIR");
  const fs::path data = env ? env : AIMBOT_DATA_DIR_DEFAULT;
  if (which == "all" || which == "bunny") bench_bunny(data);
  if (which == "all" || which == "rgbd") bench_rgbd(false);
  if (which == "all" || which == "rgbd_smoothed") bench_rgbd(true);
  if (which == "all" || which == "icl") bench_icl();
  std::printf("\nsummary (failed = not converged, scored at the fallback pose)\n%-7s %-9s %5s  %8s %8s %9s %9s %8s %6s\n",
              "pair", "method", "vox", "rot_max", "rot_med", "trans_max", "trans_med", "cpu_med", "failed");
  for (const auto& [k, s] : g_summary)
    std::printf("%s  %8.3f %8.3f %9.3f %9.3f %8.1f %3d/%zu\n", k.c_str(), *std::max_element(s.rot.begin(), s.rot.end()),
                median(s.rot), *std::max_element(s.trans.begin(), s.trans.end()), median(s.trans), median(s.ms), s.failed, s.rot.size());
  for (const auto& [k, s] : g_summary) {
    if (k.find("fast     ") == std::string::npos) continue;
    for (const char* other : {"fast_geom", "color_icp", "gicp     ", "gicp_wide"}) {
      std::string g = k;
      g.replace(g.find("fast     "), 9, other);
      if (!g_summary.count(g)) continue;
      std::printf("speed %s: %s / fast = %.1fx (median CPU times)\n", k.c_str(), other, median(g_summary[g].ms) / median(s.ms));
    }
  }
  return 0;
}
