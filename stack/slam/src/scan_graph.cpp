#include "aimbot/stack/scan_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "aimbot/stack/pose_graph.hpp"

namespace aimbot::stack {

namespace {

struct Pair {
  int ref = 0, cur = 0;  // edge ref -> cur: cur's pose in ref's frame
  bool loop = false;
};

// Positions hashed on a grid of the loop radius: a scan's earlier visits lie
// in the 3x3 cells around it.
class PositionIndex {
 public:
  PositionIndex(const std::vector<hal::Pose2>& poses, double cell_m) : cell_m_(cell_m) {
    for (std::size_t k = 0; k < poses.size(); ++k) cells_[key(cell_of(poses[k].x_m), cell_of(poses[k].y_m))].push_back(static_cast<int>(k));
  }
  template <class F>
  void for_each_near(const hal::Pose2& p, F&& f) const {
    const long long cx = cell_of(p.x_m), cy = cell_of(p.y_m);
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int k : it->second) f(k);
      }
  }

 private:
  long long cell_of(double v) const { return static_cast<long long>(std::floor(v / cell_m_)); }
  static std::uint64_t key(long long x, long long y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffULL);
  }
  double cell_m_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

// For each scan, the first later scans at least spacing x 1, 2, 4 ... of
// travel (or turn) away: a fast LiDAR's neighbours, 2 cm apart, are matched
// from a baseline long enough that chaining them does not add up their noise;
// a robot standing still gets no edge (its motion prior holds it).
void add_sequential_pairs(const std::vector<hal::Pose2>& poses, const ScanGraphOptions& o, std::vector<Pair>& pairs) {
  const int n = static_cast<int>(poses.size());
  for (int i = 0; i < n; ++i) {
    double travel = 0.0, turn = 0.0, factor = 1.0;
    int added = 0;
    for (int j = i + 1; j < n && added < o.sequential_partners; ++j) {
      const hal::Pose2 step = between(poses[static_cast<std::size_t>(j - 1)], poses[static_cast<std::size_t>(j)]);
      travel += std::hypot(step.x_m, step.y_m);
      turn += std::abs(step.yaw_rad);
      if (travel < factor * o.sequential_spacing_m && turn < factor * o.sequential_spacing_rad) continue;
      pairs.push_back({i, j, false});
      ++added;
      factor *= 2.0;
    }
  }
}

// For each scan, the nearest scan of each of its earlier visits to the place
// (a visit: a run of scans without a gap of `loop_min_index_gap`), nearest
// visits first.
void add_loop_pairs(const std::vector<hal::Pose2>& poses, const ScanGraphOptions& o, std::vector<Pair>& pairs) {
  if (o.loop_partners <= 0) return;
  const PositionIndex index(poses, o.loop_radius_m);
  std::vector<std::pair<int, double>> near;  // (scan, distance)
  struct Visit {
    int scan;
    double dist;
  };
  std::vector<Visit> visits;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const hal::Pose2& pi = poses[i];
    near.clear();
    index.for_each_near(pi, [&](int j) {
      if (j > static_cast<int>(i) - o.loop_min_index_gap) return;
      const double d = std::hypot(poses[static_cast<std::size_t>(j)].x_m - pi.x_m, poses[static_cast<std::size_t>(j)].y_m - pi.y_m);
      if (d > o.loop_radius_m) return;
      if (std::abs(wrap_angle(poses[static_cast<std::size_t>(j)].yaw_rad - pi.yaw_rad)) > o.loop_max_yaw_rad) return;
      near.emplace_back(j, d);
    });
    if (near.empty()) continue;
    std::sort(near.begin(), near.end());
    visits.clear();
    for (std::size_t k = 0; k < near.size(); ++k) {
      const bool new_visit = k == 0 || near[k].first - near[k - 1].first > o.loop_min_index_gap;
      if (new_visit) visits.push_back({near[k].first, near[k].second});
      else if (near[k].second < visits.back().dist) visits.back() = {near[k].first, near[k].second};
    }
    std::sort(visits.begin(), visits.end(), [](const Visit& a, const Visit& b) { return a.dist < b.dist; });
    const std::size_t n = std::min<std::size_t>(visits.size(), static_cast<std::size_t>(o.loop_partners));
    for (std::size_t k = 0; k < n; ++k) pairs.push_back({visits[k].scan, static_cast<int>(i), true});
  }
}

