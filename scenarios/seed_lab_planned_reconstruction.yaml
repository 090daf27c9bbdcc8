# Issues 4 and 5 end to end: the robot plans its scans on the saved map of
# seed_lab (the world's grid), drives the tour, takes the planned shots, and
# fuses them; the model is scored on the surfaces those shots saw.
name: seed_lab_planned_reconstruction
description: The scan plan driven (goals, tour, shots), its scans fused and scored against ground truth.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 900
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
drive:
  speed_mps: 0.3
  reach_radius_m: 0.05
sensors:
  camera: {rate_hz: 0}
slam: {enabled: true}
scan_stops:
  settle_s: 0.3
  from_plan: true   # the planner's goals, tour and shots on the saved map (issue 4)
reconstruction:
  enabled: true
  pose_source: slam
  # SLAM poses are consistent in one map (about 2 cm, 1 deg): each scan is
  # seeded by its own pose, kept near it in the pose graph, and a
  # registration moving it by more than 5 cm or 3 deg is refused.
  pose_prior: absolute
  max_correction_m: 0.05
  max_correction_deg: 3
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
criteria:
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: recon_scans, op: ">=", threshold: 10}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.015}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.90}
  - {metric: recon_seconds_per_scan, op: "<", threshold: 1.0}
  # The simulator shades with a light at the camera (brightness follows the
  # viewing angle), which no per-scan gain removes between stops: the
  # criterion is on the reduction.
  - {metric: recon_colour_diff_ratio, op: "<", threshold: 0.4}
