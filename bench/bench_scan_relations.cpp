// Pairwise scan-matcher accuracy against the Kümmerle et al. reference
// relations (issue 3): for every relation whose two scans are at most
// --max-dt seconds apart, the two raw scans are matched with point-to-line ICP
// (stack/scan_matching) from the odometry's relative pose, and the result is
// compared with the relation. This isolates the local matcher from SLAM: the
// benchmark metric cannot beat what the pairwise matches reach.
//   bench_scan_relations LOG RELATIONS [--max-dt S] [--corr M] [--trim F] [--fit M]
//                        [--keep-every N --keep-offset K]   (only beams i % N == K: one interlaced sweep)
// Prints one JSON line: pairs, matched, converged, trans/rot mean of the ICP
// and of odometry alone.
//   bench_scan_relations LOG RELATIONS --refine TRAJ.tum [--refine-out OUT.tum] [--graph "key=value ..."]
// re-runs the scan graph (stack/slam/scan_graph.hpp) from a saved trajectory
// and prints the metric before and after.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "aimbot/eval/slam_benchmark.hpp"
#include "aimbot/hal/pose2.hpp"
#include "aimbot/io/laser_log.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/stack/scan_graph.hpp"
#include "aimbot/stack/scan_matcher.hpp"

namespace {

using namespace aimbot;

// "key=value ..." over the scan graph's options (experiments).
bool set_graph_options(const std::string& text, stack::ScanGraphOptions& g) {
  std::istringstream in(text);
  std::string kv;
  while (in >> kv) {
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq);
    const double v = eq == std::string::npos ? 0.0 : std::atof(kv.c_str() + eq + 1);
    if (k == "yaw") g.loop_max_yaw_rad = v;
    else if (k == "radius") g.loop_radius_m = v;
    else if (k == "partners") g.loop_partners = static_cast<int>(v);
    else if (k == "seq") g.sequential_partners = static_cast<int>(v);
    else if (k == "spacing") g.sequential_spacing_m = v;
    else if (k == "spacing_rad") g.sequential_spacing_rad = v;
    else if (k == "inlier") g.min_inlier_ratio = v;
    else if (k == "rmse") g.max_rmse_m = v;
    else if (k == "corr") g.max_correction_m = v;
    else if (k == "floor") g.sigma_floor_m = v;
    else if (k == "floor_rad") g.sigma_floor_rad = v;
    else if (k == "prior") g.motion_prior_sigma_m = v;
    else if (k == "prior_per") g.motion_prior_sigma_per_m = v;
    else if (k == "abs") g.absolute_prior_sigma_m = v;
    else if (k == "abs_rad") g.absolute_prior_sigma_rad = v;
    else if (k == "rounds") g.rounds = static_cast<int>(v);
    else if (k == "huber") g.huber_delta = v;
    else if (k == "gap") g.loop_min_index_gap = static_cast<int>(v);
    else if (k == "trim") g.matcher.trim_fraction = v;
    else if (k == "mcorr") g.matcher.max_correspondence_dist_m = v;
    else if (k == "fit") g.matcher.line_fit_radius_m = v;
    else {
      std::fprintf(stderr, "bench_scan_relations: unknown graph option %s\n", k.c_str());
      return false;
    }
  }
  return true;
}

