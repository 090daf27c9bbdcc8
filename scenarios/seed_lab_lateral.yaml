# Colour-ICP paper, drive 1: lateral translation with 76 camera frames. A
# differential-drive base cannot move sideways, so the camera pans 90 degrees
# left and the base drives straight: the camera translates along its own x.
name: seed_lab_lateral
description: Camera panned left, base drives 3.75 m along the room, one frame every 5 cm (76 frames).
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 60
start: {x_m: 1.4, y_m: 3.4, yaw_deg: 0}
drive:
  speed_mps: 0.2
  waypoints: [[5.3, 3.4]]
sensors:
  camera: {capture_every_m: 0.05, max_frames: 76, pan_deg: 90, save_frames: true}
criteria:
  - {metric: camera_frames, op: "==", threshold: 76}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: recon_fallbacks, op: "==", threshold: 0}
  # Guards just above the measured 0.42 % / 0.30 % / 1.52 cm / 99.2 % with
  # coloured GICP (geometric: 5.8 % / 3.2 % / 3.6 cm / 87 %).
  - {metric: recon_sequential_drift_pct, op: "<=", threshold: 0.55}
  - {metric: recon_refined_drift_pct, op: "<=", threshold: 0.4}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.017}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.97}
  - {metric: recon_colour_diff_after, op: "<", threshold: 4}
# The paper's frame-to-frame registration, then multi-view refinement.
reconstruction:
  enabled: true
  # Along one flat, postered wall only the texture sees the slide: coloured
  # GICP (off by default in reconstructions; 0.9 gave 2.1 % / 1.0 %).
  colour_weight: 0.99
  target: previous
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
