# Benchmark (tools/bench_reconstruction.sh): the drive of scenarios/ with every registration
# method side by side, frame to frame, with and without the paper's remedy.
# Colour-ICP paper, drive 1: lateral translation with 76 camera frames. A
# differential-drive base cannot move sideways, so the camera pans 90 degrees
# left and the base drives straight: the camera translates along its own x.
name: seed_lab_lateral_methods
description: Camera panned left, base drives 3.75 m along the room, one frame every 5 cm (76 frames).
world: ../../worlds/seed_lab.sdf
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
  - {metric: recon_sequential_drift_pct, op: "<=", threshold: 7}
  - {metric: recon_refined_drift_pct, op: "<=", threshold: 5}
  - {metric: recon_completeness_2cm, op: ">=", threshold: 0.8}
  - {metric: recon_colour_diff_after, op: "<", threshold: 4}
# The paper's frame-to-frame registration, then multi-view refinement.
reconstruction:
  enabled: true
  target: previous
  compare_methods: [fast, color_icp, gicp]
  compare_reregister_every: 5   # the paper's remedy: every 5th frame again against the frame 5 back
  cluster_filter: false  # the simulator makes no reflection artefacts; 0.2 s a scan saved
