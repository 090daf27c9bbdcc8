#include "aimbot/sim/simulator.hpp"

#include <cmath>
#include <utility>

#include "aimbot/hal/error.hpp"

namespace aimbot::sim {
namespace {

std::vector<ObstacleShape> shapes_of(const std::vector<MovingObstacle>& obstacles) {
  std::vector<ObstacleShape> out;
  for (const auto& o : obstacles) out.push_back(o.shape);
  return out;
}

std::int64_t period_steps(double physics_hz, double sensor_hz) {
  if (sensor_hz <= 0.0) return 0;
  return std::max<std::int64_t>(1, std::llround(physics_hz / sensor_hz));
}

std::vector<MovingObstacle> with_fault_obstacles(std::vector<MovingObstacle> obstacles, const FaultSchedule& faults) {
  for (MovingObstacle& o : faults.obstacles()) obstacles.push_back(std::move(o));
  return obstacles;
}

// Where an obstacle waits while it is not in the world: far beyond any
// sensor's range, apart from the others.
Eigen::Vector2d parked(std::size_t i) { return Eigen::Vector2d(1e5 + 10.0 * static_cast<double>(i), 1e5); }

double approach(double value, double target, double max_delta) {
  return value + std::clamp(target - value, -max_delta, max_delta);
}

}  // namespace

struct Simulator::Views {
  struct ClockView : hal::Clock {
    const Simulator* s;
    hal::Stamp now() const override { return s->time(); }
  } clock;
  struct DriveView : hal::DriveBase {
    Simulator* s;
    void command(const hal::Twist2& t) override {
      const auto& d = s->robot_.limits;
      s->command_.linear_mps = std::clamp(std::isfinite(t.linear_mps) ? t.linear_mps : 0.0, -d.max_linear_mps, d.max_linear_mps);
      s->command_.angular_radps = std::clamp(std::isfinite(t.angular_radps) ? t.angular_radps : 0.0, -d.max_angular_radps, d.max_angular_radps);
    }
    hal::WheelTicks ticks() const override {
      const double counts_per_rad = s->robot_.encoder_counts_per_rev / (2.0 * M_PI);
      return hal::WheelTicks{s->time(), static_cast<std::int64_t>(std::floor(s->left_wheel_rad_ * counts_per_rad)),
                             static_cast<std::int64_t>(std::floor(s->right_wheel_rad_ * counts_per_rad))};
    }
  } drive;
  struct LaserView : hal::LaserScanner {
    Simulator* s;
    std::optional<hal::LaserScan> take_scan() override { return std::exchange(s->scan_, std::nullopt); }
  } laser;
  struct CameraView : hal::RgbdCamera {
    Simulator* s;
    hal::CameraIntrinsics intrinsics() const override { return s->rgbd_.intrinsics(); }
    void request_capture() override { s->capture_requested_ = true; }
    std::optional<hal::RgbdFrame> take_frame() override { return std::exchange(s->frame_, std::nullopt); }
  } camera;
  struct ImuView : hal::Imu {
    Simulator* s;
    std::optional<hal::ImuSample> take_sample() override { return std::exchange(s->imu_sample_, std::nullopt); }
  } imu;
  struct PanTiltView : hal::PanTilt {
    Simulator* s;
    void command(double pan, double tilt) override {
      const auto& r = s->robot_;
      if (std::isfinite(pan)) s->pan_target_ = std::clamp(pan, r.pan_min_rad, r.pan_max_rad);
      if (std::isfinite(tilt)) s->tilt_target_ = std::clamp(tilt, r.tilt_min_rad, r.tilt_max_rad);
    }
    hal::PanTiltState state() const override {
      const bool moving = std::abs(s->pan_rad_ - s->pan_target_) > 1e-9 || std::abs(s->tilt_rad_ - s->tilt_target_) > 1e-9;
      return hal::PanTiltState{s->time(), s->pan_rad_, s->tilt_rad_, moving};
    }
  } pan_tilt;
};

Simulator::Simulator(const World& world, const hal::RobotDescription& robot, const SimConfig& config,
                     const hal::Pose2& start, const std::vector<MovingObstacle>& obstacles)
    : world_(world), robot_(robot), config_(config), obstacles_(with_fault_obstacles(obstacles, config.faults)),
      scene_(world_, shapes_of(obstacles_)),
      base_(world_, robot_, config.drive, start, obstacles_, robot.T_footprint_laser().translation().z()), lidar_(config.lidar), rgbd_(config.camera),
      rng_physics_(config.seed, 1), rng_lidar_(config.seed, 2), rng_camera_(config.seed, 3), rng_imu_(config.seed, 4),
      imu_model_(config.imu, rng_imu_), dt_s_(1.0 / config.physics_rate_hz),
      lidar_period_steps_(config.lidar.enabled ? period_steps(config.physics_rate_hz, config.lidar.rate_hz) : 0),
      imu_period_steps_(config.imu.enabled ? period_steps(config.physics_rate_hz, config.imu.rate_hz) : 0),
      camera_period_steps_(config.camera.enabled ? period_steps(config.physics_rate_hz, config.camera_rate_hz) : 0),
      views_(std::make_unique<Views>()) {
  AIMBOT_CHECK(config.physics_rate_hz > 0.0, "physics rate must be validated by the loader");
  views_->clock.s = this;
  views_->drive.s = this;
  views_->laser.s = this;
  views_->camera.s = this;
  views_->imu.s = this;
  views_->pan_tilt.s = this;
  walk_s_.assign(obstacles_.size(), 0.0);
  walk_direction_.assign(obstacles_.size(), 1.0);
  waited_s_.assign(obstacles_.size(), 0.0);
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    obstacle_at_m_.push_back(obstacles_[i].appear_s > 0.0 || std::isfinite(obstacles_[i].leave_s) ? parked(i) : obstacle_position(obstacles_[i], 0.0));
  update_obstacles_in_scene();
  fire_sensors();  // readings at t = 0
}

Simulator::~Simulator() = default;

hal::Clock& Simulator::clock() { return views_->clock; }
hal::DriveBase& Simulator::drive_base() { return views_->drive; }
hal::LaserScanner& Simulator::laser() { return views_->laser; }
hal::RgbdCamera& Simulator::camera() { return views_->camera; }
hal::Imu& Simulator::imu() { return views_->imu; }
hal::PanTilt& Simulator::pan_tilt() { return views_->pan_tilt; }
hal::RobotInterfaces Simulator::interfaces() {
  return hal::RobotInterfaces{&clock(), &drive_base(), &laser(), config_.camera.enabled ? &camera() : nullptr,
                              config_.imu.enabled ? &imu() : nullptr, &pan_tilt()};
}

Eigen::Isometry3d Simulator::true_T_world_base() const {
  const hal::Pose2 p = base_.pose();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d Simulator::true_T_world_camera() const {
  Eigen::Isometry3d T_footprint_base = Eigen::Isometry3d::Identity();
  T_footprint_base.translation().z() = robot_.base_link_height_m;
  return true_T_world_base() * T_footprint_base * robot_.T_base_camera(pan_rad_, tilt_rad_);
}

void Simulator::update_obstacles_in_scene() {
  if (obstacles_.empty()) return;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Eigen::Vector2d& p = obstacle_at_m_[i];
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    scene_.raycaster().set_obstacle_pose(static_cast<int>(i), T);
  }
  scene_.raycaster().commit();
}

void Simulator::step() {
  // A requested frame shows the state the request was made in (the caller
  // waited for the base and the PTU to settle); it is stamped now.
  if (capture_requested_ && config_.camera.enabled) {
    if (config_.faults.camera_dropped(time())) {
      capture_requested_ = false;  // the frame is lost: the caller must ask again
    } else {
      update_obstacles_in_scene();
      render_frame();
    }
  }
  const auto& d = robot_.limits;
  // Motors: acceleration-limited approach to the commanded twist.
  v_actual_ = approach(v_actual_, command_.linear_mps, d.max_linear_accel_mps2 * dt_s_);
  w_actual_ = approach(w_actual_, command_.angular_radps, d.max_angular_accel_radps2 * dt_s_);
  const double r = robot_.wheel_radius_m;
  const double left_radps = (v_actual_ - 0.5 * robot_.track_m * w_actual_) / r;
  const double right_radps = (v_actual_ + 0.5 * robot_.track_m * w_actual_) / r;
  left_wheel_rad_ += left_radps * dt_s_;
  right_wheel_rad_ += right_radps * dt_s_;

  const hal::Pose2 before = base_.pose();
  ++step_index_;
  walk_obstacles();
  // Slipping wheels turn (the encoders count it) but carry the base less far.
  const double grip = 1.0 - config_.faults.slip(time());
  base_.step(dt_s_, time(), grip * left_radps, grip * right_radps, rng_physics_, obstacle_at_m_);
  const hal::Pose2 after = base_.pose();
  distance_m_ += std::hypot(after.x_m - before.x_m, after.y_m - before.y_m);
  apply_kidnaps(time() - dt_s_, time());

  const double ptu_step = robot_.ptu_speed_radps * dt_s_;
  pan_rad_ = approach(pan_rad_, pan_target_, ptu_step);
  tilt_rad_ = approach(tilt_rad_, tilt_target_, ptu_step);
  fire_sensors();
}

void Simulator::apply_kidnaps(double t0_s, double t1_s) {
  for (const Fault* f : config_.faults.kidnaps_between(t0_s, t1_s)) {
    base_.teleport(hal::Pose2{f->to.x(), f->to.y(), f->to.z()});
    v_actual_ = w_actual_ = 0.0;  // carried: it lands standing still
  }
}

void Simulator::walk_obstacles() {
  const hal::Pose2 robot = base_.pose();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const MovingObstacle& o = obstacles_[i];
    if (time() < o.appear_s || time() >= o.leave_s) {
      obstacle_at_m_[i] = parked(i);
      continue;
    }
    if (obstacle_at_m_[i] == parked(i)) {
      // Someone stepping into a doorway waits until there is room: an
      // obstacle never appears on top of the robot.
      const Eigen::Vector2d spot = obstacle_position(o, walk_s_[i]);
      if ((spot - Eigen::Vector2d(robot.x_m, robot.y_m)).norm() < o.shape.radius_m + robot_.body_radius_m + 0.1) continue;
    }
    if (o.yields) {
      // Wait while the next half second of walking would come too close;
      // after a while, turn back.
      const Eigen::Vector2d ahead = obstacle_position(o, walk_s_[i] + 0.5 * walk_direction_[i]);
      const double gap = (ahead - Eigen::Vector2d(robot.x_m, robot.y_m)).norm() - o.shape.radius_m - robot_.body_radius_m;
      const double now_gap = (obstacle_at_m_[i] - Eigen::Vector2d(robot.x_m, robot.y_m)).norm() - o.shape.radius_m - robot_.body_radius_m;
      if (gap < o.yield_gap_m && gap < now_gap) {
        if ((waited_s_[i] += dt_s_) >= o.yield_patience_s) {
          walk_direction_[i] = -walk_direction_[i];
          waited_s_[i] = 0.0;
        }
        continue;
      }
      waited_s_[i] = 0.0;
    }
    walk_s_[i] += walk_direction_[i] * dt_s_;
    obstacle_at_m_[i] = obstacle_position(o, walk_s_[i]);
  }
}

