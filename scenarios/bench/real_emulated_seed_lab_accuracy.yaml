# Issue 13: the real backend on emulated devices, judged on its accuracy.
# Out of CI: it fails (ATE and map), see the README. Run: aimbot emulate THIS --out DIR. `aimbot emulate` simulates seed_lab in
# real time behind the robot's device protocols (the LMS1xx over TCP, the
# 3DM-GX1 and the SmartMotors on pseudo-terminals, the servos in a PWM sysfs
# folder) and runs this scenario's robot program as another process with
# `--backend real`: the same drivers as on the robot, no ground truth. The
# robot explores the building with SLAM; the judge scores what it wrote.
# No camera is emulated (OpenNI2 has no wire protocol to stand in for), so
# the mission explores and does not scan.
name: real_emulated_seed_lab_accuracy
description: Explore seed_lab with SLAM through the real drivers, on emulated devices.
backend: real
world: ../../worlds/seed_lab.sdf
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
criteria:
  - {metric: robot_exit_status, op: "==", threshold: 0}
  - {metric: mission_completed, op: "==", threshold: 1}
  - {metric: exploration_stopped_by_budget, op: "==", threshold: 0}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: explored_fraction, op: ">=", threshold: 0.97}
  - {metric: map_iou, op: ">=", threshold: 0.9}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.05}
  # Every scan the simulator raycast arrived through CoLa-A intact.
  - {metric: laser_malformed, op: "==", threshold: 0}
  - {metric: imu_bad_checksum, op: "==", threshold: 0}
