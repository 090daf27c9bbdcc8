#include "aimbot/stack/robot/robot_program.hpp"

#include <cmath>
#include <filesystem>

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::robot {
namespace {

// An all-unknown grid covering `centre` +- half_m (the global costmap's
// frame when the robot has no map: it plans through unknown space).
hal::OccupancyGrid unknown_grid(const hal::Pose2& centre, double half_m, double resolution_m) {
  hal::OccupancyGrid g;
  g.resolution_m = resolution_m;
  g.width = g.height = static_cast<int>(std::ceil(2.0 * half_m / resolution_m));
  g.origin.x_m = std::floor((centre.x_m - half_m) / resolution_m) * resolution_m;
  g.origin.y_m = std::floor((centre.y_m - half_m) / resolution_m) * resolution_m;
  g.cells.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), -1);
  return g;
}

// `g` grown by whole cells so that it holds every point within margin_m of
// its own extent and of `extra` (unknown where new).
hal::OccupancyGrid padded(const hal::OccupancyGrid& g, double margin_m, const std::vector<Eigen::Vector2d>& extra) {
  const double r = g.resolution_m;
  double x0 = g.origin.x_m, y0 = g.origin.y_m, x1 = x0 + g.width * r, y1 = y0 + g.height * r;
  for (const Eigen::Vector2d& p : extra) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const int pad_left = static_cast<int>(std::ceil((g.origin.x_m - (x0 - margin_m)) / r));
  const int pad_bottom = static_cast<int>(std::ceil((g.origin.y_m - (y0 - margin_m)) / r));
  const int width = pad_left + static_cast<int>(std::ceil((x1 + margin_m - g.origin.x_m) / r));
  const int height = pad_bottom + static_cast<int>(std::ceil((y1 + margin_m - g.origin.y_m) / r));
  hal::OccupancyGrid out;
  out.resolution_m = r;
  out.width = width;
  out.height = height;
  out.origin.x_m = g.origin.x_m - pad_left * r;
  out.origin.y_m = g.origin.y_m - pad_bottom * r;
  out.cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), -1);
  for (int row = 0; row < g.height; ++row)
    for (int col = 0; col < g.width; ++col) out.at(col + pad_left, row + pad_bottom) = g.at(col, row);
  return out;
}

}  // namespace

RobotProgram::RobotProgram(const hal::RobotInterfaces& io, const hal::RobotDescription& robot, const RobotConfig& config,
                           const std::optional<hal::OccupancyGrid>& saved_map)
    : io_(io), robot_(robot), config_(config), T_base_laser_(planar_pose(robot.T_footprint_laser())),
      wheel_odometry_({robot.wheel_radius_m, robot.track_m, robot.encoder_counts_per_rev}),
      localizer_(config.localization, T_base_laser_, saved_map), saved_map_(saved_map), global_(config.costmap),
      local_(config.costmap), navigator_([&] {
        navigation::NavigatorOptions n = config.navigation;
        // Without a saved map the robot plans through space it has not seen.
        if (config.localization.mode != LocalizationMode::kAmcl) n.planner.cost.allow_unknown = true;
        // Never plan beyond what the base can do.
        n.controller.max_linear_mps = std::min(n.controller.max_linear_mps, robot.limits.max_linear_mps);
        n.controller.max_angular_radps = std::min(n.controller.max_angular_radps, robot.limits.max_angular_radps);
        n.controller.max_linear_accel_mps2 = std::min(n.controller.max_linear_accel_mps2, robot.limits.max_linear_accel_mps2);
        n.controller.max_angular_accel_radps2 = std::min(n.controller.max_angular_accel_radps2, robot.limits.max_angular_accel_radps2);
        n.controller.control_period_s = config.control_period_s;
        n.inscribed_radius_m = config.costmap.inflation.inscribed_radius_m;
        return n;
      }()),
      teleop_([&] {
        navigation::TeleopOptions t = config.navigation.teleop;
        t.max_linear_mps = std::min(t.max_linear_mps, robot.limits.max_linear_mps);
        t.max_angular_radps = std::min(t.max_angular_radps, robot.limits.max_angular_radps);
        return t;
      }()) {
  if (!io_.clock) throw InputError("robot program: the backend has no clock");
  if (!io_.laser) throw InputError("robot program: the backend has no LiDAR");
  if (config_.drive && !io_.drive) throw InputError("robot program: driving needs a drive base (this backend has none)");
  if (config_.scans.mode != ScanSaving::kOff && !io_.camera) throw InputError("robot program: saving scans needs a camera");
  if (saved_map_) global_.set_static_map(*saved_map_);
  if (!config_.checkpoint_folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(config_.checkpoint_folder, ec);
    if (ec) throw InputError(config_.checkpoint_folder + ": cannot create the checkpoint folder: " + ec.message());
  }
}

