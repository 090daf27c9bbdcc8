# The original robot's lesson: a 2D LiDAR at 0.30 m sees a table's legs, not
# its top. Driven straight at a table between its legs, the robot's mast hits
# the top. This scenario checks that the simulator reproduces it: it passes
# when exactly one collision is counted.
name: office_tables_blind_spot
description: Drives between a table's legs; the LiDAR misses the top, the mast hits it.
world: ../worlds/office_tables.sdf
seed: 1
duration_s: 30
start: {x_m: 7.5, y_m: 3.5, yaw_deg: -90}
scripted_drive:
  speed_mps: 0.3
  waypoints: [[7.5, 1.75]]
criteria:
  - {metric: collisions, op: "==", threshold: 1}
