# Issue 12 (benchmark, not CI: over half an hour): the whole mission in the corridor loop, unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_corridor_loop
description: Explore the corridor loop and its hall with SLAM and frontiers, plan and drive the scan tour, reconstruct the coloured model.
world: ../../worlds/corridor_loop.sdf
seed: 1
duration_s: 4000
start: {x_m: 4.0, y_m: 1.0, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
mission:
  exploration: {time_budget_s: 2400}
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