RobotProgram::~RobotProgram() = default;

Eigen::Isometry3d RobotProgram::T_3d(const hal::Pose2& p) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

void RobotProgram::tick() {
  const hal::Stamp now = io_.clock->now();
  if (!started_) {
    started_ = true;
    // A new log, unless resume_mission() goes on with the last one.
    if (!config_.checkpoint_folder.empty() && !log_)
      log_ = std::make_unique<LocalizerLogWriter>(localizer_log_path(config_.checkpoint_folder));
    next_control_s_ = now;
    if (!global_.has_map() && config_.localization.mode == LocalizationMode::kOdometry)
      global_.set_static_map(unknown_grid(T_map_base(), 30.0, config_.costmap.resolution_m));
  }
  read_sensors();
  if (config_.localization.mode == LocalizationMode::kSlam && now - last_map_refresh_s_ >= config_.localization.map_refresh_period_s)
    refresh_slam_map();
  if (config_.drive && now + 1e-9 >= next_control_s_) {
    next_control_s_ += config_.control_period_s;
    if (next_control_s_ < now) next_control_s_ = now + config_.control_period_s;  // a backend that jumped ahead
    control();
  }
}

void RobotProgram::read_sensors() {
  const hal::Stamp now = io_.clock->now();
  if (io_.drive) {
    const hal::Pose2 before = wheel_pose_;
    const hal::WheelTicks ticks = io_.drive->ticks();
    wheel_pose_ = wheel_odometry_.update(ticks);
    ticks_stamp_ = ticks.stamp;
    if (std::hypot(wheel_pose_.x_m - before.x_m, wheel_pose_.y_m - before.y_m) > 1e-6 ||
        std::abs(wheel_pose_.yaw_rad - before.yaw_rad) > 1e-6)
      last_moved_s_ = now;
  } else if (io_.odometry) {
    if (const auto p = io_.odometry->pose()) wheel_pose_ = *p;
    ticks_stamp_ = now;
  }
  const std::optional<hal::ImuSample> imu = io_.imu ? io_.imu->take_sample() : std::nullopt;
  const std::optional<hal::LaserScan> scan = io_.laser->take_scan();
  // The EKF predicts with the odometry increment since its last prediction
  // and fuses the gyro integrated over the same interval: odometry enters at
  // the sensors' times, not at every tick.
  // At the reading's own time: a real device's scan arrived up to a tick
  // before now (the simulator's arrive at now), and the scan matcher's
  // increment runs between scan stamps.
  if ((imu || scan) && (io_.drive || io_.odometry)) {
    const hal::Stamp at = scan ? scan->stamp : imu->stamp;
    const hal::Pose2 odom = odometry_extrapolator_.at(wheel_pose_, ticks_stamp_, at);
    localizer_.add_odometry(odom, at);
    if (log_) log_->odometry(odom, at);
  }
  if (imu) {
    localizer_.add_imu(*imu);
    if (log_) log_->imu(*imu);
  }
  if (scan) {
    last_scan_s_ = scan->stamp;
    last_scan_ = scan;
    localizer_.add_scan(*scan);
    if (log_) log_->scan(*scan);
    commit_held_shots();
    // The costmaps serve the robot's own driving only.
    if (config_.drive) {
      const hal::Pose2 T_odom_base = localizer_.T_odom_base();
      local_.recenter(Eigen::Vector2d(T_odom_base.x_m, T_odom_base.y_m));
      local_.add_scan(*scan, compose(T_odom_base, T_base_laser_));
      if (localizer_.localized() && global_.has_map()) global_.add_scan(*scan, compose(localizer_.T_map_base(), T_base_laser_));
    }
  }
  if (io_.camera)
    if (const auto frame = io_.camera->take_frame()) {
      Eigen::Isometry3d T_footprint_base = Eigen::Isometry3d::Identity();
      T_footprint_base.translation().z() = robot_.base_link_height_m;
      const Eigen::Isometry3d T_base_optical = T_footprint_base * frame->T_base_camera;
      if (config_.drive) {
        local_.add_depth(*frame, T_3d(localizer_.T_odom_base()) * T_base_optical, frame->stamp);
        if (localizer_.localized() && global_.has_map())
          global_.add_depth(*frame, T_3d(localizer_.T_map_base()) * T_base_optical, frame->stamp);
      }
      const bool wanted = config_.scans.mode == ScanSaving::kEveryFrame ||
                          (config_.scans.mode == ScanSaving::kRequested && capture_requested_ && frame->stamp >= capture_requested_at_s_);
      if (wanted) {
        if (held_shots_.empty() && localizer_.vouched_until_s() >= frame->stamp) {
          save_scan(*frame, T_map_camera(*frame));
          capture_requested_ = false;
        } else if (config_.scans.mode == ScanSaving::kEveryFrame || held_shots_.empty()) {
          held_shots_.push_back({*frame, T_map_camera(*frame)});
          localizer_.check_soon();
        }
      }
    }
}