// Information of the residual e = z^-1 (T_ref^-1 T_cur) (pose_graph.hpp) from
// the match's covariance in base (laser_increment_to_base), rotated into the
// measurement's frame, plus the floor.
Eigen::Matrix3d residual_information(const Eigen::Matrix3d& covariance_base, const hal::Pose2& z, const ScanGraphOptions& o) {
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G.topLeftCorner<2, 2>() << std::cos(z.yaw_rad), std::sin(z.yaw_rad), -std::sin(z.yaw_rad), std::cos(z.yaw_rad);
  Eigen::Matrix3d cov = G * covariance_base * G.transpose();
  cov.diagonal() += Eigen::Vector3d(o.sigma_floor_m * o.sigma_floor_m, o.sigma_floor_m * o.sigma_floor_m,
                                    o.sigma_floor_rad * o.sigma_floor_rad);
  return cov.inverse();
}

}  // namespace

std::vector<hal::Pose2> refine_scan_graph(const std::vector<const hal::LaserScan*>& scans, const hal::Pose2& T_base_laser,
                                          const std::vector<hal::Pose2>& T_map_base, const ScanGraphOptions& o,
                                          ScanGraphStats* stats_out) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanGraphStats stats;
  stats.scans = scans.size();
  std::vector<hal::Pose2> poses = T_map_base;
  const int n = static_cast<int>(std::min(scans.size(), poses.size()));
  poses.resize(static_cast<std::size_t>(n));
  const hal::Pose2 T_laser_base = inverse(T_base_laser);
  ScanMatcher matcher(o.matcher);
  for (int round = 0; round < o.rounds && n > 1; ++round) {
    std::vector<Pair> pairs;
    add_sequential_pairs(poses, o, pairs);
    add_loop_pairs(poses, o, pairs);
    // Grouped by reference scan: its lines and search tables are built once.
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.ref < b.ref; });

    PoseGraph graph;
    for (int i = 0; i < n; ++i) graph.add_node(poses[static_cast<std::size_t>(i)], i == 0);
    std::vector<char> linked(static_cast<std::size_t>(n), 0);  // has an accepted sequential edge from behind
    int reference = -1;
    for (const Pair& p : pairs) {
      if (p.ref != reference) {
        matcher.set_reference(*scans[static_cast<std::size_t>(p.ref)]);
        reference = p.ref;
      }
      const hal::Pose2 prior = between(poses[static_cast<std::size_t>(p.ref)], poses[static_cast<std::size_t>(p.cur)]);
      const hal::Pose2 guess = compose(compose(T_laser_base, prior), T_base_laser);
      const ScanMatchResult r = matcher.match(*scans[static_cast<std::size_t>(p.cur)], guess);
      const BaseIncrement z = laser_increment_to_base(r.delta, r.covariance, T_base_laser);
      const hal::Pose2 correction = between(prior, z.delta_base);
      if (!r.converged || r.inlier_ratio < o.min_inlier_ratio || r.rmse_m > o.max_rmse_m ||
          std::hypot(correction.x_m, correction.y_m) > o.max_correction_m ||
          std::abs(correction.yaw_rad) > o.max_correction_rad) {
        ++stats.rejected;
        continue;
      }
      graph.add_edge({p.ref, p.cur, z.delta_base, residual_information(z.covariance, z.delta_base, o), true});
      if (p.loop) ++stats.loop_edges;
      else {
        ++stats.sequential_edges;
        linked[static_cast<std::size_t>(p.cur)] = 1;
      }
    }
    // Consecutive scans keep a weak prior at their SLAM-relative pose: along
    // a corridor every match is degenerate (its covariance is huge there) and
    // the SLAM estimate, which held odometry's advance, is all there is.
    for (int i = 1; i < n; ++i) {
      const hal::Pose2 prior = between(poses[static_cast<std::size_t>(i - 1)], poses[static_cast<std::size_t>(i)]);
      const double sxy = o.motion_prior_sigma_m + o.motion_prior_sigma_per_m * std::hypot(prior.x_m, prior.y_m);
      const double syaw = o.motion_prior_sigma_rad + o.motion_prior_sigma_per_rad * std::abs(prior.yaw_rad);
      graph.add_edge({i - 1, i, prior, diagonal_information(sxy, syaw), false});
      if (!linked[static_cast<std::size_t>(i)]) ++stats.unmatched;
    }
    if (o.absolute_prior_sigma_m > 0) {
      // Edges from the fixed first node act as absolute priors.
      const Eigen::Matrix3d info = diagonal_information(o.absolute_prior_sigma_m, o.absolute_prior_sigma_rad);
      for (int i = 1; i < n; ++i)
        graph.add_edge({0, i, between(T_map_base[0], T_map_base[static_cast<std::size_t>(i)]), info, false});
    }
    PoseGraphOptions po;
    po.max_iterations = 30;
    po.huber_delta = o.huber_delta;
    stats.converged = graph.optimize(po).converged;
    poses = graph.poses();
    ++stats.rounds;
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats_out) *stats_out = stats;
  return poses;
}

}  // namespace aimbot::stack
