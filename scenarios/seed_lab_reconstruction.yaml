# Issue 5: a reconstruction of seed_lab from scans at four stops, as the
# robot would take them from a scan plan: at each stop the base faces a
# corner, the pan-tilt unit pans -90..90 deg in 45 deg steps and tilts
# -30, 0, +30 deg at each pan (15 shots a stop, 60 scans). Poses come from
# the SLAM stack (scan matcher + EKF + graph SLAM), the scans are fused by
# the default registration with multi-view refinement and colour correction,
# and the model is scored against the world's surfaces the cameras saw.
name: seed_lab_reconstruction
description: 60 RGB-D scans at 4 stops, fused and scored against ground truth.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 400
start: {x_m: 1.2, y_m: 1.6, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.3
  reach_radius_m: 0.05
sensors:
  camera: {rate_hz: 0}
stack:
  localization: {mode: slam}
scripted_stops:
  settle_s: 0.3
  stops:
    - {x_m: 2.3, y_m: 1.8, yaw_deg: -135, shots: &fan [[-90, -30], [-90, 0], [-90, 30], [-45, -30], [-45, 0], [-45, 30], [0, -30], [0, 0], [0, 30], [45, -30], [45, 0], [45, 30], [90, -30], [90, 0], [90, 30]]}
    - {x_m: 5.7, y_m: 1.8, yaw_deg: -45, shots: *fan}
    - {x_m: 5.7, y_m: 4.2, yaw_deg: 45, shots: *fan}
    - {x_m: 2.3, y_m: 4.2, yaw_deg: 135, shots: *fan}
reconstruction:
  enabled: true
  # SLAM poses are consistent in one map (about 2 cm, 1 deg): each scan is
  # seeded by its own pose, kept near it in the pose graph, and a
  # registration moving it by more than 5 cm or 3 deg is refused.
  pose_prior: absolute
  max_correction_m: 0.05
  max_correction_deg: 3
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
criteria:
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: recon_scans, op: "==", threshold: 60}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.015}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.90}
  # The simulator shades with a light at the camera (brightness follows the
  # viewing angle), which no per-scan gain removes between stops: the
  # criterion is on the reduction.
  - {metric: recon_colour_diff_ratio, op: "<", threshold: 0.4}
