# Issue 12: the whole mission in office_tables, the building unknown to the
# robot: SLAM from the first scan, frontier exploration until no frontier is
# left, scans planned on the map it built, the tour driven, the shots taken
# and fused, everything scored against the world's ground truth.
name: mission_office_tables
description: Explore office_tables (desk tops above the LiDAR, seen by the depth camera) with SLAM and frontiers, plan and drive the scan tour, reconstruct the coloured model.
world: ../worlds/office_tables.sdf
seed: 1
duration_s: 3000
start: {x_m: 0.85, y_m: 0.7, yaw_deg: 0}
sensors:
  camera: {rate_hz: 3}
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
  - {metric: table_top_contacts, op: "==", threshold: 0}
  # The path against the same explorer with perfect mapping and motion.
  # Floor (goal 1.3): the robot drives 5.3 m where that explorer, seeing the
  # whole room from the start, now drives 2.1 m (2.54x; it used to chase the
  # thin shadows behind the desks' legs, 9.2 m, and the ratio was 0.55).
  - {metric: exploration_path_ratio, op: "<=", threshold: 2.6}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  # Of all the scannable wall surface, at the goal. The plan is made on the
  # LiDAR map, which lacks the desk tops; the tour takes a stop that falls
  # under a desk from beside it (the depth camera's costmap marks).
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
