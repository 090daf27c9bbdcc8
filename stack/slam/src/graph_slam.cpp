#include "aimbot/stack/graph_slam.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "graph_slam_submap.hpp"

namespace aimbot::stack {


namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using graph_slam_detail::apply;

std::vector<Eigen::Vector2d> transformed(const hal::Pose2& T, const std::vector<Eigen::Vector2d>& pts) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(apply(T, p));
  return out;
}

// Keeps one point per cell of `cell_m` (the first seen): evenly weighted
// matching instead of near walls dominating.
std::vector<Eigen::Vector2d> thin(const std::vector<Eigen::Vector2d>& pts, double cell_m) {
  std::vector<Eigen::Vector2d> out;
  std::vector<std::pair<long long, long long>> seen;
  out.reserve(pts.size());
  for (const auto& p : pts) {
    const std::pair<long long, long long> key(static_cast<long long>(std::floor(p.x() / cell_m)),
                                              static_cast<long long>(std::floor(p.y() / cell_m)));
    bool dup = false;
    // Scan points are ordered by bearing: duplicates are neighbours.
    for (std::size_t k = seen.size() >= 4 ? seen.size() - 4 : 0; k < seen.size(); ++k) dup |= seen[k] == key;
    if (dup) continue;
    seen.push_back(key);
    out.push_back(p);
  }
  return out;
}

constexpr double kNoReturnRayM = 5.0;

}  // namespace

void scan_points_in_base(const hal::LaserScan& scan, const hal::Pose2& T_base_laser, double max_range_m,
                         std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& no_returns) {
  points.clear();
  no_returns.clear();
  const double rmax = std::min<double>(max_range_m, scan.range_max_m > 0 ? scan.range_max_m : max_range_m);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    if (std::isfinite(r) && r >= scan.range_min_m && r < rmax) points.push_back(apply(T_base_laser, r * dir));
    // A beam with no return clears only a short ray (Cartographer's
    // missing_data_ray_length): spurious no-returns (glass, black surfaces,
    // dropouts) must not clear free space through walls.
    else if (std::isinf(r) && r > 0) no_returns.push_back(apply(T_base_laser, std::min(rmax, kNoReturnRayM) * dir));
  }
}

GraphSlam::GraphSlam(const GraphSlamOptions& options) : options_(options) {}
GraphSlam::~GraphSlam() = default;

void GraphSlam::add_scan(const hal::LaserScan& scan, const hal::Pose2& T_base_laser, const std::optional<hal::Pose2>& odom) {
  ++stats_.scans;
  ScanRecord rec;
  rec.stamp = scan.stamp;
  scan_points_in_base(scan, T_base_laser, options_.max_range_m, rec.points, rec.no_returns);
  if (rec.points.size() < 10) {
    ++stats_.skipped_scans;
    return;
  }
  if (options_.refine_scan_graph) rec.scan = scan;
  T_base_laser_ = T_base_laser;
  refined_.clear();
  // Prediction: odometry increment, or with no odometry the last increment
  // per scan (never a velocity from stamp differences: stamps come in bursts).
  hal::Pose2 increment = last_increment_;
  if (odom && last_odom_) increment = between(*last_odom_, *odom);
  const hal::Pose2 predicted = scans_.empty() ? hal::Pose2{} : compose(last_pose_, increment);

  // Scans are matched once the robot moved match_distance_m (a couple of
  // cells) since the last match; the others follow odometry. Matching every
  // scan of a 25 Hz LiDAR (2 cm apart, under one cell) lets sparse far points
  // stick to the cells they were inserted at, and a robot in a corridor then
  // seems to stand still.
  auto moved = [&](const hal::Pose2& from, double dist_m, double angle_rad) {
    const hal::Pose2 d = between(from, predicted);
    return std::hypot(d.x_m, d.y_m) >= dist_m || std::abs(d.yaw_rad) >= angle_rad;
  };
  Placement p;
  p.T_map_scan = predicted;
  p.keyframe = last_keyframe_ < 0 || moved(node_pose(last_keyframe_), options_.keyframe_distance_m, options_.keyframe_angle_rad);
  p.match_now = p.keyframe || !last_matched_ || moved(*last_matched_, options_.match_distance_m, options_.match_angle_rad);
  const std::vector<Eigen::Vector2d> match_points = thin(rec.points, options_.resolution_m);
  bool placed = true;
  if (lost_) {
    const std::optional<Relocalization> found = try_relocalize(match_points, predicted, scan.stamp);
    if (found) {
      p = {found->T_map_scan, found->match, found->submap, true, true};
      skip_odometry_edge_ = true;
    } else {
      ++stats_.lost_scans;
      placed = false;
    }
  } else if (options_.local_matching && !active_.empty()) {
    placed = place_by_local_match(p, match_points, predicted, scan.stamp);
  }
  if (!placed) {
    // Lost: dead reckoning; the scan enters neither the map nor the trajectory.
    if (!scans_.empty()) last_increment_ = between(last_pose_, predicted);
    last_pose_ = predicted;
    if (odom) last_odom_ = odom;
    return;
  }
  if (p.match_now) last_matched_ = p.T_map_scan;
  if (!scans_.empty()) last_increment_ = between(last_pose_, p.T_map_scan);
  last_pose_ = p.T_map_scan;
  if (odom) last_odom_ = odom;

  if (p.keyframe) {
    scans_before_doubt_ = scans_.size() + 1;
    last_fit_s_ = scan.stamp;
    add_keyframe(rec, p.T_map_scan, p.local, p.matched);
    if (odom) keyframe_odom_.back() = *odom;
  } else {
    rec.keyframe = last_keyframe_;
    rec.T_key_scan = between(node_pose(last_keyframe_), p.T_map_scan);
  }
  scans_.push_back(std::move(rec));
  // An optimization inside add_keyframe may have moved the nodes: continue
  // from this scan's optimized pose.
  const ScanRecord& r = scans_.back();
  last_pose_ = compose(node_pose(r.keyframe), r.T_key_scan);
}

