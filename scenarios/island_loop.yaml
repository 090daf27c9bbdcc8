name: island_loop
description: Counter-clockwise loop around the free-standing wall island, with a person walking across.
world: ../worlds/island.sdf
seed: 1
duration_s: 200
start: {x_m: 1.5, y_m: 1.5, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.4
  waypoints: [[8.5, 1.5], [8.5, 6.5], [1.5, 6.5], [1.5, 1.5]]
obstacles:
  # Walks along the west side, away from the robot's lane most of the time.
  - {radius_m: 0.25, height_m: 1.7, speed_mps: 0.4, waypoints: [[0.5, 2.8], [0.5, 5.5]]}
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
