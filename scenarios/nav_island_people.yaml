# Issue 11: seeded random goals around the island while two people walk
# through the robot's space (one across the west lane, one along the north
# side): the local costmap sees them with the LiDAR, the controller slows
# and steers around or waits, and nobody is touched.
name: nav_island_people
description: 20 random goals around the island with two people walking; AMCL in the saved map.
world: ../worlds/island.sdf
seed: 1
duration_s: 1800
start: {x_m: 1.5, y_m: 1.5, yaw_deg: 0}
sensors:
  camera: {rate_hz: 2}
stack:
  localization: {mode: amcl}
goals: {count: 20, min_leg_m: 2.0}
obstacles:
  - {radius_m: 0.25, height_m: 1.7, speed_mps: 0.4, waypoints: [[0.7, 1.0], [0.7, 7.0]]}
  - {radius_m: 0.25, height_m: 1.7, speed_mps: 0.5, waypoints: [[1.5, 6.6], [8.5, 6.6]]}
criteria:
  - {metric: goal_reach_rate, op: ">=", threshold: 0.99}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_ratio, op: "<=", threshold: 1.10}
  - {metric: recoveries_per_km, op: "<=", threshold: 1}
  - {metric: goal_pose_error_m, op: "<=", threshold: 0.05}
