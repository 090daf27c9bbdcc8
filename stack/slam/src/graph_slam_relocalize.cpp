// Lost and found: when GraphSlam calls itself lost and how it finds its
// place again (see GraphSlamOptions: lost_after_failed_matches, relocalize_*).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "aimbot/stack/graph_slam.hpp"
#include "graph_slam_submap.hpp"

namespace aimbot::stack {

void GraphSlam::become_lost() {
  lost_ = true;
  ++stats_.lost_events;
  relocalize_candidate_.reset();
  last_relocalize_s_ = -1e18;
  // The scans since the last one that fitted carry poses it cannot stand
  // behind (the odometry's, across a jump it did not see): withdrawn, with
  // this one. None of them is a keyframe (a failed match makes none).
  stats_.lost_scans += scans_.size() - std::min(scans_.size(), scans_before_doubt_) + 1;
  if (scans_before_doubt_ < scans_.size()) scans_.resize(scans_before_doubt_);
}

double GraphSlam::contradiction(int submap, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& T_map_scan,
                                bool through_walls_only) const {
  const Submap& sm = *submaps_[static_cast<std::size_t>(submap)];
  if (!sm.grid || !sm.fine || points.empty()) return 0.0;
  const hal::Pose2 T = between(node_pose(sm.anchor), T_map_scan);
  constexpr float kFreeLogOdds = -0.619f;  // p < 0.35, as to_occupancy_grid's free
  constexpr float kWallLogOdds = 1.39f;     // p > 0.8: a surface seen again and again
  constexpr int kNearEnd = 3;               // cells before the point: a wall it ends at
  // Beams start at the laser, not the base: from the base a robot in a
  // doorway would see past the jamb through it.
  const Eigen::Vector2i c0 = sm.grid->cell_of(graph_slam_detail::apply(T, Eigen::Vector2d(T_base_laser_.x_m, T_base_laser_.y_m)));
  // The beam passed through a wall the map is sure of (the scan's far side
  // lands behind the room's walls, where nothing was seen, so only its
  // path shows the misfit).
  auto through_wall = [&](const Eigen::Vector2i& c) {
    const Eigen::Vector2i d = c - c0;
    const int n = std::max(std::abs(d.x()), std::abs(d.y()));
    for (int i = 1; i < n - kNearEnd; ++i) {
      const double f = static_cast<double>(i) / n;
      const int x = c0.x() + static_cast<int>(std::lround(f * d.x())), y = c0.y() + static_cast<int>(std::lround(f * d.y()));
      if (sm.grid->log_odds(x, y) > kWallLogOdds) return true;
    }
    return false;
  };
  std::size_t against = 0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = sm.grid->cell_of(graph_slam_detail::apply(T, p));
    // Seen free, and no surface within the field's reach (a point just off
    // a wall is a small misalignment, not a contradiction).
    const bool on_open_floor =
        sm.grid->observed(c.x(), c.y()) && sm.grid->log_odds(c.x(), c.y()) < kFreeLogOdds && sm.fine->at(c.x(), c.y()) <= 0.0f;
    if ((!through_walls_only && on_open_floor) || through_wall(c))
      ++against;
  }
  return static_cast<double>(against) / static_cast<double>(points.size());
}

std::optional<GraphSlam::Relocalization> GraphSlam::search_everywhere(const std::vector<Eigen::Vector2d>& points,
                                                                      const hal::Pose2& predicted) {
  std::optional<Relocalization> best;
  for (std::size_t i = 0; i < submaps_.size(); ++i) {
    Submap& sm = *submaps_[i];
    if (sm.nodes.empty()) continue;
    if (!sm.finished) sm.update_fields(options_.likelihood_sigma_m);
    const hal::Pose2 T_map_anchor = node_pose(sm.anchor);
    // Around where the submap's scans were taken, every heading: dead
    // reckoning after a jump says nothing about where the robot is.
    const Eigen::Vector2d centre = sm.centre();
    const hal::Pose2 guess{centre.x(), centre.y(), between(T_map_anchor, predicted).yaw_rad};
    ++stats_.relocalize_searches;
    const MatchResult m = match_scan_wide(*sm.fine, *sm.coarse, points, guess, options_.relocalize_window,
                                          options_.loop_candidates);
    if (!m.ok || m.score < options_.relocalize_min_score || (best && m.score <= best->match.score)) continue;
    best = Relocalization{static_cast<int>(i), m, compose(T_map_anchor, m.pose), predicted};
  }
  return best;
}

std::optional<GraphSlam::Relocalization> GraphSlam::try_relocalize(const std::vector<Eigen::Vector2d>& points,
                                                                   const hal::Pose2& predicted, hal::Stamp stamp) {
  if (!options_.relocalize || stamp - last_relocalize_s_ < options_.relocalize_period_s) return std::nullopt;
  last_relocalize_s_ = stamp;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<Relocalization> found = search_everywhere(points, predicted);
  stats_.relocalize_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // One view may fit a look-alike place. Taken as the place: matches from
  // `relocalize_confirmations` further views, each where odometry says the
  // robot went since the last (it turns while lost), spanning
  // relocalize_view_change_* in all; any view that fits nowhere or
  // elsewhere starts again.
  const auto start_over = [&] {
    relocalize_candidate_ = found;  // none, or this view as the first
    relocalize_first_predicted_ = predicted;
    relocalize_agreements_ = 0;
    return std::nullopt;
  };
  if (!found || !relocalize_candidate_) return start_over();
  const hal::Pose2 expected = compose(relocalize_candidate_->T_map_scan, between(relocalize_candidate_->predicted, predicted));
  const hal::Pose2 d = between(expected, found->T_map_scan);
  if (std::hypot(d.x_m, d.y_m) > options_.relocalize_agreement_m || std::abs(d.yaw_rad) > options_.relocalize_agreement_rad)
    return start_over();
  relocalize_candidate_ = found;
  ++relocalize_agreements_;
  const hal::Pose2 span = between(relocalize_first_predicted_, predicted);
  if (relocalize_agreements_ < options_.relocalize_confirmations ||
      (std::hypot(span.x_m, span.y_m) < options_.relocalize_view_change_m &&
       std::abs(span.yaw_rad) < options_.relocalize_view_change_rad))
    return std::nullopt;
  relocalize_candidate_.reset();
  lost_ = false;
  failed_matches_ = 0;
  ++stats_.relocalizations;
  // The active submaps hold the place the robot left: new ones start here.
  for (int idx : active_) finish_submap(idx);
  active_.clear();
  return found;
}

}  // namespace aimbot::stack
