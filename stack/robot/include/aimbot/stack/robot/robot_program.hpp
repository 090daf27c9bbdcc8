// The robot program: the one object that runs the robot, on every backend.
// Given the backend's role interfaces, the robot description and its
// configuration, it is ticked after each backend advance and, on the
// backend's clock, reads the sensors, runs odometry and localization (wheel
// odometry, SLAM or AMCL), keeps the global and local costmaps, and when it
// has a task (a navigation goal, a scan tour) drives the base and points the
// pan-tilt unit through the HAL. It never sees ground truth, the simulator or
// the evaluation; observers may read its estimates, it never reads them.
//
// Rates: sensors every tick; the navigator and controller every
// control_period_s; global costmap inflation every global_costmap_period_s;
// the SLAM map into the global costmap every map_refresh_period_s.
// Failure: bad configuration throws InputError/LogicError at construction;
// at run time nothing throws on data: navigation ends in typed failures.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/robot_interfaces.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"
#include "aimbot/stack/navigation/navigator.hpp"
#include "aimbot/stack/robot/localizer.hpp"
#include "aimbot/stack/robot/localizer_log.hpp"
#include "aimbot/stack/robot/mission.hpp"
#include "aimbot/stack/robot/robot_config.hpp"
#include "aimbot/stack/robot/scan_tour.hpp"
#include "aimbot/stack/odometry_extrapolator.hpp"
#include "aimbot/stack/wheel_odometry.hpp"

namespace aimbot::stack::robot {

class RobotProgram : private RobotActions {
 public:
  // `saved_map` (map frame) is required for AMCL and seeds the global costmap.
  RobotProgram(const hal::RobotInterfaces& io, const hal::RobotDescription& robot, const RobotConfig& config,
               const std::optional<hal::OccupancyGrid>& saved_map = std::nullopt);
  ~RobotProgram() override;
  RobotProgram(const RobotProgram&) = delete;
  RobotProgram& operator=(const RobotProgram&) = delete;

  // Once after every backend advance.
  void tick();
  // At the end of a run: the base stopped, SLAM's final optimization.
  void finish();

  // --- tasks ---
  void navigate_to(const navigation::NavGoal& goal) override;
  void cancel_navigation();
  // A remote velocity command (ROS 2's cmd_vel). While it holds
  // (stack.navigation.teleop.timeout_s) it overrides the navigator's command,
  // as a twist mux gives teleop priority: a drive under way goes on once the
  // operator lets go (or fails on its progress check). Clamped to the base's
  // limits, its linear part refused where the local costmap shows the body
  // would reach an obstacle (navigation/teleop.hpp). For a robot with no
  // task of its own: the composition root decides who may call it.
  void teleop(const hal::Twist2& twist);
  const navigation::Teleop& teleop_state() const { return teleop_; }
  // Visits the stops (map frame) and saves the planned shots as scans.
  void start_scan_tour(std::vector<ScanStop> stops, double settle_s = 0.3);
  // Plans scans on the robot's current map (saved or SLAM) from where it
  // stands and, when the plan is usable, starts touring it.
  planning::ScanPlan plan_scan_tour(planning::ScanPlanConfig config, double settle_s = 0.3);
  bool scan_tour_done() const { return !tour_ || tour_->done(); }
  // Turns in place once (three 120 degree turns) so the first scans map the
  // robot's surroundings: what it plans a tour on when it has no map yet.
  void survey_surroundings() { survey_turns_left_ = 3; }
  bool surveying() const { return survey_turns_left_ > 0 || (survey_started_ && navigator_.status() == navigation::NavStatus::kActive); }
  const ScanTour* scan_tour() const { return tour_ ? &*tour_ : nullptr; }
  // The next camera frame is saved as a scan (ScanSaving::kRequested).
  void capture_scan() override;
  // The whole mission (mission.hpp), from where the robot stands.
  void start_mission(const MissionOptions& options);
  // The mission from its checkpoint (read_robot_checkpoint), right after
  // construction with the same configuration as the run that wrote it: the
  // localizer log replayed (its SLAM map and graph rebuilt), then on its tour
  // at the stop and shot it had reached. InputError when the log is missing,
  // corrupt, or does not lead to the checkpoint's pose.
  void resume_mission(const MissionOptions& options, const RobotCheckpoint& checkpoint);
  // The sequence of the last checkpoint written (0: none yet).
  int checkpoint_sequence() const { return checkpoint_sequence_; }
  int resumes() const { return resumes_; }  // how often this mission was resumed
  const Mission* mission() const { return mission_.get(); }

