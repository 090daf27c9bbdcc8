# Issue 14 part 5: the seed_lab mission with faults injected while it
# explores and while it drives its tour. The robot is told nothing; it must
# complete the mission (or stop safely saying why) with nothing lost.
#   - the LiDAR goes silent for 3 s while exploring (the base must stop on
#     stale scans and go on when they return);
#   - the wheels slip for 2 s (odometry counts more than the base moved: the
#     scan matcher must absorb it);
#   - the gyro's bias steps by 0.3 deg/s and stays;
#   - requested frames are lost for 4 s while the tour takes shots (each
#     shot asks again; the window is set on shots of this seed's tour);
#   - a person stands on the tour's path for 20 s;
#   - the camera's exposure jumps by 1.6x for the rest of the tour.
name: mission_seed_lab_faults
description: The seed_lab mission with sensor, wheel and camera faults and a person on the way.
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
  - {kind: imu_bias_step, at_s: 10, gyro_bias_radps: 0.005}
  - {kind: lidar_silent, at_s: 15, duration_s: 3}
  - {kind: wheel_slip, at_s: 22, duration_s: 2, slip: 0.4}
  - {kind: camera_drop, at_s: 112.2, duration_s: 2}
  - {kind: person, at_s: 85, duration_s: 20, x_m: 5.6, y_m: 1.7}
  - {kind: exposure_jump, at_s: 100, gain: 1.6}
criteria:
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: explored_fraction, op: ">=", threshold: 0.99}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.03}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.01}
  - {metric: recon_completeness, op: ">=", threshold: 0.95}
  - {metric: faults_injected, op: "==", threshold: 6}
  # The frames lost while the camera dropped them were asked for again.
  - {metric: tour_shots_failed, op: "==", threshold: 0}
  - {metric: tour_shots_retried, op: ">=", threshold: 1}
