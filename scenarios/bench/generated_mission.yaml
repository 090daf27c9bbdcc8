# Issue 12: the whole mission in generated buildings, unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_generated
description: The whole mission in a world from the generator (aimbot sweep --worlds N-M gives each world and its start).
world: ../../worlds/seed_lab.sdf  # replaced by each generated world (aimbot sweep --worlds)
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
  max_correction_deg: 3
  cluster_filter: false
criteria:
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: exploration_stopped_by_budget, op: "==", threshold: 0}
  - {metric: explored_fraction, op: ">=", threshold: 0.99}
  - {metric: map_iou, op: ">=", threshold: 0.95}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.03}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: exploration_path_ratio, op: "<=", threshold: 1.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  # Of all the scannable wall surface (the issue's goals, in this benchmark).
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
