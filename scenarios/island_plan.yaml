# Scan planning (issue 4) around the free-standing island: SLAM maps the room
# on the island_loop route, the planner plans on the SLAM map (placed in the
# world at the start pose, as the robot knows it), and the plan is scored
# against the true wall surface, the island's four faces included.
name: island_plan
description: SLAM map of the island room, then a scan plan on it; predicted coverage of the true walls.
world: ../worlds/island.sdf
seed: 1
duration_s: 200
start: {x_m: 1.5, y_m: 1.5, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.4
  waypoints: [[8.5, 1.5], [8.5, 6.5], [1.5, 6.5], [1.5, 1.5]]
sensors:
  camera: {enabled: false}
stack:
  localization: {mode: slam}
plan:
  enabled: true
  surface_spacing_m: 0.05
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: plan_map_from_slam, op: "==", threshold: 1}
  - {metric: plan_status, op: "==", threshold: 0}
  - {metric: plan_coverage, op: ">=", threshold: 0.95}