bool GraphSlam::place_by_local_match(Placement& p, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted,
                                     hal::Stamp stamp) {
  // A robot standing still is matched too, now and then, only to check
  // that the map still fits (a robot carried away while it stood).
  const bool verify = !p.match_now && options_.lost_after_failed_matches > 0 &&
                      stamp - last_match_stamp_s_ >= options_.verify_period_s;
  if (!p.match_now && !verify) return true;
  const int submap = active_.front();
  const hal::Pose2 T_map_anchor = node_pose(submaps_[static_cast<std::size_t>(submap)]->anchor);
  p.local = match_local(submap, points, predicted);
  p.matched = p.match_now ? submap : -1;
  last_match_stamp_s_ = stamp;
  // A match that scores yet sees a quarter of the scan through the map's
  // walls is a half fit: a robot carried, while it drove, to a view that
  // resembles the map near where odometry puts it. It counts as failed.
  const bool fits = p.local.ok && p.local.score >= options_.min_local_score &&
                    (options_.lost_after_failed_matches == 0 ||
                     contradiction(submap, points, compose(T_map_anchor, p.local.pose), true) < options_.lost_min_contradiction);
  if (fits) {
    if (p.match_now) p.T_map_scan = compose(T_map_anchor, p.local.pose);
    failed_matches_ = 0;
    scans_before_doubt_ = scans_.size() + 1;
    last_fit_s_ = stamp;
    return true;
  }
  ++stats_.local_fallbacks;
  p.local.ok = false;
  // A scan that fits badly because it sees new ground keeps the prediction
  // (and is a keyframe when due). One that puts walls where the map has seen
  // open floor contradicts it: no keyframe (it would write the misfit into
  // the submaps), and several in a row: lost.
  const bool contradicts = options_.lost_after_failed_matches > 0 &&
                           contradiction(submap, points, predicted) >= options_.lost_min_contradiction;
  if (!contradicts) {
    failed_matches_ = 0;
    return true;
  }
  p.keyframe = false;
  if (++failed_matches_ < options_.lost_after_failed_matches) return true;
  become_lost();
  return false;
}

