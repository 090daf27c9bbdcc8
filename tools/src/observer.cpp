#include "observer.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/io/tum.hpp"

namespace aimbot::tools {

Observer::Observer(const sim::Simulator& sim, const stack::robot::RobotProgram& robot, bool score_localization)
    : sim_(sim), robot_(robot), score_localization_(score_localization),
      log_every_steps_(std::max<std::int64_t>(1, std::llround(0.1 / sim.dt_s()))), scans_seen_(sim.scans_taken()),
      frames_seen_(sim.frames_taken()), collisions_seen_(sim.collisions()),
      overhangs_seen_(sim.overhang_collisions()) {
  log();
}

void Observer::restore(const Record& r) {
  if (!r.wheel.empty()) T_wheel_offset_ = r.wheel.back().T;
  const Record now = record();  // the first entry, logged at construction
  truth_ = r.truth;
  wheel_ = r.wheel;
  estimate_ = r.estimate;
  camera_truth_ = r.camera_truth;
  contacts_ = r.contacts;
  exploration_path_m_ = r.exploration_path_m;
  // This life's first entry, unless the last life logged the same instant.
  if (truth_.empty() || truth_.back().stamp < now.truth.front().stamp - 1e-9) log();
}

void Observer::log() {
  truth_.push_back({sim_.time(), sim_.true_T_world_base()});
  hal::StampedPose wheel = io::pose2_to_stamped(sim_.time(), robot_.wheel_odometry());
  wheel.T = T_wheel_offset_ * wheel.T;
  wheel_.push_back(wheel);
  estimate_.push_back(io::pose2_to_stamped(sim_.time(), robot_.T_map_base()));
}

void Observer::observe() {
  if (score_localization_ && sim_.scans_taken() != scans_seen_) {
    // The robot processed this scan in the tick just done.
    localization_.add(robot_.T_map_base(), robot_.converged(), sim_.true_pose(), sim_.true_distance_m());
  }
  scans_seen_ = sim_.scans_taken();
  if (sim_.frames_taken() != frames_seen_) {
    frames_seen_ = sim_.frames_taken();
    camera_truth_.push_back({sim_.last_rendered_frame()->stamp, sim_.true_T_world_camera_at_last_frame()});
  }
  if (sim_.collisions() != collisions_seen_ || sim_.overhang_collisions() != overhangs_seen_) {
    contacts_.push_back({sim_.time(), sim_.true_pose(), sim_.overhang_collisions() != overhangs_seen_});
    collisions_seen_ = sim_.collisions();
    overhangs_seen_ = sim_.overhang_collisions();
  }
  if (exploration_path_m_ < 0.0 && robot_.mission() && robot_.mission()->explore_ended_s() >= 0.0)
    exploration_path_m_ = sim_.true_distance_m();
  if (sim_.step_index() % log_every_steps_ == 0) log();
}

void Observer::close() { log(); }

}  // namespace aimbot::tools
