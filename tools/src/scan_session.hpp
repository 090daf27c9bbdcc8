// Scans in a scenario run, the evaluation side. The robot program saves its
// scans itself (pc_<UTC>.pcd with its own pose estimate, as on the real
// robot); for each one this records the true camera pose and which
// ground-truth surface samples the frame saw (eval::SurfaceVisibility with
// the simulator's exact depth). At the end the robot's scans folder is read
// back, fused by the same code as `aimbot reconstruct`, and scored.
#pragma once

#include <optional>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/eval/plan_coverage.hpp"
#include "aimbot/eval/surface_visibility.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/reconstruction.hpp"

namespace aimbot::tools {

// A scenario's `reconstruction:` block (the robot side, depth smoothing and
// saving, is the `stack.scans:` block).
struct ReconstructionRun {
  bool enabled = false;
  double surface_spacing_m = 0.01;       // ground-truth sampling for the metrics
  stack::ReconstructionOptions options;
  // Side-by-side comparison (benchmarks): each method again on the same
  // scans, sequential registration only (no refinement, no colour step),
  // reported as recon_<method>_drift_pct etc.; with compare_reregister_every
  // > 0 also with the colour-ICP paper's remedy (suffix _remedy).
  std::vector<stack::RegistrationMethod> compare_methods;
  int compare_reregister_every = 0;
};

// Scenario time 0 as UTC, for the scan file names: 2026-01-01T00:00:00Z.
constexpr double kScenarioEpochUnixS = 1767225600.0;

class ScanScoring {
 public:
  // `scene` and `camera` (the simulated camera's configuration) must outlive
  // this: they give the true depth for the visibility of the samples.
  ScanScoring(const ReconstructionRun& run, const sim::Scene& scene, const sim::CameraConfig& camera, std::string scans_dir,
              std::string out_dir, std::uint64_t seed);

  // One frame the robot saved as a scan, as rendered, with its true pose.
  void record(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_true);
  // The robot saves a frame a few LiDAR scans after it was rendered (once
  // its SLAM vouches for the pose), so the judge keeps the frames rendered
  // lately and pairs each saved scan with its frame by stamp.
  void rendered(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_true);
  // The stamps of every scan the robot saved so far (in order): those not
  // yet recorded are recorded now. A stamp whose frame is no longer held is
  // an internal error (the robot held a frame far longer than it may).
  void saved(const std::vector<hal::Stamp>& saved_stamps);
  std::size_t scans() const { return truth_.size(); }
  // For a run that continues this one (run_checkpoint.hpp): each scan's
  // true pose and the surface samples seen so far; restore() throws
  // InputError when `seen` is not this world's sampling.
  const std::vector<Eigen::Isometry3d>& scan_truth() const { return truth_; }
  const std::vector<std::uint8_t>& surface_seen() const { return visibility_.seen(); }
  void restore(const std::vector<Eigen::Isometry3d>& truth, const std::vector<std::uint8_t>& seen);

  // Also score the model against all the scannable wall surface of the
  // world (eval::scannable_walls from the true start, with the planner's
  // camera height and tilts): recon_wall_completeness, and per room
  // (eval::segment_rooms of the reachable area) coverage_per_room.png and
  // recon_room_completeness_min.
  struct Scannable {
    eval::CoverageCamera camera;
    hal::OccupancyGrid truth_grid;
    Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
    double robot_radius_m = 0.3;
    hal::OccupancyGrid reachable_area;  // cells 0: free, reachable (for the rooms)
  };
  void score_scannable(Scannable s) { scannable_ = std::move(s); }

  // Fuses the robot's scans and adds recon_* metrics to `report`.
  // T_world_est maps the robot's map frame into the world (evaluation only).
  // `robot_map` (the SLAM map, robot frame) is used for the slice check when
  // given, else `truth_map`. The model's renders (model_views.hpp) are
  // written to the run's folder and their names appended to `images`.
  void finish(const Eigen::Isometry3d& T_world_est, const hal::OccupancyGrid& truth_map, const hal::OccupancyGrid* robot_map,
              double lidar_height_m, eval::MetricsReport& report, std::vector<std::string>* images = nullptr) const;

 private:
  ReconstructionRun run_;
  std::deque<std::pair<hal::RgbdFrame, Eigen::Isometry3d>> recent_;  // rendered lately, oldest first
  std::size_t saved_seen_ = 0;
  std::string scans_dir_, out_dir_;
  const sim::Scene* scene_;
  sim::RgbdModel truth_camera_;  // the same rays as the camera, exact depth
  std::vector<float> true_depth_;
  std::vector<sim::SurfacePoint> surface_;  // before visibility_, which is made from it
  eval::SurfaceVisibility visibility_;
  std::vector<Eigen::Isometry3d> truth_;
  std::optional<Scannable> scannable_;
  void score_aligned(const std::vector<Eigen::Vector3f>& model_map, const std::vector<Eigen::Isometry3d>& estimate,
                     eval::MetricsReport& report) const;
  void write_residual_plot(const stack::ReconstructionResult& r, const Eigen::Isometry3d& T_world_est, const std::string& path) const;
  void score_walls(const std::vector<Eigen::Vector3f>& model_world, eval::MetricsReport& report, std::vector<std::string>* images) const;
  void score_rooms(const std::vector<Eigen::Vector3f>& model_world, const std::vector<std::uint8_t>& scannable, eval::MetricsReport& report,
                   std::vector<std::string>* images) const;
};

}  // namespace aimbot::tools
