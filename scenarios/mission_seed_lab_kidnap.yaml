# Issue 14 part 5: the seed_lab mission with the robot carried away in the
# middle of its scan tour (at 106 s, standing at a stop, from the east side
# to the room's middle). The time is the tour's: a new plan moves its stops.
# The same carry while it drives is mission_seed_lab_kidnap_driving.
# Odometry does not see it. The robot must notice (SLAM's checks stop
# fitting: lost), stop shooting, turn in place until SLAM places it again
# on its own map, take again the shot the jump spoiled, and finish the
# mission. The scans placed after the jump and before it knew are withdrawn,
# so the ATE scores only where it said it knew where it was; slam_lost_scans
# counts what it did not place.
name: mission_seed_lab_kidnap
description: The seed_lab mission with the robot kidnapped during its tour; it must find itself again and finish.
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
  - {kind: kidnap, at_s: 106, x_m: 4.0, y_m: 3.0, yaw_deg: 90}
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