void Simulator::resume(const SimResume& state) {
  step_index_ = state.step_index;
  distance_m_ = state.distance_m;
  base_.restore_counts(state.collisions, state.overhang_collisions, state.contact_time_s);
  scans_taken_ = state.scans_taken;
  frames_taken_ = state.frames_taken;
  pan_rad_ = pan_target_ = state.pan_rad;
  tilt_rad_ = tilt_target_ = state.tilt_rad;
}

SimResume Simulator::resume_state() const {
  SimResume s;
  s.step_index = step_index_;
  s.distance_m = distance_m_;
  s.collisions = base_.collision_count();
  s.overhang_collisions = base_.overhang_collision_count();
  s.contact_time_s = base_.contact_time_s();
  s.scans_taken = scans_taken_;
  s.frames_taken = frames_taken_;
  s.pan_rad = pan_rad_;
  s.tilt_rad = tilt_rad_;
  return s;
}

void Simulator::run_until(double t_s) {
  while (time() + 0.5 * dt_s_ < t_s) step();
}

void Simulator::render_frame() {
  capture_requested_ = false;
  rgbd_.set_exposure_scale(static_cast<float>(config_.faults.exposure_gain(time())));
  T_world_camera_last_frame_ = true_T_world_camera();
  frame_ = rgbd_.render(scene_, T_world_camera_last_frame_, time(), rng_camera_, &last_gains_);
  frame_->T_base_camera = robot_.T_base_camera(pan_rad_, tilt_rad_);
  rendered_ = frame_;
  digest_.add(*frame_);
  ++frames_taken_;
}

