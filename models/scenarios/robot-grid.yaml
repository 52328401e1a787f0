# Exploration scenario (docs/scenarios.md). Lengths in mm, angles in degrees.
format: haptic-explorer-scenario 1
name: robot-grid
description: "A robot hand (models/hands/five-finger-robot.urdf, encoders of 0.1 deg) traces the eight lines of a printed 3 x 3 grid of 160 mm in 2 min, the band on its wrist tracked by the cameras"
duration_s: 120
seed: 1
object:
  kind: contour
  shape: grid
  bounding_box_mm: 160
  pose: {x_mm: 0, y_mm: 0, yaw_deg: 0}   # on the table, world z up
rig:                        # the left camera; the right one is baseline_mm to its right
  position_mm: [0, -550, 500]
  look_at_mm: [0, 0, 60]
  baseline_mm: 120
  focal_px: 700               # 640 x 480 images
band: wristband/band.yaml     # relative to models/
hand: {urdf: hands/five-finger-robot.urdf}  # relative to models/; its fingertips in the .tips.yaml beside it
wrist: band                 # the band on the robot's wrist, tracked; or given: the arm's forward kinematics
encoders: {step_deg: 0.1}
calibration: {method: touch, touches: 30}  # the arm touches the sheet's dots first: its band's mount from them (best method)
operator:
  hover_mm: 15                # fingertip height between strokes
  transition_s: 1.2           # lift, move to the next stroke, lower
noise: {profile: lab}        # a current setup: 30 Hz cameras, image noise sd 2.5 (docs/scenarios.md)
