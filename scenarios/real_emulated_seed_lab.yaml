# Issue 13: the real backend in CI. `aimbot emulate` simulates seed_lab in
# real time behind the robot's device protocols (the LMS1xx over TCP, the
# 3DM-GX1 and the SmartMotors on pseudo-terminals, the servos in a PWM sysfs
# folder) and runs this scenario's robot program as another process with
# `--backend real`: the same drivers as on the robot, no ground truth. The
# robot explores the building with SLAM; the judge scores what it wrote.
# No camera is emulated (OpenNI2 has no wire protocol to stand in for), so
# the mission explores and does not scan.
name: real_emulated_seed_lab
description: Explore seed_lab with SLAM through the real drivers, on emulated devices.
backend: real
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 420
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
mission:
  scan: false
  exploration: {time_budget_s: 360}
# What this CI scenario judges: the whole path through the drivers works
# (every scan and IMU reply intact, positions read back, the mission run to
# its end by the robot program on its own, no collision). Not yet its
# accuracy: through these drivers SLAM drifts (ATE and map_iou are printed;
# scenarios/bench/real_emulated_seed_lab_accuracy.yaml holds the goals and
# fails today; see the README).
criteria:
  - {metric: robot_exit_status, op: "==", threshold: 0}
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: laser_scans, op: ">=", threshold: 500}
  - {metric: laser_malformed, op: "==", threshold: 0}
  - {metric: laser_lost, op: "<=", threshold: 5}
  - {metric: imu_samples, op: ">=", threshold: 2000}
  - {metric: imu_bad_checksum, op: "==", threshold: 0}
  - {metric: drive_position_reads, op: ">=", threshold: 500}
  - {metric: drive_bad_replies, op: "<=", threshold: 100}