void Simulator::fire_sensors() {
  const FaultSchedule& faults = config_.faults;
  const bool lidar_due = lidar_period_steps_ > 0 && step_index_ % lidar_period_steps_ == 0 && !faults.lidar_silent(time());
  const bool camera_due = config_.camera.enabled && camera_period_steps_ > 0 && step_index_ % camera_period_steps_ == 0 &&
                          !faults.camera_dropped(time());
  const bool imu_due = imu_period_steps_ > 0 && step_index_ % imu_period_steps_ == 0;
  if (lidar_due || camera_due) update_obstacles_in_scene();
  if (lidar_due) {
    const Eigen::Isometry3d T_world_laser = true_T_world_base() * robot_.T_footprint_laser();
    scan_ = lidar_.scan(scene_, T_world_laser, time(), rng_lidar_);
    digest_.add(*scan_);
    ++scans_taken_;
  }
  if (camera_due) render_frame();
  if (imu_due) {
    const Eigen::Vector3d vel = base_.body_velocity();
    ImuTruth truth;
    truth.angular_velocity_radps = Eigen::Vector3d(0, 0, vel.z());
    // Body-frame acceleration of a planar rigid body: dv/dt + w x v.
    const double ax = (vel.x() - last_body_velocity_.x()) / dt_s_ - vel.z() * vel.y();
    const double ay = (vel.y() - last_body_velocity_.y()) / dt_s_ + vel.z() * vel.x();
    truth.linear_acceleration_mps2 = step_index_ == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(ax, ay, 0.0);
    const hal::Pose2 p = base_.pose();
    truth.x_m = p.x_m;
    truth.y_m = p.y_m;
    truth.yaw_rad = p.yaw_rad;
    imu_sample_ = imu_model_.sample(truth, time(), rng_imu_);
    imu_sample_->angular_velocity_radps.z() += faults.extra_gyro_bias_radps(time());
    digest_.add(*imu_sample_);
  }
  digest_.add(views_->drive.ticks());
  last_body_velocity_ = base_.body_velocity();
}

}  // namespace aimbot::sim
