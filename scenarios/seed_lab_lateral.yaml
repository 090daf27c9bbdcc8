# Colour-ICP paper, drive 1: lateral translation with 76 camera frames. A
# differential-drive base cannot move sideways, so the camera pans 90 degrees
# left and the base drives straight: the camera translates along its own x.
name: seed_lab_lateral
description: Camera panned left, base drives 3.75 m along the room, one frame every 5 cm (76 frames).
world: ../worlds/seed_lab.sdf
seed: 1
duration_s: 60
start: {x_m: 1.4, y_m: 3.4, yaw_deg: 0}
scripted_drive:
  speed_mps: 0.2
  waypoints: [[5.3, 3.4]]
sensors:
  camera: {capture_every_m: 0.05, max_frames: 76, pan_deg: 90, save_frames: true}
criteria:
  - {metric: camera_frames, op: "==", threshold: 76}
  - {metric: collisions, op: "==", threshold: 0}
  - {metric: drive_completed, op: "==", threshold: 1}
  - {metric: recon_fallbacks, op: "==", threshold: 0}
  # The issue's targets (measured 0.33 % / 0.21 %, RMS 2.7 mm, F 1 cm 0.996).
  - {metric: recon_sequential_drift_pct, op: "<=", threshold: 1.0}
  - {metric: recon_refined_drift_pct, op: "<=", threshold: 0.3}
  - {metric: recon_accuracy_rms_m, op: "<=", threshold: 0.005}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.99}
  - {metric: recon_fscore_1cm, op: ">=", threshold: 0.97}
  - {metric: recon_colour_diff_after, op: "<", threshold: 4}
# The paper's frame-to-frame registration, then multi-view refinement.
reconstruction:
  enabled: true
  # Along one flat, postered wall the texture sees the slide best: coloured
  # GICP (off by default in reconstructions). Since the depth smoothing spans
  # the disparity steps, geometry sees it too, by the posters' 2 cm relief:
  # geometric 0.40 % / 0.21 %, RMS 2.3 mm (before: 5.8 % / 3.2 %).
  colour_weight: 0.99
  target: previous
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