  // --- what observers may read ---
  hal::Stamp now() const override { return io_.clock->now(); }
  hal::Pose2 T_map_base() const { return localizer_.T_map_base(); }
  hal::Pose2 T_odom_base() const { return localizer_.T_odom_base(); }
  hal::Pose2 wheel_odometry() const { return wheel_pose_; }
  bool localized() const { return localizer_.localized(); }
  bool converged() const { return localizer_.converged(); }
  const Localizer& localizer() const { return localizer_; }
  const navigation::Navigator& navigator() const { return navigator_; }
  navigation::NavStatus navigation_status() const override { return navigator_.status(); }
  navigation::NavFailure navigation_failure() const override { return navigator_.failure(); }
  std::string navigation_message() const override;
  // On the global costmap: p_m when free, else the nearest place with a
  // margin (cost <= 128: about 17 cm beyond the inscribed radius).
  std::optional<Eigen::Vector2d> standable_near(const Eigen::Vector2d& p_m, double max_m) const override;
  const costmap::GlobalCostmap& global_costmap() const { return global_; }
  const costmap::LocalCostmap& local_costmap() const { return local_; }
  std::size_t scans_saved() const { return scans_saved_; }
  // The camera stamp of each scan saved, in order.
  const std::vector<hal::Stamp>& saved_scan_stamps() const { return saved_scan_stamps_; }
  // The map the robot navigates in (saved, or its SLAM map), map frame.
  std::optional<hal::OccupancyGrid> current_map() const;
  // When the global costmap's static layer last changed (a saved map is
  // always current).
  hal::Stamp map_refreshed_s() const { return saved_map_ ? now() : last_map_refresh_s_; }
  hal::Twist2 last_command() const { return command_; }
  // The newest laser scan the program took (laser frame), nullopt before the first.
  const std::optional<hal::LaserScan>& last_scan() const { return last_scan_; }

 private:
  void read_sensors();
  void maybe_checkpoint();
  void control();
  void refresh_slam_map();
  void save_scan(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_map_camera);
  Eigen::Isometry3d T_map_camera(const hal::RgbdFrame& frame) const;
  // A camera frame to save is written once the localizer vouches for its
  // pose (a scan after it fitted the map); dropped if the robot turns out
  // lost (the tour asks again). At the end (finish) the frames still held
  // are written unless the robot is lost.
  void commit_held_shots(bool at_end = false);
  void write_final_scan_poses() const;
  void point_camera(double pan_rad, double tilt_rad) override;
  bool camera_still() const override;
  bool capture_pending() const override { return capture_requested_; }
  Eigen::Isometry3d T_3d(const hal::Pose2& p) const;
  double look_ahead_pan() const;

  hal::RobotInterfaces io_;
  hal::RobotDescription robot_;
  RobotConfig config_;
  hal::Pose2 T_base_laser_;
  WheelOdometry wheel_odometry_;
  hal::Pose2 wheel_pose_;              // at the newest reading
  hal::Stamp ticks_stamp_ = 0.0;
  OdometryExtrapolator odometry_extrapolator_;  // carries it to the readings' times
  Localizer localizer_;
  std::optional<hal::OccupancyGrid> saved_map_;
  costmap::GlobalCostmap global_;
  costmap::LocalCostmap local_;
  navigation::Navigator navigator_;
  navigation::Teleop teleop_;
  std::optional<ScanTour> tour_;
  std::unique_ptr<Mission> mission_;
  int survey_turns_left_ = 0;
  bool survey_started_ = false;
  hal::Twist2 command_;
  std::optional<hal::LaserScan> last_scan_;
  hal::Stamp last_scan_s_ = -1e9, next_control_s_ = 0.0, last_global_update_s_ = -1e9, last_map_refresh_s_ = -1e9;
  bool started_ = false;
  bool capture_requested_ = false, ptu_commanded_ = false;
  hal::Stamp last_moved_s_ = -1e9;
  hal::Stamp capture_requested_at_s_ = 0.0;
  double pan_target_rad_ = 0.0, tilt_target_rad_ = 0.0;
  std::size_t scans_saved_ = 0;
  std::vector<hal::Stamp> saved_scan_stamps_;
  std::vector<Eigen::Isometry3d> saved_scan_T_base_camera_;  // footprint to camera, per saved scan
  struct HeldShot {
    hal::RgbdFrame frame;
    Eigen::Isometry3d T_map_camera;
  };
  std::deque<HeldShot> held_shots_;  // oldest first
  int checkpoint_sequence_ = 0, resumes_ = 0;
  hal::Stamp last_checkpoint_s_ = -1e9;
  std::optional<TourProgress> checkpointed_;
  std::unique_ptr<LocalizerLogWriter> log_;  // with a checkpoint folder
};

}  // namespace aimbot::stack::robot
