# Issue 11: the robot program drives itself to seeded random goals in every
# room of the apartment (0.9 m doors: 0.15 m of clearance each side of the
# 0.6 m body), localized by AMCL in the saved map.
name: nav_apartment
description: 20 random goals through the apartment's 0.9 m doors; AMCL in the saved map, the robot's own navigation.
world: ../worlds/apartment.sdf
seed: 1
duration_s: 1800
start: {x_m: 1.0, y_m: 4.75, yaw_deg: 0}
sensors:
  camera: {rate_hz: 2}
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