void RobotProgram::refresh_slam_map() {
  last_map_refresh_s_ = io_.clock->now();
  const std::optional<hal::OccupancyGrid> map = localizer_.slam_map();
  if (!map) return;
  std::vector<Eigen::Vector2d> extra = {Eigen::Vector2d(T_map_base().x_m, T_map_base().y_m)};
  if (navigator_.status() == navigation::NavStatus::kActive)
    extra.emplace_back(navigator_.goal().T_map_goal.x_m, navigator_.goal().T_map_goal.y_m);
  global_.set_static_map(padded(*map, config_.map_padding_m, extra));
  last_global_update_s_ = -1e9;  // inflate before the next plan
}

void RobotProgram::control() {
  const hal::Stamp now = io_.clock->now();
  if (now - last_global_update_s_ >= config_.global_costmap_period_s && global_.has_map()) {
    global_.update();
    last_global_update_s_ = now;
  }
  local_.update();
  if (survey_turns_left_ > 0 && navigator_.status() != navigation::NavStatus::kActive) {
    const hal::Pose2 here = T_map_base();
    --survey_turns_left_;
    survey_started_ = true;
    navigate_to({{here.x_m, here.y_m, here.yaw_rad + 2.0 * M_PI / 3.0}, true});
  }
  if (mission_) mission_->step(*this);
  // Lost: no shot (it would carry a pose the robot does not know); the tour
  // goes on when the localizer finds its place again.
  if (tour_ && !tour_->done() && localizer_.localized()) tour_->step(*this);
  maybe_checkpoint();
  navigation::NavInput in;
  in.now = now;
  in.T_map_base = localizer_.T_map_base();
  in.T_odom_base = localizer_.T_odom_base();
  in.current = command_;
  in.localized = localizer_.localized();
  in.sensors_fresh = now - last_scan_s_ <= config_.sensor_timeout_s;
  in.global_inflated = global_.has_map() ? &global_.inflated() : nullptr;
  in.local_inflated = &local_.inflated();
  in.global_static = global_.has_map() ? &global_.static_layer() : nullptr;
  command_ = navigator_.step(in);
  if (localizer_.mode() == LocalizationMode::kSlam && !localizer_.localized() && navigator_.status() != navigation::NavStatus::kActive)
    command_ = {0.0, config_.lost_turn_rate_radps};
  // The remote operator's command, when one holds, wins over the idle turn.
  if (teleop_.active(now)) command_ = teleop_.step(now, localizer_.T_odom_base(), local_.inflated()).command;
  if (navigator_.wants_costmaps_cleared()) {
    local_.clear_obstacles();
    global_.clear_obstacles();
    navigator_.costmaps_cleared();
  }
  io_.drive->command(command_);
  if (io_.pan_tilt && !(tour_ && tour_->aiming())) point_camera(look_ahead_pan(), config_.navigation_tilt_rad);
}

