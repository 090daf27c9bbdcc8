# Scan planning (issue 4) in the apartment: SLAM maps every room on the
# apartment_slam route, the planner plans on the SLAM map, and the plan is
# scored against the true wall surface of all six spaces.
name: apartment_plan
description: SLAM map of the apartment, then a scan plan on it; predicted coverage of the true walls.
world: ../worlds/apartment.sdf
seed: 1
duration_s: 400
start: {x_m: 1.0, y_m: 4.75, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.4
  reach_radius_m: 0.08
  waypoints: [[2.5, 4.75], [2.5, 6.3], [3.2, 7.6], [2.5, 6.3], [2.5, 4.75], [3.5, 4.75], [3.5, 3.3], [4.0, 2.2],
              [6.3, 2.0], [7.7, 2.0], [9.5, 2.0], [9.5, 3.3], [9.5, 4.75], [10.0, 4.75], [10.0, 6.3], [9.4, 7.6],
              [10.0, 6.3], [10.0, 4.75], [6.5, 4.75], [6.5, 6.4], [6.5, 7.4], [6.5, 6.4], [6.5, 4.75], [1.0, 4.75]]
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