MatchResult GraphSlam::match_local(int submap, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& predicted) {
  Submap& sm = *submaps_[static_cast<std::size_t>(submap)];
  const hal::Pose2 T_map_anchor = node_pose(sm.anchor);
  const auto t_field = std::chrono::steady_clock::now();
  sm.update_fields(options_.likelihood_sigma_m);
  const auto t_match = std::chrono::steady_clock::now();
  stats_.field_build_s += std::chrono::duration<double>(t_match - t_field).count();
  const MatchResult m = match_scan_wide(*sm.fine, *sm.coarse, points, between(T_map_anchor, predicted), options_.local_window,
                                        options_.local_candidates, options_.local_translation_weight,
                                        options_.local_rotation_weight, options_.local_prior_info);
  stats_.local_match_s += seconds_since(t_match);
  return m;
}

void GraphSlam::add_keyframe(ScanRecord& rec, const hal::Pose2& T_map_scan, const MatchResult& local, int matched) {
  const int node = graph_.add_node(T_map_scan);
  ++stats_.keyframes;
  keyframe_odom_.push_back(hal::Pose2{});
  if (matched >= 0 && local.ok) {
    const Submap& sm = *submaps_[static_cast<std::size_t>(matched)];
    graph_.add_edge({sm.anchor, node, local.pose, local.information, false});
  }
  if (last_keyframe_ >= 0 && last_odom_ && !skip_odometry_edge_) {
    // Odometry edge between consecutive keyframes (prior over the motion).
    const hal::Pose2 z = between(keyframe_odom_[static_cast<std::size_t>(last_keyframe_)], *last_odom_);
    const double dist = std::hypot(z.x_m, z.y_m);
    const double sxy = options_.odom_sigma_xy_floor_m + options_.odom_sigma_xy_per_m * dist;
    const double syaw = options_.odom_sigma_yaw_floor_rad + options_.odom_sigma_yaw_per_rad * std::abs(z.yaw_rad);
    graph_.add_edge({last_keyframe_, node, z, diagonal_information(sxy, syaw), false});
  } else if (last_keyframe_ >= 0 && !(matched >= 0 && local.ok)) {
    // No odometry and no match: keep the graph connected with a weak edge.
    graph_.add_edge({last_keyframe_, node, between(node_pose(last_keyframe_), T_map_scan),
                     diagonal_information(1.0, 1.0), false});
  }
  skip_odometry_edge_ = false;
  last_keyframe_ = node;
  rec.keyframe = node;
  rec.T_key_scan = hal::Pose2{};
  rec.is_keyframe = true;

  // Submaps: start a new one when none is active or the newest is half full.
  if (active_.empty() || submaps_[static_cast<std::size_t>(active_.back())]->keyframes >= options_.keyframes_per_submap / 2) {
    auto sm = std::make_unique<Submap>(options_.resolution_m);
    sm->anchor = node;
    submaps_.push_back(std::move(sm));
    active_.push_back(static_cast<int>(submaps_.size()) - 1);
    ++stats_.submaps;
  }
  for (int idx : active_) {
    Submap& sm = *submaps_[static_cast<std::size_t>(idx)];
    const hal::Pose2 T_anchor_scan = between(node_pose(sm.anchor), T_map_scan);
    if (!sm.grid->insert(Eigen::Vector2d(T_anchor_scan.x_m, T_anchor_scan.y_m), transformed(T_anchor_scan, rec.points),
                        transformed(T_anchor_scan, rec.no_returns)))
      ++stats_.grid_refused;
    sm.keyframes++;
    sm.nodes.push_back(node);
    sm.centre_sum += Eigen::Vector2d(T_anchor_scan.x_m, T_anchor_scan.y_m);
    sm.dirty = true;
  }
  if (submaps_[static_cast<std::size_t>(active_.front())]->keyframes >= options_.keyframes_per_submap) {
    finish_submap(active_.front());
    active_.erase(active_.begin());
  }
  const auto t_loop = std::chrono::steady_clock::now();
  if (options_.loop_closure && node % std::max(1, options_.loop_every_keyframes) == 0) try_loop_closure(node, rec.points);
  stats_.loop_search_s += seconds_since(t_loop);
  if (pending_loop_ && ++keyframes_since_optimize_ >= options_.optimize_every_keyframes) optimize();
}

void GraphSlam::finish_submap(int index) {
  Submap& done = *submaps_[static_cast<std::size_t>(index)];
  done.finished = true;
  const auto t_field = std::chrono::steady_clock::now();
  done.update_fields(options_.likelihood_sigma_m);
  done.grid.reset();
  stats_.field_build_s += seconds_since(t_field);
}