double RobotProgram::look_ahead_pan() const {
  // The camera looks where the base will be in a moment (a table top on the
  // next leg is seen before the turn into it), in steps so the PTU does not
  // chase every wiggle of the path.
  const navigation::Path& path = navigator_.path();
  if (navigator_.status() != navigation::NavStatus::kActive || path.size() < 2) return 0.0;
  const hal::Pose2 p = T_map_base();
  const navigation::PathPoint near = navigation::nearest_on_path(path, Eigen::Vector2d(p.x_m, p.y_m));
  const Eigen::Vector2d d = navigation::point_along(path, near, config_.look_ahead_m) - Eigen::Vector2d(p.x_m, p.y_m);
  if (d.norm() < 0.3) return pan_target_rad_;
  const double pan = std::remainder(std::atan2(d.y(), d.x()) - p.yaw_rad, 2.0 * M_PI);
  const double step = 10.0 * M_PI / 180.0;
  return std::clamp(std::round(pan / step) * step, -config_.look_ahead_max_pan_rad, config_.look_ahead_max_pan_rad);
}

void RobotProgram::navigate_to(const navigation::NavGoal& goal) {
  // A goal outside the growing SLAM map gets room to plan through.
  navigator_.start(goal, io_.clock->now());
  if (config_.localization.mode == LocalizationMode::kSlam) refresh_slam_map();
}

void RobotProgram::start_mission(const MissionOptions& options) { mission_ = std::make_unique<Mission>(options); }

void RobotProgram::cancel_navigation() { navigator_.cancel(io_.clock->now()); }

void RobotProgram::teleop(const hal::Twist2& twist) { teleop_.command(twist, io_.clock->now()); }

void RobotProgram::start_scan_tour(std::vector<ScanStop> stops, double settle_s) { tour_.emplace(std::move(stops), settle_s); }

planning::ScanPlan RobotProgram::plan_scan_tour(planning::ScanPlanConfig config, double settle_s) {
  const std::optional<hal::OccupancyGrid> map = current_map();
  if (!map) {
    planning::ScanPlan none;
    none.status = planning::PlanStatus::kEmptyMap;
    none.message = "the robot has no map yet";
    return none;
  }
  config.start_m = Eigen::Vector2d(T_map_base().x_m, T_map_base().y_m);
  planning::ScanPlan plan = planning::plan_scan(*map, config);
  if (plan.status == planning::PlanStatus::kOk) start_scan_tour(stops_from_plan(plan), settle_s);
  return plan;
}

void RobotProgram::capture_scan() {
  if (!io_.camera) return;
  capture_requested_ = true;
  capture_requested_at_s_ = io_.clock->now();
  io_.camera->request_capture();
}

std::optional<Eigen::Vector2d> RobotProgram::standable_near(const Eigen::Vector2d& p_m, double max_m) const {
  if (!global_.has_map()) return p_m;
  return costmap::nearest_standable(global_.inflated(), p_m, max_m, 128);
}

std::string RobotProgram::navigation_message() const {
  return std::string(navigation::to_string(navigator_.failure())) + (navigator_.message().empty() ? "" : ": " + navigator_.message());
}

void RobotProgram::point_camera(double pan_rad, double tilt_rad) {
  if (!io_.pan_tilt) return;
  if (ptu_commanded_ && pan_rad == pan_target_rad_ && tilt_rad == tilt_target_rad_) return;
  ptu_commanded_ = true;
  pan_target_rad_ = pan_rad;
  tilt_target_rad_ = tilt_rad;
  io_.pan_tilt->command(pan_rad, tilt_rad);
}

bool RobotProgram::camera_still() const {
  const bool ptu_still = !io_.pan_tilt || !io_.pan_tilt->state().moving;
  // The wheels have not turned for a moment (the base decelerates after its
  // last non-zero command).
  const bool base_still = io_.clock->now() - last_moved_s_ > 0.1;
  return ptu_still && base_still && std::abs(command_.linear_mps) < 1e-9 && std::abs(command_.angular_radps) < 1e-9;
}

std::optional<hal::OccupancyGrid> RobotProgram::current_map() const {
  if (config_.localization.mode == LocalizationMode::kSlam) return localizer_.slam_map();
  return saved_map_;
}

void RobotProgram::finish() {
  if (config_.drive && io_.drive) io_.drive->command(hal::Twist2{});
  commit_held_shots(true);
  localizer_.finish();
  write_final_scan_poses();
}

}  // namespace aimbot::stack::robot
