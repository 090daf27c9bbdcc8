# AMCL in the apartment's saved map (issue 3): unknown start (global
# localization), then a kidnapping: at 60 s the robot is carried to the
# kitchen without odometry noticing, and must find itself again. Fed by the
# EKF (scan matcher + wheel odometry + IMU).
name: apartment_amcl
description: Global localization and kidnap recovery with AMCL in the apartment.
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
  localization: {mode: amcl, global_start: true, feed: ekf}
faults:
  - {kind: kidnap, at_s: 60, x_m: 9.0, y_m: 2.0, yaw_deg: 90, resume_waypoint: 10}
criteria:
  - {metric: amcl_converged_after_m, op: "<=", threshold: 5}
  - {metric: amcl_recovered_after_m, op: "<=", threshold: 10}
  - {metric: amcl_tracking_rmse_m, op: "<=", threshold: 0.1}
