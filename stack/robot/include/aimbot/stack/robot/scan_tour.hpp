// The scan tour task: drive to each stop of a scan plan with the navigator,
// turn the base to each shot's heading, point the pan-tilt unit, wait for it
// to settle and save a scan. A stop whose place is occupied on the robot's
// costmap (a desk top the LiDAR's map lacks, seen by the depth camera) is
// moved to the nearest place the robot can stand within kMaxStopShift_m,
// before driving, on the way, or when the drive ends "goal occupied" (up to
// kMaxStopMoves times); the shots keep their headings. A stop the navigator cannot reach is skipped and counted
// (its reason kept), and so is a shot whose frame never comes; the tour never
// waits for ever.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/navigation/navigator.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"

namespace aimbot::stack::robot {

struct ScanShot {
  double base_yaw_rad = 0.0;  // map frame
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
};

struct ScanStop {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // map frame
  std::vector<ScanShot> shots;
};

// One stop per planned goal, its shots in the planner's order.
std::vector<ScanStop> stops_from_plan(const planning::ScanPlan& plan);

// What the tour may ask of the robot (the robot program implements it).
class RobotActions {
 public:
  virtual ~RobotActions() = default;
  virtual hal::Stamp now() const = 0;
  virtual void navigate_to(const navigation::NavGoal& goal) = 0;
  virtual navigation::NavStatus navigation_status() const = 0;
  virtual navigation::NavFailure navigation_failure() const = 0;
  virtual std::string navigation_message() const = 0;
  // Where to stand nearest p_m (map frame) within max_m: p_m itself when it
  // is free; nullopt when nowhere is.
  virtual std::optional<Eigen::Vector2d> standable_near(const Eigen::Vector2d& p_m, double max_m) const = 0;
  virtual void point_camera(double pan_rad, double tilt_rad) = 0;
  virtual bool camera_still() const = 0;  // the PTU reached its target and the base stands
  virtual void capture_scan() = 0;        // the next frame is saved as a scan
  virtual bool capture_pending() const = 0;
};

struct ScanTourStats {
  int stops = 0, stops_reached = 0, stops_skipped = 0, shots_taken = 0;
  int stops_moved = 0;  // taken from a nearby place (theirs occupied)
  int shots_failed = 0;  // no frame in kCaptureAttempts requests of kCaptureTimeout_s each
  int shots_retried = 0;  // requests asked again after a timeout
  std::vector<std::string> skipped;  // "stop i: reason"
};

// Where a tour is: the next stop and shot to take, and what it did so far.
struct TourProgress {
  std::size_t stop = 0, shot = 0;
  ScanTourStats stats;
};

// How far a stop may move from an occupied place, and how often (each move
// searches from the planned place again, on the map as it is then).
inline constexpr double kMaxStopShift_m = 1.0;
inline constexpr int kMaxStopMoves = 3;

// How long a shot waits for its frame before it is counted as failed.
inline constexpr double kCaptureTimeout_s = 5.0;
// A frame lost once (a dropped USB transfer) is asked for again; a camera
// that stays silent does not hold the tour for ever.
inline constexpr int kCaptureAttempts = 3;

class ScanTour {
 public:
  ScanTour(std::vector<ScanStop> stops, double settle_s);
  // Resumed where `from` says (a restarted mission): it drives back to that
  // stop and takes that shot next. InputError when `from` lies past the tour.
  ScanTour(std::vector<ScanStop> stops, double settle_s, const TourProgress& from);
  // One control period.
  void step(RobotActions& robot);
  bool done() const { return stop_ >= stops_.size(); }
  // True while the tour points the camera itself (the robot program then
  // does not point it for driving).
  bool aiming() const { return phase_ == Phase::kAim || phase_ == Phase::kSettle || phase_ == Phase::kCapture; }
  const ScanTourStats& stats() const { return stats_; }
  const std::vector<ScanStop>& stops() const { return stops_; }
  TourProgress progress() const { return {stop_, shot_, stats_}; }

 private:
  enum class Phase { kStart, kDrive, kTurn, kAim, kSettle, kCapture };
  void next_stop();
  // Moves this stop when its place is occupied; true when it did.
  bool move_if_occupied(RobotActions& robot);
  std::vector<ScanStop> stops_;
  double settle_s_;
  std::size_t stop_ = 0, shot_ = 0;
  Eigen::Vector2d at_m_ = Eigen::Vector2d::Zero();  // where this stop is taken from
  int moves_ = 0;  // of this stop
  Phase phase_ = Phase::kStart;
  hal::Stamp settle_from_s_ = 0.0, capture_from_s_ = 0.0;
  int capture_attempt_ = 0;  // of the current shot
  ScanTourStats stats_;
};

}  // namespace aimbot::stack::robot