// Scan-graph refinement from a trajectory of the log's scans (TUM, one pose
// per scan in log order, e.g. `aimbot slam` with the refinement off), scored
// with the Kümmerle metric before and after.
int refine(const io::LaserLog& log, const std::vector<eval::SlamRelation>& relations, const std::string& from,
           const std::string& out, const stack::ScanGraphOptions& options) {
  const std::vector<hal::StampedPose> initial = io::read_tum(from);
  std::vector<const hal::LaserScan*> scans;
  std::vector<hal::Pose2> poses;
  std::size_t k = 0;
  for (const io::LaserLogRecord& r : log.records) {
    if (k < initial.size() && std::abs(initial[k].stamp - r.scan.stamp) < 1e-5) {
      scans.push_back(&r.scan);
      const Eigen::Isometry3d& T = initial[k].T;
      poses.push_back({T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))});
      ++k;
    }
  }
  if (k != initial.size()) {
    std::fprintf(stderr, "bench_scan_relations: %s: %zu of %zu poses match no scan in order\n", from.c_str(),
                 initial.size() - k, initial.size());
    return 2;
  }
  stack::ScanGraphStats stats;
  const std::vector<hal::Pose2> refined = stack::refine_scan_graph(scans, hal::Pose2{}, poses, options, &stats);
  std::vector<hal::StampedPose> est;
  for (std::size_t i = 0; i < refined.size(); ++i) est.push_back(io::pose2_to_stamped(scans[i]->stamp, refined[i]));
  if (!out.empty()) io::write_tum(out, est);
  const eval::SlamBenchmarkResult before = eval::slam_benchmark(initial, relations);
  const eval::SlamBenchmarkResult after = eval::slam_benchmark(est, relations);
  std::printf("{\"scans\": %zu, \"sequential_edges\": %zu, \"loop_edges\": %zu, \"rejected\": %zu, \"unmatched\": %zu, "
              "\"seconds\": %.3f, \"before_trans_mean_m\": %.4f, \"before_rot_mean_deg\": %.3f, "
              "\"after_trans_mean_m\": %.4f, \"after_trans_std_m\": %.4f, \"after_rot_mean_deg\": %.3f}\n",
              stats.scans, stats.sequential_edges, stats.loop_edges, stats.rejected, stats.unmatched, stats.seconds,
              before.trans_mean_m, before.rot_mean_deg, after.trans_mean_m, after.trans_std_m, after.rot_mean_deg);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_scan_relations LOG RELATIONS [--max-dt S] [--corr M] [--trim F] [--fit M] "
                 "[--keep-every N --keep-offset K] | --refine TRAJ.tum [--refine-out OUT.tum] [--graph \"key=value ...\"]\n");
    return 2;
  }
  double max_dt_s = 2.0;
  hal::Pose2 T_base_laser;
  int keep_every = 1, keep_offset = 0;
  stack::ScanMatcherConfig config;
  std::string refine_from, refine_out;
  stack::ScanGraphOptions graph_options;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (k == "--refine") refine_from = argv[i + 1];
    else if (k == "--refine-out") refine_out = argv[i + 1];
    else if (k == "--graph") {
      if (!set_graph_options(argv[i + 1], graph_options)) return 2;
    } else if (k == "--max-dt") max_dt_s = v;
    else if (k == "--corr") config.max_correspondence_dist_m = v;
    else if (k == "--trim") config.trim_fraction = v;
    else if (k == "--fit") config.line_fit_radius_m = v;
    else if (k == "--keep-every") keep_every = static_cast<int>(v);
    else if (k == "--keep-offset") keep_offset = static_cast<int>(v);
    else {
      std::fprintf(stderr, "bench_scan_relations: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  try {
    const io::LaserLog log = io::read_laser_log(argv[1]);
    const std::vector<eval::SlamRelation> relations = eval::read_slam_relations(argv[2]);
    if (!refine_from.empty()) return refine(log, relations, refine_from, refine_out, graph_options);
    std::map<double, std::size_t> by_stamp;
    for (std::size_t k = 0; k < log.records.size(); ++k) by_stamp[log.records[k].scan.stamp] = k;
    auto find = [&](double t) -> const io::LaserLogRecord* {
      auto it = by_stamp.lower_bound(t - 1e-3);
      if (it == by_stamp.end() || std::abs(it->first - t) > 1e-3) return nullptr;
      return &log.records[it->second];
    };
    std::size_t pairs = 0, matched = 0, converged = 0;
    double icp_t = 0, icp_r = 0, odo_t = 0, odo_r = 0;
    for (const eval::SlamRelation& rel : relations) {
      if (std::abs(rel.t2_s - rel.t1_s) > max_dt_s) continue;
      ++pairs;
      const io::LaserLogRecord* a = find(rel.t1_s);
      const io::LaserLogRecord* b = find(rel.t2_s);
      if (!a || !b || !a->has_odom || !b->has_odom) continue;
      ++matched;
      const hal::Pose2 odo = hal::between(a->odom, b->odom);
      const hal::Pose2 guess = hal::compose(hal::compose(hal::inverse(T_base_laser), odo), T_base_laser);
      auto sub = [&](hal::LaserScan s) {
        for (std::size_t i = 0; i < s.ranges_m.size(); ++i)
          if (static_cast<int>(i) % keep_every != keep_offset) s.ranges_m[i] = std::nanf("");
        return s;
      };
      stack::ScanMatchResult r = stack::match_scans(sub(a->scan), sub(b->scan), guess, config);
      r.delta = hal::compose(hal::compose(T_base_laser, r.delta), hal::inverse(T_base_laser));
      converged += r.converged;
      auto err = [&](const hal::Pose2& est, double& t, double& ro) {
        const hal::Pose2 e = hal::between(rel.delta, est);
        t += std::hypot(e.x_m, e.y_m);
        ro += std::abs(e.yaw_rad) * 180.0 / M_PI;
      };
      err(r.delta, icp_t, icp_r);
      err(odo, odo_t, odo_r);
    }
    const double n = matched > 0 ? static_cast<double>(matched) : 1.0;
    std::printf("{\"pairs\": %zu, \"matched\": %zu, \"converged\": %zu, \"icp_trans_mean_m\": %.4f, "
                "\"icp_rot_mean_deg\": %.3f, \"odometry_trans_mean_m\": %.4f, \"odometry_rot_mean_deg\": %.3f}\n",
                pairs, matched, converged, icp_t / n, icp_r / n, odo_t / n, odo_r / n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_scan_relations: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
