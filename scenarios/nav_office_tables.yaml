# Issue 11: the robot program drives itself to seeded random goals among the
# desks of office_tables, localized by AMCL in the saved map. The saved map is
# the LiDAR's slice: it shows only the desks' legs, so the tops (0.72-0.76 m,
# above the LiDAR, below the mast) must come from the depth camera's costmap
# layer; the goals and the shortest paths are judged on what the body can hit.
name: nav_office_tables
description: 20 random goals among desks whose tops the 2D LiDAR misses; AMCL, the depth-camera layer, the robot's own navigation.
world: ../worlds/office_tables.sdf
seed: 1
duration_s: 1800
start: {x_m: 0.85, y_m: 0.7, yaw_deg: 0}
sensors:
  camera: {rate_hz: 3}
stack:
  localization: {mode: amcl}
goals: {count: 20, min_leg_m: 2.0}
criteria:
  - {metric: goal_reach_rate, op: ">=", threshold: 0.99}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: table_top_contacts, op: "==", threshold: 0}
  - {metric: path_length_ratio, op: "<=", threshold: 1.10}
  - {metric: recoveries_per_km, op: "<=", threshold: 1}
  - {metric: goal_pose_error_m, op: "<=", threshold: 0.05}
