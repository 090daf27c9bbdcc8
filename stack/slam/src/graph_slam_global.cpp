// GraphSlam's wide loop search after long loops (graph_slam.hpp,
// GraphSlamOptions::global_*).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "graph_slam_submap.hpp"

namespace aimbot::stack {

namespace {
// Branch-and-bound depth: the top level's 128 x 128 cells (6.4 m at 5 cm)
// cover a window of tens of metres in a few candidates per rotation.
constexpr int kPrecomputedLevels = 8;
}  // namespace

std::vector<double> GraphSlam::graph_distances(int node) const {
  // Dijkstra over the pose graph, each edge as long as the translation it
  // measures: how far drift can have accumulated between two nodes.
  const std::size_t n = graph_.size();
  std::vector<std::vector<std::pair<int, double>>> adjacent(n);
  for (const PoseGraphEdge& e : graph_.edges()) {
    const double length = std::hypot(e.measurement.x_m, e.measurement.y_m);
    adjacent[static_cast<std::size_t>(e.from)].emplace_back(e.to, length);
    adjacent[static_cast<std::size_t>(e.to)].emplace_back(e.from, length);
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(node)] = 0.0;
  open.emplace(0.0, node);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    for (const auto& [j, length] : adjacent[static_cast<std::size_t>(i)])
      if (d + length < dist[static_cast<std::size_t>(j)]) {
        dist[static_cast<std::size_t>(j)] = d + length;
        open.emplace(d + length, j);
      }
  }
  return dist;
}

const PrecomputedField& GraphSlam::precomputed(int index) {
  Submap& sm = *submaps_[static_cast<std::size_t>(index)];
  precomputed_lru_.erase(std::remove(precomputed_lru_.begin(), precomputed_lru_.end(), index), precomputed_lru_.end());
  precomputed_lru_.push_back(index);
  if (!sm.precomputed) {
    const auto t0 = std::chrono::steady_clock::now();
    sm.precomputed = std::make_unique<PrecomputedField>(*sm.fine, kPrecomputedLevels);
    stats_.field_build_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Bounded memory: the levels are dense, and a building has hundreds of submaps.
  while (static_cast<int>(precomputed_lru_.size()) > std::max(1, options_.global_cached_fields)) {
    submaps_[static_cast<std::size_t>(precomputed_lru_.front())]->precomputed.reset();
    precomputed_lru_.erase(precomputed_lru_.begin());
  }
  return *sm.precomputed;
}

void GraphSlam::try_global_loop_closure(int node, const std::vector<Eigen::Vector2d>& points) {
  const auto t0 = std::chrono::steady_clock::now();
  const hal::Pose2 T_map_node = node_pose(node);
  const std::vector<double> dist = graph_distances(node);
  std::optional<GlobalMatch> best;
  for (std::size_t k = 0; k < submaps_.size(); ++k) {
    Submap& sm = *submaps_[k];
    if (!sm.finished || sm.nodes.empty()) continue;  // finished: its fields are built
    double d = std::numeric_limits<double>::infinity();
    for (int i : sm.nodes) d = std::min(d, dist[static_cast<std::size_t>(i)]);
    const double r = std::min(options_.global_max_window_m, options_.global_drift_per_m * d);
    if (r <= options_.loop_window.linear_m) continue;  // the narrow search covers it
    const hal::Pose2 T_map_anchor = node_pose(sm.anchor);
    const Eigen::Vector2d centre = graph_slam_detail::apply(T_map_anchor, sm.centre());
    if ((centre - Eigen::Vector2d(T_map_node.x_m, T_map_node.y_m)).norm() > options_.loop_search_radius_m + r) continue;
    ++stats_.global_searches;
    const SearchWindow window{r, options_.loop_window.angular_rad, 0.0};
    // Only the best match counts: each search must beat the best so far,
    // which prunes far more than the minimum score.
    const double floor_score = best ? std::max(best->match.score, options_.global_min_score) : options_.global_min_score;
    const MatchResult m = match_scan_global(*sm.fine, precomputed(static_cast<int>(k)), points,
                                            between(T_map_anchor, T_map_node), window, floor_score);
    if (!m.ok || m.score < options_.global_min_score || (best && m.score <= best->match.score)) continue;
    best = GlobalMatch{node, sm.anchor, m, compose(T_map_anchor, m.pose)};
  }
  if (best) ++stats_.global_matches;
  // Corridors repeat: a wide match stands only when the next wide search's
  // best puts the robot where the first one did, moved by the motion since.
  if (best && pending_global_) {  // one wide search per node: the pending one is older
    const GlobalMatch& first = *pending_global_;
    const hal::Pose2 expected = compose(first.T_map_node, between(node_pose(first.node), T_map_node));
    const hal::Pose2 diff = between(expected, best->T_map_node);
    if (std::hypot(diff.x_m, diff.y_m) <= options_.global_agreement_m &&
        std::abs(diff.yaw_rad) <= options_.global_agreement_rad) {
      graph_.add_edge({first.anchor, first.node, first.match.pose, first.match.information, true});
      graph_.add_edge({best->anchor, best->node, best->match.pose, best->match.information, true});
      stats_.loop_closures += 2;
      ++stats_.global_closures;
      pending_loop_ = true;
      keyframes_since_optimize_ = options_.optimize_every_keyframes;  // optimize now: the correction is large
      best.reset();
    }
  }
  pending_global_ = best;
  stats_.global_search_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace aimbot::stack
