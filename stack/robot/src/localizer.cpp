#include "aimbot/stack/robot/localizer.hpp"

#include <limits>

#include <Eigen/Eigenvalues>

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/graph_slam.hpp"
#include "aimbot/stack/probability_grid.hpp"

namespace aimbot::stack::robot {

namespace {

// The map's surfaces as a matching field: every occupied cell with a free
// neighbour (the inside of a thick wall is no surface the LiDAR sees).
SubmapField surface_field(const hal::OccupancyGrid& map) {
  ProbabilityGrid grid(map.resolution_m);
  auto occupied = [&](int c, int r) { return c >= 0 && r >= 0 && c < map.width && r < map.height && map.at(c, r) >= 65; };
  auto free = [&](int c, int r) { return c >= 0 && r >= 0 && c < map.width && r < map.height && map.at(c, r) >= 0 && map.at(c, r) < 25; };
  for (int r = 0; r < map.height; ++r)
    for (int c = 0; c < map.width; ++c) {
      if (!occupied(c, r) || !(free(c - 1, r) || free(c + 1, r) || free(c, r - 1) || free(c, r + 1))) continue;
      const Eigen::Vector2d p(map.origin.x_m + (c + 0.5) * map.resolution_m, map.origin.y_m + (r + 0.5) * map.resolution_m);
      grid.insert(p, {p});
    }
  return SubmapField(grid, 0.05);
}

}  // namespace

const char* to_string(LocalizationMode m) {
  switch (m) {
    case LocalizationMode::kOdometry: return "odometry";
    case LocalizationMode::kSlam: return "slam";
    case LocalizationMode::kAmcl: return "amcl";
  }
  return "?";
}

Localizer::Localizer(const LocalizationOptions& o, const hal::Pose2& T_base_laser, const std::optional<hal::OccupancyGrid>& saved_map)
    : options_(o), T_base_laser_(T_base_laser) {
  if (o.mode == LocalizationMode::kSlam) pipeline_.emplace(T_base_laser, o.mapping);
  if (o.mode == LocalizationMode::kAmcl) {
    AIMBOT_CHECK(saved_map.has_value(), "AMCL needs a saved map");
    MappingPipelineOptions feed = o.mapping;
    feed.run_slam = false;
    pipeline_.emplace(T_base_laser, feed);
    amcl_.emplace(*saved_map, T_base_laser, o.amcl);
    if (o.map_refinement) map_field_.emplace(surface_field(*saved_map));
    if (o.global_start) {
      amcl_->initialize_global();
      localized_ = converged_ = false;
    } else {
      amcl_->initialize(o.initial_pose, Eigen::Vector3d(o.initial_sigma_xy_m * o.initial_sigma_xy_m, o.initial_sigma_xy_m * o.initial_sigma_xy_m,
                                                        o.initial_sigma_yaw_rad * o.initial_sigma_yaw_rad).asDiagonal());
      // The odom frame starts at the base: the map pose is the initial pose.
      T_map_odom_ = o.initial_pose;
    }
  }
}

void Localizer::add_odometry(const hal::Pose2& T_wheel_base, hal::Stamp stamp) {
  wheel_ = T_wheel_base;
  have_wheel_ = true;
  if (pipeline_) pipeline_->add_odometry(T_wheel_base, stamp);
}

void Localizer::add_imu(const hal::ImuSample& sample) {
  if (pipeline_) pipeline_->add_imu(sample);
}

void Localizer::add_scan(const hal::LaserScan& scan) {
  if (!pipeline_) return;
  pipeline_->add_scan(scan);
  // This scan's pose in the map against the wheel odometry at the scan.
  if (options_.mode == LocalizationMode::kSlam) {
    T_map_odom_ = compose(pipeline_->slam().current_pose(), inverse(wheel_));
    localized_ = converged_ = !pipeline_->slam().lost();
    return;
  }
  if (amcl_) {
    const hal::Pose2 feed = options_.amcl_feed == AmclFeed::kEkf ? pipeline_->fused_pose() : wheel_;
    const LocalizationEstimate e = amcl_->update(feed, scan);
    converged_ = e.converged;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(e.covariance.topLeftCorner<2, 2>());
    localized_ = e.converged || (std::sqrt(std::max(0.0, xy.eigenvalues().maxCoeff())) < options_.lost_xy_std_m &&
                                 std::sqrt(std::max(0.0, e.covariance(2, 2))) < options_.lost_yaw_std_rad);
    if (!map_field_ || !localized_) {
      T_map_odom_ = compose(e.T_map_base, inverse(wheel_));
      return;
    }
    // Tracking in the map, supervised by AMCL: each scan is matched from
    // where the robot thinks it is; a good match that moves that estimate a
    // little is the pose (AMCL's particle mean wanders by centimetres and
    // degrees, the match does not). AMCL takes over when the matches fail
    // for a while or when it disagrees with the estimate by more than its own
    // uncertainty could explain (the match stuck in a wrong place).
    ++refinements_tried_;
    scan_points_in_base(scan, T_base_laser_, 20.0, points_, no_returns_);
    MatchOptions mo;
    mo.window = {0.06, 0.03, 0.0};
    const MatchResult m = match_scan(*map_field_, points_, T_map_base(), mo);
    const auto within = [](const hal::Pose2& a, const hal::Pose2& b, double xy_m, double yaw_rad) {
      const hal::Pose2 d = between(a, b);
      return std::hypot(d.x_m, d.y_m) <= xy_m && std::abs(d.yaw_rad) <= yaw_rad;
    };
    if (m.ok && m.score >= options_.refinement_min_score &&
        within(T_map_base(), m.pose, options_.refinement_max_correction_m, options_.refinement_max_correction_rad)) {
      T_map_odom_ = compose(m.pose, inverse(wheel_));
      ++refined_;
      refinement_misses_ = 0;
    } else {
      ++refinement_misses_;
    }
    disagreements_ = within(e.T_map_base, T_map_base(), options_.refinement_reset_m, options_.refinement_reset_rad) ? 0 : disagreements_ + 1;
    if (refinement_misses_ > 10 || disagreements_ > 5) {
      T_map_odom_ = compose(e.T_map_base, inverse(wheel_));
      refinement_misses_ = disagreements_ = 0;
    }
  }
}

hal::Stamp Localizer::vouched_until_s() const {
  if (options_.mode != LocalizationMode::kSlam) return std::numeric_limits<double>::infinity();
  return pipeline_->slam().last_fit_s();
}

void Localizer::check_soon() {
  if (options_.mode == LocalizationMode::kSlam) pipeline_->slam().check_next_scan();
}

void Localizer::finish() {
  if (options_.mode == LocalizationMode::kSlam) pipeline_->finish();
}

std::optional<hal::OccupancyGrid> Localizer::slam_map() const {
  if (options_.mode != LocalizationMode::kSlam || pipeline_->slam().stats().keyframes == 0) return std::nullopt;
  return pipeline_->slam().keyframe_map();
}

}  // namespace aimbot::stack::robot
