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
