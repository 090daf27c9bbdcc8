// The simulator: one explicit state advanced in fixed physics steps, with
// every sensor firing on whole multiples of the step (so timing never
// drifts), and HAL views the stack talks to. One seed per run: the same seed
// gives bit-identical readings.
//
// Ground truth (true_pose, camera pose, colour gains) is for evaluation code
// only; the stack receives nothing but the HAL views.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "aimbot/hal/backend.hpp"
#include "aimbot/hal/interfaces.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/sim/faults.hpp"
#include "aimbot/sim/physics.hpp"
#include "aimbot/sim/reading_digest.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/sim/world.hpp"

namespace aimbot::sim {

struct SimConfig {
  std::uint64_t seed = 1;
  double physics_rate_hz = 500.0;
  double camera_rate_hz = 0.0;  // 0: frames only on RgbdCamera::request_capture()
  LidarConfig lidar;
  CameraConfig camera;
  ImuConfig imu;
  DriveConfig drive;
  FaultSchedule faults;  // injected faults (none by default)
};

// Where a simulated run stood, for one that continues it (a mission resumed
// after its program was killed: the world goes on at the same time, with
// the robot where it was and the judge's counts kept).
struct SimResume {
  std::int64_t step_index = 0;
  double distance_m = 0.0;
  int collisions = 0, overhang_collisions = 0;
  double contact_time_s = 0.0;
  std::size_t scans_taken = 0, frames_taken = 0;
  double pan_rad = 0.0, tilt_rad = 0.0;
};

// The sim backend: advance() is one physics step.
class Simulator : public hal::Backend {
 public:
  Simulator(const World& world, const hal::RobotDescription& robot, const SimConfig& config, const hal::Pose2& start,
            const std::vector<MovingObstacle>& obstacles = {});
  // Fault-injected obstacles (people, shut doors) follow `obstacles`.
  ~Simulator() override;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // One physics step of 1/physics_rate_hz; sensors due at the new time fire
  // (and a requested camera frame is rendered).
  void step();
  bool advance() override {
    step();
    return true;
  }
  // Steps until time() >= t_s.
  void run_until(double t_s);
  double time() const { return static_cast<double>(step_index_) * dt_s_; }
  std::int64_t step_index() const { return step_index_; }
  double dt_s() const { return dt_s_; }

  // Right after construction (with the robot's pose at `start`): time and
  // counts go on from `state`. Moving obstacles start again from their paths'
  // beginnings.
  void resume(const SimResume& state);
  SimResume resume_state() const;

  // Test harness only: carries the robot to `pose` (the wheels do not turn,
  // so odometry does not see it: a kidnapping).
  void teleport(const hal::Pose2& pose) { base_.teleport(pose); }

  hal::Clock& clock();
  hal::DriveBase& drive_base();
  hal::LaserScanner& laser();
  hal::RgbdCamera& camera();
  hal::Imu& imu();
  hal::PanTilt& pan_tilt();
  // All of the above, as the stack receives them.
  hal::RobotInterfaces interfaces() override;

  // --- ground truth, evaluation only ---
  hal::Pose2 true_pose() const { return base_.pose(); }
  Eigen::Isometry3d true_T_world_base() const;  // base_footprint
  Eigen::Isometry3d true_T_world_camera() const;  // optical frame, now
  // Optical frame at the moment the last frame was rendered.
  const Eigen::Isometry3d& true_T_world_camera_at_last_frame() const { return T_world_camera_last_frame_; }
  int collisions() const { return base_.collision_count(); }
  // Collisions with shapes wholly above the LiDAR's plane (table tops).
  int overhang_collisions() const { return base_.overhang_collision_count(); }
  // The last frame rendered (a copy, kept after the robot took it), and the
  // digest of every reading produced so far.
  const std::optional<hal::RgbdFrame>& last_rendered_frame() const { return rendered_; }
  std::uint64_t reading_digest() const { return digest_.value(); }
  const std::vector<Eigen::Vector2d>& obstacle_positions() const { return obstacle_at_m_; }
  double contact_time_s() const { return base_.contact_time_s(); }
  double true_distance_m() const { return distance_m_; }
  const ColourGains& last_colour_gains() const { return last_gains_; }
  std::size_t scans_taken() const { return scans_taken_; }
  // Injected faults that have begun by now.
  std::size_t faults_injected() const {
    std::size_t n = 0;
    for (const Fault& f : config_.faults.faults) n += f.at_s <= time() ? 1 : 0;
    return n;
  }
  std::size_t frames_taken() const { return frames_taken_; }
  const Scene& scene() const { return scene_; }
  const FaultSchedule& faults() const { return config_.faults; }
  const hal::RobotDescription& robot() const { return robot_; }

  struct Views;  // HAL adapters (defined in simulator.cpp)

 private:
  friend struct Views;
  void update_obstacles_in_scene();
  void walk_obstacles();
  void fire_sensors();
  void render_frame();
  void apply_kidnaps(double t0_s, double t1_s);

  World world_;
  hal::RobotDescription robot_;
  SimConfig config_;
  std::vector<MovingObstacle> obstacles_;
  std::vector<double> walk_s_;                   // each obstacle's walking time
  std::vector<double> walk_direction_;           // +1 forward along its path, -1 back
  std::vector<double> waited_s_;                 // how long it has been yielding
  std::vector<Eigen::Vector2d> obstacle_at_m_;   // and where that puts it
  Scene scene_;
  BaseDynamics base_;
  LidarModel lidar_;
  RgbdModel rgbd_;
  Rng rng_physics_, rng_lidar_, rng_camera_, rng_imu_;
  ImuModel imu_model_;
  double dt_s_;
  std::int64_t step_index_ = 0;
  std::int64_t lidar_period_steps_, imu_period_steps_, camera_period_steps_;

  // Actuator state.
  hal::Twist2 command_;
  double v_actual_ = 0.0, w_actual_ = 0.0;  // after acceleration limits
  double left_wheel_rad_ = 0.0, right_wheel_rad_ = 0.0;
  double pan_rad_ = 0.0, tilt_rad_ = 0.0, pan_target_ = 0.0, tilt_target_ = 0.0;
  Eigen::Vector3d last_body_velocity_ = Eigen::Vector3d::Zero();
  double distance_m_ = 0.0;

  // Newest readings not yet taken.
  std::optional<hal::LaserScan> scan_;
  std::optional<hal::RgbdFrame> frame_;
  std::optional<hal::ImuSample> imu_sample_;
  std::optional<hal::RgbdFrame> rendered_;
  bool capture_requested_ = false;
  ReadingDigest digest_;
  ColourGains last_gains_;
  std::size_t scans_taken_ = 0, frames_taken_ = 0;
  Eigen::Isometry3d T_world_camera_last_frame_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<Views> views_;
};

}  // namespace aimbot::sim
