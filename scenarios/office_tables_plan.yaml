# Scan planning (issue 4) in the office with tables: plan on the world's
# ground-truth grid (no drive, so no SLAM map: plan_map_from_slam = 0), then
# score the predicted coverage of the true wall surface (tools/src/plan_scenario.hpp).
# The 2D map shows only the tables' legs: plan_goals_blocked counts goals
# where the robot's body would hit a table top (reported, not a criterion).
name: office_tables_plan
description: Scan plan on the ground-truth map of office_tables; predicted wall coverage against the true surfaces.
world: ../worlds/office_tables.sdf
seed: 1
duration_s: 1
start: {x_m: 0.85, y_m: 0.7, yaw_deg: 0}
scripted_drive: {}
sensors:
  camera: {enabled: false}
plan:
  enabled: true
  surface_spacing_m: 0.05
criteria:
  - {metric: plan_status, op: "==", threshold: 0}
  - {metric: plan_coverage, op: ">=", threshold: 0.95}
