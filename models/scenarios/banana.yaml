# Exploration scenario (docs/scenarios.md). Lengths in mm, angles in degrees.
format: haptic-explorer-scenario 1
name: banana
description: "SGI's banana (Debian's inventor-data), 180 mm long, lying on the table, traced in five rings"
duration_s: 60
seed: 1
object:
  kind: model
  file: /usr/share/inventor/data/models/food/banana.iv
  size_mm: 180
  up: z                      # the file draws it standing along y: it lies on the table
  pose: {x_mm: 0, y_mm: 0, yaw_deg: 0}   # on the table, world z up
rig:                        # the left camera; the right one is baseline_mm to its right
  position_mm: [0, -550, 500]
  look_at_mm: [0, 0, 60]
  baseline_mm: 120
  focal_px: 700               # 640 x 480 images
band: wristband/band.yaml     # relative to models/
hand: {length_mm: 190, breadth_mm: 85}
person: {segment_sd_pct: 6, band_offset_sd_mm: 8, band_offset_sd_deg: 6, band_slip_mm_per_min: 1}  # not the model: docs/scenarios.md
calibration: {method: touch, touches: 60, closing_touches: 12}  # the best method: touches after the held poses, and after exploring (docs/calibration-by-touch.md)
glove: {profile: paper-23, noise_raw: 0.5}
operator:
  hover_mm: 15                # fingertip lift between strokes
  transition_s: 1.2           # lift, move to the next stroke, lower
  tremor_mm: 0.2
  fingers: [index, middle, ring, little, thumb]   # stroke by stroke, in turn
  calibration_hold_sd_deg: 4  # how closely the flat hand, fist ... match the model's
noise: {profile: lab}         # a current setup: 30 Hz cameras (docs/scenarios.md)