std::size_t GraphSlam::submap_bytes() const {
  std::size_t bytes = 0;
  for (const auto& sm : submaps_)
    bytes += (sm->grid ? sm->grid->memory_bytes() : 0) + (sm->fine ? sm->fine->memory_bytes() : 0) +
             (sm->coarse ? sm->coarse->memory_bytes() : 0) + (sm->precomputed ? sm->precomputed->memory_bytes() : 0);
  return bytes;
}

void GraphSlam::try_loop_closure(int node, const std::vector<Eigen::Vector2d>& points) {
  const std::vector<Eigen::Vector2d> pts = thin(points, options_.resolution_m);
  const hal::Pose2 T_map_node = node_pose(node);
  for (const auto& smp : submaps_) {
    Submap& sm = *smp;
    if (!sm.finished || sm.nodes.empty()) continue;
    const hal::Pose2 T_map_anchor = node_pose(sm.anchor);
    const Eigen::Vector2d centre = apply(T_map_anchor, sm.centre());
    if ((centre - Eigen::Vector2d(T_map_node.x_m, T_map_node.y_m)).norm() > options_.loop_search_radius_m) continue;
    // Submaps just behind the robot are already tied in by the front end.
    if (node - sm.nodes.back() < options_.loop_min_node_gap) continue;
    ++stats_.loop_searches;
    const MatchResult m = match_scan_wide(*sm.fine, *sm.coarse, pts, between(T_map_anchor, T_map_node),
                                          options_.loop_window, options_.loop_candidates);
    if (!m.ok || m.score < options_.loop_min_score) continue;
    // A closure that would move the node farther than the drift can explain
    // is an alias (another stretch of a look-alike corridor), not a loop.
    const hal::Pose2 correction = between(between(T_map_anchor, T_map_node), m.pose);
    if (std::hypot(correction.x_m, correction.y_m) > options_.loop_max_correction_m ||
        std::abs(correction.yaw_rad) > options_.loop_max_correction_rad) {
      ++stats_.loop_rejected;
      continue;
    }
    // A match that fixes translation in one direction only (a corridor seen
    // again) can slide along it: such closures are left out.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m.information.topLeftCorner<2, 2>());
    if (eig.eigenvalues().minCoeff() < options_.loop_min_conditioning * eig.eigenvalues().maxCoeff()) {
      ++stats_.loop_rejected;
      continue;
    }
    graph_.add_edge({sm.anchor, node, m.pose, m.information, true});
    ++stats_.loop_closures;
    pending_loop_ = true;
  }
  if (options_.global_loop_closure && (node / std::max(1, options_.loop_every_keyframes)) %
                                              std::max(1, options_.global_every_keyframes) == 0)
    try_global_loop_closure(node, pts);
}

void GraphSlam::optimize() {
  const auto t0 = std::chrono::steady_clock::now();
  PoseGraphOptions o;
  o.max_iterations = 20;
  stats_.optimize_iterations += static_cast<std::size_t>(graph_.optimize(o).iterations);
  stats_.optimize_s += seconds_since(t0);
  ++stats_.optimizations;
  pending_loop_ = false;
  keyframes_since_optimize_ = 0;
}

void GraphSlam::finish() {
  if (graph_.size() > 1) optimize();
  refined_.clear();
  if (!options_.refine_scan_graph || scans_.size() < 2) return;
  std::vector<const hal::LaserScan*> scans;
  std::vector<hal::Pose2> poses;
  scans.reserve(scans_.size());
  poses.reserve(scans_.size());
  for (std::size_t k = 0; k < scans_.size(); ++k) {
    scans.push_back(&scans_[k].scan);
    poses.push_back(scan_pose(k));
  }
  refined_ = refine_scan_graph(scans, T_base_laser_, poses, options_.scan_graph, &stats_.scan_graph);
}

hal::Pose2 GraphSlam::scan_pose(std::size_t k) const {
  if (k < refined_.size()) return refined_[k];
  const ScanRecord& r = scans_[k];
  return compose(node_pose(r.keyframe), r.T_key_scan);
}

}  // namespace aimbot::stack
