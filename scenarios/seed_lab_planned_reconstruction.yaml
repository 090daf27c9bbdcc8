# Issues 4, 5 and 11 end to end: the robot program maps seed_lab with SLAM,
# turning in place once at the start (the room is then in view), plans its
# scans on that map, drives the tour with its own navigation on its own estimates
# (no ground truth), takes the planned shots, and the scans are fused; the
# model is scored on the surfaces those shots saw.
name: seed_lab_planned_reconstruction
description: The scan plan driven (goals, tour, shots), its scans fused and scored against ground truth.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 900
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
scan_tour:
  settle_s: 0.3   # the planner's goals, tour and shots (issue 4) on the robot's map
reconstruction:
  enabled: true
  # SLAM poses are consistent in one map (about 1 cm, 0.5 deg): each scan is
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
  # The simulator shades with a light at the camera (brightness follows the
  # viewing angle), which no per-scan gain removes between stops: the
  # criterion is on the reduction.
  - {metric: recon_colour_diff_ratio, op: "<", threshold: 0.4}
