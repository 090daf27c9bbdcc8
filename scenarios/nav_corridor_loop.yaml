# Issue 11: seeded random goals in the 30 x 12.5 m corridor loop and its hall
# (long featureless corridors, misaligned wheels), AMCL in the saved map.
name: nav_corridor_loop
description: 16 random goals around the corridor loop and through the hall's doorways; AMCL in the saved map.
world: ../worlds/corridor_loop.sdf
seed: 1
duration_s: 2400
start: {x_m: 4.0, y_m: 1.0, yaw_deg: 0}
base:
  slip_std: 0.01
  right_wheel_radius_scale: 1.002
  track_scale: 1.005
sensors:
  camera: {rate_hz: 2}
stack:
  localization: {mode: amcl}
goals: {count: 16, min_leg_m: 5.0}
criteria:
  - {metric: goal_reach_rate, op: ">=", threshold: 0.99}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_ratio, op: "<=", threshold: 1.10}
  - {metric: recoveries_per_km, op: "<=", threshold: 1}
  - {metric: goal_pose_error_m, op: "<=", threshold: 0.05}
