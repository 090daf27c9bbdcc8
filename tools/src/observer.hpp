// The observer of a simulated run: it reads the simulator's ground truth and
// the robot program's public estimates, and records both for scoring. The
// robot never reads it. Logged at 10 Hz of simulated time (truth, wheel
// odometry, the robot's map pose); localization scored at every scan.
#pragma once

#include <vector>

#include "aimbot/eval/localization_metrics.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/simulator.hpp"
#include "aimbot/stack/robot/robot_program.hpp"

namespace aimbot::tools {

class Observer {
 public:
  Observer(const sim::Simulator& sim, const stack::robot::RobotProgram& robot, bool score_localization);
  // After every backend advance and robot tick.
  void observe();
  // The last log entry, at the end of the run.
  void close();
  void kidnapped() { localization_.kidnapped(sim_.true_distance_m()); }

  const std::vector<hal::StampedPose>& truth() const { return truth_; }
  const std::vector<hal::StampedPose>& wheel_odometry() const { return wheel_; }
  const std::vector<hal::StampedPose>& robot_map_poses() const { return estimate_; }
  // The true optical frame of every rendered camera frame.
  const std::vector<hal::StampedPose>& camera_truth() const { return camera_truth_; }
  const eval::LocalizationScore& localization() const { return localization_; }
  bool scored_localization() const { return score_localization_; }
  // The true distance driven until the mission's exploration ended (or
  // until now, while it lasts).
  // Where and when each collision began (true pose), for collisions.csv.
  struct Contact {
    double time_s;
    hal::Pose2 pose;
    bool table_top;
  };
  const std::vector<Contact>& contacts() const { return contacts_; }
  double exploration_path_m() const { return exploration_path_m_ >= 0.0 ? exploration_path_m_ : sim_.true_distance_m(); }

  // What it has logged, for a run that continues this one (run_checkpoint).
  struct Record {
    std::vector<hal::StampedPose> truth, wheel, estimate, camera_truth;
    std::vector<Contact> contacts;
    double exploration_path_m = -1.0;  // < 0: exploration had not ended
  };
  Record record() const { return {truth_, wheel_, estimate_, camera_truth_, contacts_, exploration_path_m_}; }
  // Right after construction, in a resumed run: the logs go on from `r`.
  // The new robot program's wheel odometry starts at zero again; it is
  // logged from where the last life's ended.
  void restore(const Record& r);

 private:
  void log();
  const sim::Simulator& sim_;
  const stack::robot::RobotProgram& robot_;
  bool score_localization_;
  eval::LocalizationScore localization_;
  std::vector<hal::StampedPose> truth_, wheel_, estimate_, camera_truth_;
  std::int64_t log_every_steps_;
  std::size_t scans_seen_ = 0, frames_seen_ = 0;
  double exploration_path_m_ = -1.0;
  std::vector<Contact> contacts_;
  Eigen::Isometry3d T_wheel_offset_ = Eigen::Isometry3d::Identity();
  int collisions_seen_ = 0, overhangs_seen_ = 0;
};

}  // namespace aimbot::tools
