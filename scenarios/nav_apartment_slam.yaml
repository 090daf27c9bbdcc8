# Issue 11, the variant with no prior map: the robot program maps the
# apartment with SLAM while it drives to seeded random goals, planning
# through space it has not seen yet (unknown cells allowed, replanned as the
# map grows). Goals are given in the robot's map frame (its start pose).
name: nav_apartment_slam
description: 12 random goals in the apartment with no prior map; SLAM while navigating.
world: ../worlds/apartment.sdf
seed: 1
duration_s: 1500
start: {x_m: 1.0, y_m: 4.75, yaw_deg: 0}
sensors:
  camera: {rate_hz: 2}
stack:
  localization: {mode: slam}
goals: {count: 12, min_leg_m: 2.0}
criteria:
  - {metric: goal_reach_rate, op: ">=", threshold: 0.99}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_ratio, op: "<=", threshold: 1.30}
  - {metric: goal_pose_error_m, op: "<=", threshold: 0.05}
  - {metric: slam_ate_se2_m, op: "<=", threshold: 0.05}
