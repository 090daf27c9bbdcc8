# Issue 12: the whole mission in seed_lab, the building unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_seed_lab
description: Explore seed_lab with SLAM and frontiers, plan and drive the scan tour, reconstruct the coloured model.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 1800
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
mission:
  exploration: {time_budget_s: 900}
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
  # The path against the same explorer with perfect mapping and motion.
  - {metric: exploration_path_ratio, op: "<=", threshold: 1.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  # Of all the scannable wall surface: the goal, met since the planner's
  # grid is 5 cm (0.949 on 10 cm cells, which took grazed sides for seen).
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
  # Every scan fused at the pose of SLAM's optimized trajectory (the robot
  # program's scans/scan_poses.tum), not the live one it was written with.
  - {metric: recon_scans_on_optimized_poses, op: ">=", threshold: 1}
