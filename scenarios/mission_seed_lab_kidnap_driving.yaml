# Issue 14 part 5: mission_seed_lab_kidnap's carry, made while the robot
# drives north between two tour stops at (6.4, 3.0) m, to the room's middle
# (4.0, 3.0) m with its heading kept. From there the scan half fits the map
# 2.4 m east (the north wall at the same distance): the scan-to-submap match
# scores, so only the beams that the wrong pose sends through the map's sure
# walls show the misfit (GraphSlam::contradiction). Before that check the
# robot never knew and carried on 1.8 m off.
name: mission_seed_lab_kidnap_driving
description: The seed_lab mission with the robot kidnapped while it drives between tour stops, to a view that half fits the map there.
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
faults:
  - {kind: kidnap, at_s: 100, x_m: 4.0, y_m: 3.0, yaw_deg: 90}
criteria:
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: faults_injected, op: "==", threshold: 1}
  - {metric: slam_lost_events, op: "==", threshold: 1}
  - {metric: slam_relocalizations, op: "==", threshold: 1}
  - {metric: slam_lost_at_end, op: "==", threshold: 0}
  # Lost within a second, found again within a few (25 scans a second).
  - {metric: slam_lost_scans, op: "<=", threshold: 250}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.03}
  - {metric: map_iou, op: ">=", threshold: 0.95}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
  - {metric: tour_shots_failed, op: "==", threshold: 0}
