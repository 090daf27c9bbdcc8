// The robot program's checkpoint and resume (checkpoint.hpp): what a
// mission writes so that a killed program goes on, and how it goes on.

#include "aimbot/hal/error.hpp"
#include "aimbot/stack/robot/robot_program.hpp"

namespace aimbot::stack::robot {

void RobotProgram::resume_mission(const MissionOptions& options, const RobotCheckpoint& c) {
  if (config_.checkpoint_folder.empty()) throw LogicError("robot program: resuming needs the checkpoint folder");
  const std::string log = localizer_log_path(config_.checkpoint_folder);
  const LocalizerReplay replay = replay_localizer_log(log, c.log_bytes, localizer_);
  // SLAM is deterministic: the same inputs must give the same pose.
  const hal::Pose2 p = localizer_.T_map_base();
  if (p.x_m != c.T_map_base.x_m || p.y_m != c.T_map_base.y_m || p.yaw_rad != c.T_map_base.yaw_rad)
    throw InputError(log + ": replaying it ends at (" + std::to_string(p.x_m) + ", " + std::to_string(p.y_m) + ") m, its checkpoint " +
                     std::to_string(c.sequence) + " says (" + std::to_string(c.T_map_base.x_m) + ", " + std::to_string(c.T_map_base.y_m) +
                     ") m: not this run's log, or another configuration");
  // The wheels count on from where the last life's odometry ended.
  wheel_odometry_ = WheelOdometry({robot_.wheel_radius_m, robot_.track_m, robot_.encoder_counts_per_rev}, replay.last_odometry);
  wheel_pose_ = replay.last_odometry;
  log_ = std::make_unique<LocalizerLogWriter>(log, c.log_bytes);
  mission_ = std::make_unique<Mission>(options, c);
  if (!c.exploring) tour_.emplace(c.stops, options.settle_s, c.tour);
  last_checkpoint_s_ = c.stamp_s;
  scans_saved_ = c.scans_saved;
  checkpoint_sequence_ = c.sequence;
  resumes_ = c.resumes + 1;
  if (!c.exploring) checkpointed_ = c.tour;
}

void RobotProgram::maybe_checkpoint() {
  // Taken every few seconds while exploring, when the tour starts and
  // whenever it moves on (a shot counted, a stop skipped), so a restart loses
  // at most the shot in progress.
  if (config_.checkpoint_folder.empty() || !mission_ || !log_) return;
  const bool exploring = mission_->phase() == MissionPhase::kExplore;
  if (exploring) {
    if (now() - last_checkpoint_s_ < kExploreCheckpointPeriod_s) return;
  } else {
    if (!tour_) return;
    const TourProgress p = tour_->progress();
    const auto same = [](const TourProgress& a, const TourProgress& b) {
      return a.stop == b.stop && a.shot == b.shot && a.stats.shots_taken == b.stats.shots_taken &&
             a.stats.shots_failed == b.stats.shots_failed && a.stats.shots_retried == b.stats.shots_retried && a.stats.stops_skipped == b.stats.stops_skipped;
    };
    if (checkpointed_ && same(*checkpointed_, p)) return;
  }
  RobotCheckpoint c;
  c.exploring = exploring;
  c.sequence = checkpoint_sequence_ + 1;
  c.stamp_s = now();
  c.T_map_base = T_map_base();
  c.exploration = mission_->exploration();
  if (tour_) {
    c.stops = tour_->stops();
    c.tour = tour_->progress();
  }
  c.scans_saved = scans_saved_;
  c.resumes = resumes_;
  c.log_bytes = log_->flush();
  write_robot_checkpoint(config_.checkpoint_folder, c);
  checkpoint_sequence_ = c.sequence;
  last_checkpoint_s_ = c.stamp_s;
  if (tour_) checkpointed_ = c.tour;
}

}  // namespace aimbot::stack::robot
