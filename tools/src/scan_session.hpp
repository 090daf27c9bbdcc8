// Scans in a scenario run: the robot side saves every camera frame as a scan
// (pc_<UTC>.pcd with its pose estimate, as on the real robot); the
// evaluation side (ground truth, never fed back) keeps the true camera poses
// and marks which ground-truth surface samples each frame saw. At the end
// the scans folder is read back and fused by the same code as
// `aimbot reconstruct`, and the model is scored.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/groundtruth.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/reconstruction.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"

namespace aimbot::tools {

// A scenario's `reconstruction:` block.
struct ReconstructionRun {
  bool enabled = false;
  std::string pose_source = "odometry";  // "odometry" (wheel odometry) or "slam" (the SLAM pose)
  double surface_spacing_m = 0.01;       // ground-truth sampling for the metrics
  stack::ReconstructionOptions options;
  stack::DepthSmoothing depth_smoothing;  // robot side: depth image -> scan cloud
  // Side-by-side comparison (benchmarks): each method again on the same
  // scans, sequential registration only (no refinement, no colour step),
  // reported as recon_<method>_drift_pct etc.; with compare_reregister_every
  // > 0 also with the colour-ICP paper's remedy (suffix _remedy).
  std::vector<stack::RegistrationMethod> compare_methods;
  int compare_reregister_every = 0;
};

// Scenario time 0 as UTC, for the scan file names: 2026-01-01T00:00:00Z.
constexpr double kScenarioEpochUnixS = 1767225600.0;

class ScanSession {
 public:
  // `scene` and `camera` (the simulated camera's configuration) must outlive
  // the session: they give the true depth for the visibility of the samples.
  ScanSession(const ReconstructionRun& run, const sim::Scene& scene, const sim::CameraConfig& camera, std::string out_dir,
              std::uint64_t seed);

  // Robot side: save the frame with its pose estimate. Evaluation side: the
  // true camera pose and the visibility of the truth samples.
  void record(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_estimate,
              const Eigen::Isometry3d& T_world_camera_true);
  std::size_t scans() const { return truth_.size(); }

  // Fuses the saved scans and adds recon_* metrics to `report`. T_world_est
  // maps the estimate's frame (odom or map) into the world (evaluation only).
  // `robot_map` (the SLAM map, estimate frame) is used for the slice check
  // when given, else `truth_map`.
  void finish(const Eigen::Isometry3d& T_world_est, const hal::OccupancyGrid& truth_map, const hal::OccupancyGrid* robot_map,
              double lidar_height_m, eval::MetricsReport& report) const;

 private:
  ReconstructionRun run_;
  std::string out_dir_;
  const sim::Scene* scene_;
  sim::RgbdModel truth_camera_;  // the same rays as the camera, exact depth
  std::vector<float> true_depth_;
  std::vector<sim::SurfacePoint> surface_;
  std::vector<std::uint8_t> seen_;
  std::vector<Eigen::Isometry3d> truth_, estimate_;
};

}  // namespace aimbot::tools
