# Colour-ICP paper, drive 2: forward translation of 1.5 m with 60 frames,
# toward the east wall (1.9 m away at the end, inside the 4 m depth range).
name: seed_lab_forward
description: Forward 1.5 m toward the east wall, one frame every 2.54 cm (60 frames).
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 60
start: {x_m: 4.5, y_m: 3.0, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.15
  waypoints: [[6.05, 3.0]]
  reach_radius_m: 0.02
sensors:
  camera: {capture_every_m: 0.0254, max_frames: 60, save_frames: true}
criteria:
  - {metric: camera_frames, op: "==", threshold: 60}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: path_length_m, op: ">=", threshold: 1.5}
  - {metric: recon_fallbacks, op: "==", threshold: 0}
  # The issue's targets (measured 0.29 % / 0.07 %, RMS 1.6 mm, F 1 cm 0.999;
  # before the depth smoothing spanned the disparity steps: 4.7 % / 0.80 %).
  - {metric: recon_sequential_drift_pct, op: "<=", threshold: 1.0}
  - {metric: recon_refined_drift_pct, op: "<=", threshold: 0.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.004}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.99}
  - {metric: recon_fscore_1cm, op: ">=", threshold: 0.97}
  - {metric: recon_colour_diff_after, op: "<", threshold: 3}
# The paper's frame-to-frame registration, then multi-view refinement.
reconstruction:
  enabled: true
  target: previous
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
