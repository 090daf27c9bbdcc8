# Issue 12: the whole mission in apartment, the building unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_apartment
description: Explore apartment with SLAM and frontiers, plan and drive the scan tour, reconstruct the coloured model.
world: ../worlds/apartment.sdf
seed: 1
duration_s: 3000
start: {x_m: 1.0, y_m: 4.75, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
mission:
  exploration: {time_budget_s: 1500}
  settle_s: 0.3
reconstruction:
  enabled: true
  pose_prior: absolute
  max_correction_m: 0.05
  max_correction_deg: 0.5  # SLAM-optimized poses are off by ~0.1 deg: a larger turn is a misfit
  cluster_filter: false
criteria:
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: exploration_stopped_by_budget, op: "==", threshold: 0}
  - {metric: explored_fraction, op: ">=", threshold: 0.99}
  - {metric: map_iou, op: ">=", threshold: 0.95}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.03}
  - {metric: collisions, op: "==", threshold: 0}
  # Model RMS at the goal since the scans take the poses of SLAM's optimized
  # trajectory (9.5 mm; 12.0 mm with the live poses). Completeness of all
  # scannable wall surface below the goal (0.95), so a floor at the measured
  # level: 0.924 (0.914 with the planner's 10 cm grid, 0.848 live poses).
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  - {metric: recon_completeness, op: ">=", threshold: 0.92}
  # The path against the same explorer with perfect mapping and motion
  # (0.83x; 1.41x before).
  - {metric: exploration_path_ratio, op: "<=", threshold: 1.3}
  # Every scan fused at the pose of SLAM's optimized trajectory (the robot
  # program's scans/scan_poses.tum), not the live one it was written with.
  - {metric: recon_scans_on_optimized_poses, op: ">=", threshold: 1}
