name: apartment_slam
description: The mapping pipeline (scan matcher + EKF + graph SLAM) through every room of the apartment.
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
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: slam_ate_se2_m, op: "<=", threshold: 0.05}
  - {metric: slam_map_iou, op: ">=", threshold: 0.90}  # over the cells the LiDAR could see
