# A full loop of corridor_loop (77 m), with the original robot's troubles:
# slightly unequal wheels (heading drift) and a magnetometer pulled off by
# steel along the corridors' outer walls.
name: corridor_loop_full
description: Counter-clockwise loop of the corridor around the hall, misaligned wheels, magnetic interference.
world: ../worlds/corridor_loop.sdf
seed: 1
duration_s: 400
start: {x_m: 4.0, y_m: 1.0, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.5
  waypoints: [[29.0, 1.0], [29.0, 11.5], [1.0, 11.5], [1.0, 1.0], [4.0, 1.0]]
base:
  slip_std: 0.01
  right_wheel_radius_scale: 1.002
  track_scale: 1.005
sensors:
  imu:
    magnetic_zones:
      - {x_min_m: 0, x_max_m: 30, y_min_m: 0, y_max_m: 0.8, yaw_offset_deg: 25}
      - {x_min_m: 29.2, x_max_m: 30, y_min_m: 0, y_max_m: 12.5, yaw_offset_deg: -40}
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_m, op: ">", threshold: 70}
  - {metric: odometry_drift_pct, op: "<", threshold: 15}
