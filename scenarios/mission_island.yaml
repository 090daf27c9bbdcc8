# Issue 12: the whole mission in island, the building unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_island
description: Explore island with SLAM and frontiers, plan and drive the scan tour, reconstruct the coloured model.
world: ../worlds/island.sdf
seed: 1
duration_s: 3000
start: {x_m: 1.5, y_m: 1.5, yaw_deg: 0}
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
  # The path against the same explorer with perfect mapping and motion.
  - {metric: exploration_path_ratio, op: "<=", threshold: 1.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  # Of all the scannable wall surface.
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
