#include "aimbot/stack/exploration/explorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aimbot/stack/exploration/frontiers.hpp"

namespace aimbot::stack::exploration {

const char* to_string(ExplorationStatus s) {
  switch (s) {
    case ExplorationStatus::kExploring: return "exploring";
    case ExplorationStatus::kComplete: return "complete";
    case ExplorationStatus::kUnreachable: return "unreachable";
    case ExplorationStatus::kTimeBudget: return "time_budget";
  }
  return "?";
}

Explorer::Explorer(const ExplorationOptions& options) : options_(options) {}

bool Explorer::blacklisted(const Eigen::Vector2d& p) const {
  const double r2 = options_.blacklist_radius_m * options_.blacklist_radius_m;
  return std::any_of(blacklist_.begin(), blacklist_.end(), [&](const FrontierNote& b) { return (b.at_m - p).squaredNorm() <= r2; });
}

void Explorer::blacklist_target(std::string reason, hal::Stamp now) {
  blacklist_.push_back({*target_, std::move(reason)});
  target_.reset();
  drive_ended_s_ = now;
}

void Explorer::finish(ExplorationStatus s, std::string reason, ExplorerStep& out) {
  status_ = s;
  stop_reason_ = std::move(reason);
  out.stop = true;
  target_.reset();
}

ExplorerStep Explorer::step(const ExplorerInput& in) {
  ExplorerStep out;
  if (status_ != ExplorationStatus::kExploring) return out;
  if (started_s_ < 0.0) started_s_ = in.now;
  if (in.now - started_s_ >= options_.time_budget_s) {
    finish(ExplorationStatus::kTimeBudget, "the time budget of " + std::to_string(static_cast<int>(options_.time_budget_s)) + " s is spent", out);
    return out;
  }
  if (target_) {
    if (in.drive == DriveOutcome::kFailed) {
      // Once may be the map moving under the goal (a wall found where the
      // robot was to stand): choose again. Twice at the same place is the
      // place.
      const double r2 = options_.blacklist_radius_m * options_.blacklist_radius_m;
      const bool again = std::any_of(failed_at_.begin(), failed_at_.end(), [&](const Eigen::Vector2d& p) { return (p - *target_).squaredNorm() <= r2; });
      failed_at_.push_back(*target_);
      if (again) {
        blacklist_target("navigation failed twice: " + in.drive_message, in.now);
      } else {
        target_.reset();
        drive_ended_s_ = in.now;
      }
    } else if (in.drive == DriveOutcome::kSucceeded) {
      reached_ = target_;
      target_.reset();
      drive_ended_s_ = in.now;
    } else if (in.now - target_since_s_ > options_.goal_timeout_s) {
      blacklist_target("not reached within " + std::to_string(static_cast<int>(options_.goal_timeout_s)) + " s", in.now);
    }
  }
  if (target_ && in.now - last_eval_s_ < options_.retarget_period_s) return out;
  if (!in.known || !in.inflated || in.known->empty()) return out;
  evaluate(in, out);
  return out;
}

void Explorer::evaluate(const ExplorerInput& in, ExplorerStep& out) {
  last_eval_s_ = in.now;
  const costmap::GridFrame& f = in.known->frame();
  const std::vector<Frontier> frontiers = find_frontiers(*in.known, options_.min_frontier_length_m, options_.min_unknown_width_m);
  frontiers_seen_ = static_cast<int>(frontiers.size());
  const auto centre = [&](std::uint32_t i) { return centre_of_index(f, i); };
  if (reached_ && in.map_stamp > drive_ended_s_) {
    const double r2 = options_.blacklist_radius_m * options_.blacklist_radius_m;
    for (const Frontier& fr : frontiers)
      if (std::any_of(fr.cells.begin(), fr.cells.end(), [&](std::uint32_t i) { return (centre(i) - *reached_).squaredNorm() <= r2; })) {
        blacklist_.push_back({*reached_, "reached, but the sensors did not clear it"});
        break;
      }
    reached_.reset();
  }
  const std::vector<float> dist = path_distances(*in.inflated, in.robot_m, false);
  const int k = static_cast<int>(std::ceil(options_.approach_m / f.resolution_m));
  std::vector<Candidate> candidates;
  std::vector<FrontierNote> left;
  bool only_visited_left = true;
  for (const Frontier& fr : frontiers) {
    float best_d = std::numeric_limits<float>::infinity();
    std::size_t best_goal = 0, best_cell = 0;
    std::size_t remaining = 0;
    bool tracked = false;
    for (std::uint32_t i : fr.cells) {
      const Eigen::Vector2d p = centre(i);
      if (target_ && (p - *target_).norm() <= options_.track_radius_m) tracked = true;
      if (blacklisted(p)) continue;
      ++remaining;
      const Eigen::Vector2i cr = cell_of_index(f, i);
    const int col = cr.x(), row = cr.y();
      for (int dr = -k; dr <= k; ++dr)
        for (int dc = -k; dc <= k; ++dc) {
          if (dr * dr + dc * dc > k * k || !f.contains(col + dc, row + dr)) continue;
          const std::size_t j = f.index(col + dc, row + dr);
          if (dist[j] < best_d) {
            best_d = dist[j];
            best_goal = j;
            best_cell = i;
          }
        }
    }
    if (static_cast<double>(remaining) * f.resolution_m < options_.min_frontier_length_m) {
      // Blacklisted: listed under the reason it was given.
      for (const FrontierNote& b : blacklist_)
        if ((b.at_m - fr.centroid_m).norm() <= options_.blacklist_radius_m + 0.5 * fr.length_m) {
          left.push_back({fr.centroid_m, b.reason});
          if (b.reason.rfind("reached", 0) != 0) only_visited_left = false;
          break;
        }
      continue;
    }
    if (!std::isfinite(best_d)) {
      left.push_back({fr.centroid_m, "no path to it on the robot's map"});
      only_visited_left = false;
      continue;
    }
    const Eigen::Vector2d g = centre(static_cast<std::uint32_t>(best_goal)), look = centre(static_cast<std::uint32_t>(best_cell)) - g;
    const double yaw = look.norm() > 1e-6 ? std::atan2(look.y(), look.x()) : std::atan2(fr.centroid_m.y() - g.y(), fr.centroid_m.x() - g.x());
    const double score = best_d - options_.gain_per_m * std::min(fr.length_m, options_.gain_cap_m);
    candidates.push_back({{g.x(), g.y(), yaw}, score, tracked});
  }
  if (candidates.empty()) {
    // What is left is judged on a map that includes what the robot saw
    // from where it stopped.
    if (in.map_stamp <= drive_ended_s_) return;
    left_ = left;
    if (frontiers.empty()) finish(ExplorationStatus::kComplete, "no frontier left", out);
    else if (only_visited_left)
      finish(ExplorationStatus::kComplete, "no frontier left but " + std::to_string(left.size()) + " visited that the sensors cannot clear", out);
    else finish(ExplorationStatus::kUnreachable, std::to_string(left.size()) + " frontiers left, none reachable", out);
    return;
  }
  const auto by_score = [](const Candidate& a, const Candidate& b) { return a.score < b.score; };
  const Candidate* choice = &*std::min_element(candidates.begin(), candidates.end(), by_score);
  // Hysteresis: the frontier being pursued keeps the robot unless another
  // is clearly better.
  for (const Candidate& c : candidates)
    if (c.tracked && c.score <= choice->score + options_.switch_margin_m) choice = &c;
  const Eigen::Vector2d g(choice->goal.x_m, choice->goal.y_m);
  // The goal stands where the map, as it grew, may have put a wall: then
  // re-aim at once rather than let the drive fail.
  bool target_standable = false;
  if (target_) {
    const Eigen::Vector2i t = f.cell_of(*target_);
    target_standable = f.contains(t.x(), t.y()) && std::isfinite(dist[f.index(t.x(), t.y())]);
  }
  if (target_ && target_standable && choice->tracked && (g - *target_).norm() < options_.reaim_m) return;
  target_ = g;
  target_since_s_ = in.now;
  issued_.push_back(g);
  out.go_to = choice->goal;
}

}  // namespace aimbot::stack::exploration
