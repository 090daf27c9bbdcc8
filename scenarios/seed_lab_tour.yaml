# The default mission for issue 2 (before the stack exists): a scripted tour
# of seed_lab with every sensor on, the camera at 2 Hz.
name: seed_lab_tour
description: Rectangle around the seed_lab room, all sensors on, camera at 2 Hz.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 120
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.4
  waypoints: [[6.0, 1.6], [6.0, 4.5], [1.2, 4.5], [1.2, 1.6]]
sensors:
  camera: {rate_hz: 2}
base:
  slip_std: 0.01
  right_wheel_radius_scale: 1.002
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_m, op: ">", threshold: 15}
  - {metric: odometry_drift_pct, op: "<", threshold: 5}
  - {metric: camera_frames, op: ">=", threshold: 50}
