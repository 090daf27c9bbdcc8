# Colour-ICP paper, drive 3: two loops of a 3 m diameter circle around the
# room's centre (4, 3), counter-clockwise, camera panned 90 degrees right to
# look out at the walls (1.5-2.5 m away). One frame every 10 cm.
name: seed_lab_circle
description: Two counter-clockwise loops of a 3 m circle, camera looking outward, a frame every 10 cm.
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 200
start: {x_m: 4.0, y_m: 1.5, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.25
  loops: 2
  reach_radius_m: 0.15
  waypoints: [[4.2605, 1.5228], [4.513, 1.5905], [4.75, 1.701], [4.9642, 1.8509], [5.1491, 2.0358], [5.299, 2.25], [5.4095, 2.487], [5.4772, 2.7395], [5.5, 3.0], [5.4772, 3.2605], [5.4095, 3.513], [5.299, 3.75], [5.1491, 3.9642], [4.9642, 4.1491], [4.75, 4.299], [4.513, 4.4095], [4.2605, 4.4772], [4.0, 4.5], [3.7395, 4.4772], [3.487, 4.4095], [3.25, 4.299], [3.0358, 4.1491], [2.8509, 3.9642], [2.701, 3.75], [2.5905, 3.513], [2.5228, 3.2605], [2.5, 3.0], [2.5228, 2.7395], [2.5905, 2.487], [2.701, 2.25], [2.8509, 2.0358], [3.0358, 1.8509], [3.25, 1.701], [3.487, 1.5905], [3.7395, 1.5228], [4.0, 1.5]]
sensors:
  camera: {capture_every_m: 0.10, pan_deg: -90, save_frames: true}
criteria:
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_m, op: ">", threshold: 18}
  - {metric: camera_frames, op: ">=", threshold: 180}
  - {metric: recon_fallbacks, op: "==", threshold: 0}
  - {metric: recon_sequential_drift_pct, op: "<=", threshold: 1.0}
  - {metric: recon_refined_drift_pct, op: "<=", threshold: 0.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.006}  # measured 3.6 mm
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.99}
  - {metric: recon_fscore_1cm, op: ">=", threshold: 0.95}           # measured 0.984
  - {metric: recon_colour_diff_after, op: "<", threshold: 5}
# The paper's frame-to-frame registration, then multi-view refinement.
reconstruction:
  enabled: true
  target: previous
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
