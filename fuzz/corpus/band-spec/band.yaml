# The marker wristband (PAPER-NOTES section 3). Band frame: origin at the centre of ring A,
# x along the band axis from ring A towards ring B, y towards the green marker (0 deg),
# z = x cross y; angles about x, from y towards z.
format: haptic-explorer-band 1
radius_mm: 40            # marker centres lie on a cylinder of this radius
ring_spacing_mm: 18      # ring B lies this far from ring A along the band axis
marker_size_mm: 10       # edge of the square markers
band_width_mm: 44        # the yellow band, centred between the rings
red_deg: { a: [30, 90, 150, 210, 270, 330], b: [0, 60, 120, 180, 240, 300] }
green: { ring: a, deg: 0 }
# HSV ranges of the segmentation: hue and tolerance in degrees (0-360), S and V in 0-255.
colours:
  yellow: { hue_deg: 55, hue_tolerance_deg: 14, s: [90, 255], v: [70, 255] }
  red:    { hue_deg: 0, hue_tolerance_deg: 14, s: [110, 255], v: [50, 255] }
  green:  { hue_deg: 130, hue_tolerance_deg: 25, s: [80, 255], v: [40, 255] }
