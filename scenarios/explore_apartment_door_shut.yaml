# Issue 14 (faults): the bathroom's door (hallway side, 6.5 / 5.5 m) is shut
# for good 30 s into an exploration of the apartment, before the robot has
# looked through it. The room behind it is no longer reachable: the judge
# scores a complete exploration against the area the robot can still reach,
# and the explorer must neither stop early nor hunt for a way into the
# closed room for ever. No scan tour (the tour's stops would be planned on
# the map the robot built, which holds the door as a wall).
name: explore_apartment_door_shut
description: Explore the apartment while its bathroom door is shut for good 30 s in; judged on the area still reachable.
world: ../worlds/apartment.sdf
seed: 1
duration_s: 1600
start: {x_m: 1.0, y_m: 4.75, yaw_deg: 0}
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
mission:
  exploration: {time_budget_s: 1500}
  scan: false
faults:
  - {kind: door_closed, at_s: 30, x_m: 6.5, y_m: 5.5}
criteria:
  - {metric: exploration_stopped_by_budget, op: "==", threshold: 0}
  - {metric: explored_fraction, op: ">=", threshold: 0.99}
  - {metric: map_iou, op: ">=", threshold: 0.95}
  - {metric: ate_rmse_m, op: "<=", threshold: 0.03}
  - {metric: collisions, op: "==", threshold: 0}
  # The path against the same explorer with perfect mapping and motion,
  # which meets the same door.
  - {metric: exploration_path_ratio, op: "<=", threshold: 1.3}
