# The mapping pipeline on the corridor loop (issue 3): PLICP scan matcher +
# EKF (odometry, gyro, gated magnetometer) + graph SLAM (submaps, loop closure, map).
name: corridor_loop_slam
description: Full corridor loop, the mapping pipeline on the simulated LiDAR, wheel odometry and IMU.
world: ../worlds/corridor_loop.sdf
seed: 1
duration_s: 400
start: {x_m: 4.0, y_m: 1.0, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.5
  waypoints: [[29.0, 1.0], [29.0, 11.5], [1.0, 11.5], [1.0, 1.0], [6.0, 1.0]]
base:
  slip_std: 0.01
  right_wheel_radius_scale: 1.002
sensors:
  camera: {enabled: false}
stack:
  localization: {mode: slam}
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: slam_ate_se2_m, op: "<=", threshold: 0.05}
  - {metric: slam_map_iou, op: ">=", threshold: 0.90}  # over the cells the LiDAR could see
  - {metric: slam_loop_closures, op: ">=", threshold: 1}
