# Hand calibration by touch: T_world_tip = T_world_band * band_to_wrist * T_wrist_tip(bones, glove)
format: haptic-explorer-hand-calibration 1
date_utc: 2026-12-17T19:34:13Z
source: "simulation: triangle (seed 1)"
touches_fnv1a64: 6493b98e251b3d23
hand: {length_mm: 190, breadth_mm: 85}
touches: 57
iterations: 5
residual_mm: 2.35
residual_before_mm: 25.076
heldout_residual_mm: 2.808
calibrated_fingers: [thumb, index, middle, ring, little]
unobserved:
  - "the little finger was only touched flat: touch a dot with it curled"
band_to_wrist:  # the wrist in the band's frame
  translation_mm: [49.927, 0.852, 2.69]
  rotation_vector_deg:  # axis times angle
    [-47.088, 6.848, 5.432]
bone_scales:  # frames whose offset from their parent is not the model's
  index_metacarpal: 0.989497339
  index_mcp_abduction: 0.953063437
  index_pip: 0.941817168
  index_dip: 0.970731415
  index_tip: 0.987435093
  middle_metacarpal: 0.996365783
  middle_mcp_abduction: 0.98117279
  middle_pip: 0.928678448
  middle_dip: 0.946761273
  middle_tip: 0.966551383
  ring_cmc: 0.997673591
  ring_mcp_abduction: 0.978375664
  ring_pip: 1.00153077
  ring_dip: 0.981259043
  ring_tip: 0.98611667
  little_cmc: 1.02265957
  little_mcp_abduction: 1.04777373
  little_pip: 1.02855742
  little_dip: 1.01691813
  little_tip: 1.01434714
  thumb_cmc_flexion: 1.0019598
  thumb_mcp_flexion: 1.00710796
  thumb_ip: 1.01851822
  thumb_tip: 1.01836343
uncertainties:
  - {parameter: band x, sd: 1.595, unit: mm}
  - {parameter: band y, sd: 2.262, unit: mm}
  - {parameter: band z, sd: 2.24, unit: mm}
  - {parameter: band rotation x, sd: 0.481, unit: deg}
  - {parameter: band rotation y, sd: 1.511, unit: deg}
  - {parameter: band rotation z, sd: 1.688, unit: deg}
  - {parameter: index_metacarpal bone, sd: 5.922, unit: "%"}
  - {parameter: index_mcp_abduction bone, sd: 3.483, unit: "%"}
  - {parameter: index_pip bone, sd: 4.486, unit: "%"}
  - {parameter: index_dip bone, sd: 5.577, unit: "%"}
  - {parameter: index_tip bone, sd: 5.84, unit: "%"}
  - {parameter: middle_metacarpal bone, sd: 5.932, unit: "%"}
  - {parameter: middle_mcp_abduction bone, sd: 3.776, unit: "%"}
  - {parameter: middle_pip bone, sd: 4.517, unit: "%"}
  - {parameter: middle_dip bone, sd: 5.386, unit: "%"}
  - {parameter: middle_tip bone, sd: 5.792, unit: "%"}
  - {parameter: ring_cmc bone, sd: 5.882, unit: "%"}
  - {parameter: ring_mcp_abduction bone, sd: 4.119, unit: "%"}
  - {parameter: ring_pip bone, sd: 4.658, unit: "%"}
  - {parameter: ring_dip bone, sd: 5.444, unit: "%"}
  - {parameter: ring_tip bone, sd: 5.805, unit: "%"}
  - {parameter: little_cmc bone, sd: 5.759, unit: "%"}
  - {parameter: little_mcp_abduction bone, sd: 4.376, unit: "%"}
  - {parameter: little_pip bone, sd: 4.912, unit: "%"}
  - {parameter: little_dip bone, sd: 5.697, unit: "%"}
  - {parameter: little_tip bone, sd: 5.899, unit: "%"}
  - {parameter: thumb_cmc_flexion bone, sd: 5.72, unit: "%"}
  - {parameter: thumb_mcp_flexion bone, sd: 4.557, unit: "%"}
  - {parameter: thumb_ip bone, sd: 5.021, unit: "%"}
  - {parameter: thumb_tip bone, sd: 5.6, unit: "%"}
residuals:
  - {touch: "dot 3, index", finger: index, before_mm: 31.763, after_mm: 2.775, heldout_mm: 2.76}
  - {touch: "dot 11, index", finger: index, before_mm: 32.579, after_mm: 2.192, heldout_mm: 2.246}
  - {touch: "dot 5, index", finger: index, before_mm: 29.955, after_mm: 1.66, heldout_mm: 1.775}
  - {touch: "dot 9, middle", finger: middle, before_mm: 17.226, after_mm: 3.167, heldout_mm: 4.587}
  - {touch: "dot 15, middle", finger: middle, before_mm: 12.157, after_mm: 2.037, heldout_mm: 2.04}
  - {touch: "the table, middle", finger: middle, before_mm: 5.897, after_mm: 1.038, heldout_mm: 1.04}
  - {touch: "dot 13, thumb", finger: thumb, before_mm: 12.454, after_mm: 2.334, heldout_mm: 3.074}
  - {touch: "dot 7, thumb", finger: thumb, before_mm: 14.828, after_mm: 2.441, heldout_mm: 2.652}
  - {touch: "dot 8, little", finger: little, before_mm: 18.95, after_mm: 1.962, heldout_mm: 2.504}
  - {touch: "dot 4, little", finger: little, before_mm: 19.88, after_mm: 1.701, heldout_mm: 1.78}
  - {touch: "the table, little", finger: little, before_mm: 8.339, after_mm: 0.864, heldout_mm: 0.863}
  - {touch: "dot 14, ring", finger: ring, before_mm: 46.552, after_mm: 3.235, heldout_mm: 5.144}
  - {touch: "dot 12, ring", finger: ring, before_mm: 38.026, after_mm: 2.098, heldout_mm: 2.07}
  - {touch: "dot 6, ring", finger: ring, before_mm: 30.834, after_mm: 2.556, heldout_mm: 3.481}
  - {touch: "dot 16, little", finger: little, before_mm: 18.101, after_mm: 2.326, heldout_mm: 2.869}
  - {touch: "dot 17, little", finger: little, before_mm: 21.581, after_mm: 2.378, heldout_mm: 2.527}
  - {touch: "the table, little", finger: little, before_mm: 7.657, after_mm: 0.51, heldout_mm: 0.509}
  - {touch: "dot 17, thumb", finger: thumb, before_mm: 19.603, after_mm: 3.009, heldout_mm: 4.024}
  - {touch: "dot 8, thumb", finger: thumb, before_mm: 16.821, after_mm: 2.327, heldout_mm: 2.712}
  - {touch: "dot 12, thumb", finger: thumb, before_mm: 12.158, after_mm: 2.147, heldout_mm: 4.039}
  - {touch: "dot 15, middle", finger: middle, before_mm: 16.536, after_mm: 3.148, heldout_mm: 3.615}
  - {touch: "dot 13, middle", finger: middle, before_mm: 13.081, after_mm: 3.378, heldout_mm: 4.463}
  - {touch: "the table, middle", finger: middle, before_mm: 6.245, after_mm: 1.498, heldout_mm: 1.418}
  - {touch: "dot 11, index", finger: index, before_mm: 25.447, after_mm: 1.997, heldout_mm: 2.956}
  - {touch: "dot 6, index", finger: index, before_mm: 31.892, after_mm: 2.297, heldout_mm: 2.663}
  - {touch: "dot 5, index", finger: index, before_mm: 32.668, after_mm: 2.274, heldout_mm: 2.448}
  - {touch: "dot 10, ring", finger: ring, before_mm: 41.736, after_mm: 2.92, heldout_mm: 3.111}
  - {touch: "dot 16, ring", finger: ring, before_mm: 36.433, after_mm: 2.578, heldout_mm: 2.569}
  - {touch: "the table, ring", finger: ring, before_mm: 7.851, after_mm: 1.41, heldout_mm: 2.204}
  - {touch: "dot 1, index", finger: index, before_mm: 34.83, after_mm: 1.865, heldout_mm: 3.313}
  - {touch: "dot 2, index", finger: index, before_mm: 30.835, after_mm: 2.034, heldout_mm: 2.072}
  - {touch: "dot 14, index", finger: index, before_mm: 27.217, after_mm: 2.466, heldout_mm: 2.596}
  - {touch: "dot 9, little", finger: little, before_mm: 20.889, after_mm: 2.084, heldout_mm: 2.401}
  - {touch: "dot 8, little", finger: little, before_mm: 21.801, after_mm: 1.804, heldout_mm: 1.991}
  - {touch: "the table, little", finger: little, before_mm: 5.3, after_mm: 0.942, heldout_mm: 0.944}
  - {touch: "dot 11, thumb", finger: thumb, before_mm: 15.635, after_mm: 2.827, heldout_mm: 4.268}
  - {touch: "dot 10, thumb", finger: thumb, before_mm: 14.08, after_mm: 2.205, heldout_mm: 2.889}
  - {touch: "dot 5, thumb", finger: thumb, before_mm: 15.251, after_mm: 1.655, heldout_mm: 2.188}
  - {touch: "dot 17, middle", finger: middle, before_mm: 15.085, after_mm: 2.353, heldout_mm: 2.324}
  - {touch: "dot 7, middle", finger: middle, before_mm: 11.084, after_mm: 3.251, heldout_mm: 4.029}
  - {touch: "the table, middle", finger: middle, before_mm: 8.571, after_mm: 1.459, heldout_mm: 1.942}
  - {touch: "dot 9, ring", finger: ring, before_mm: 35.278, after_mm: 2.56, heldout_mm: 2.85}
  - {touch: "dot 2, ring", finger: ring, before_mm: 40.885, after_mm: 2.813, heldout_mm: 3.053}
  - {touch: "dot 13, ring", finger: ring, before_mm: 44.763, after_mm: 2.596, heldout_mm: 2.855}
  - {touch: "dot 4, index", finger: index, before_mm: 28.674, after_mm: 2.071, heldout_mm: 2.082}
  - {touch: "dot 14, index", finger: index, before_mm: 29.212, after_mm: 1.931, heldout_mm: 2.074}
  - {touch: "the table, index", finger: index, before_mm: 7.541, after_mm: 1.368, heldout_mm: 1.347}
  - {touch: "dot 6, ring", finger: ring, before_mm: 47.577, after_mm: 2.878, heldout_mm: 3.11}
  - {touch: "dot 1, ring", finger: ring, before_mm: 41.867, after_mm: 2.378, heldout_mm: 3.1}
  - {touch: "dot 12, ring", finger: ring, before_mm: 36.137, after_mm: 2.226, heldout_mm: 2.443}
  - {touch: "dot 16, little", finger: little, before_mm: 20.92, after_mm: 3.48, heldout_mm: 3.667}
  - {touch: "dot 10, little", finger: little, before_mm: 20.945, after_mm: 3.071, heldout_mm: 3.051}
  - {touch: "the table, little", finger: little, before_mm: 3.044, after_mm: 0.539, heldout_mm: 0.552}
  - {touch: "dot 2, middle", finger: middle, before_mm: 15.136, after_mm: 3.41, heldout_mm: 3.408}
  - {touch: "dot 9, middle", finger: middle, before_mm: 12.627, after_mm: 2.414, heldout_mm: 2.52}
  - {touch: "dot 11, middle", finger: middle, before_mm: 13.285, after_mm: 3.013, heldout_mm: 3.031}
  - {touch: "dot 3, thumb", finger: thumb, before_mm: 15.851, after_mm: 2.016, heldout_mm: 2.038}
glove:
  format: haptic-explorer-glove-calibration 1
  profile: paper-23
  method: best
  date_utc: 2026-12-17T19:34:08Z
  raw_data_fnv1a64: d8408fda50c547af
  poses: [fingers_radial, fist, flat, hook, point, spread, table, thumb_in, wrist_flexed, wrist_ulnar]
  joints:
    wrist_flexion: {offset_deg: -123.03291674, gain_deg_per_raw: {wrist_flexion: 0.842480692246}, heldout_rms_deg: 3.496}
    wrist_deviation: {offset_deg: -40.7310263253, gain_deg_per_raw: {wrist_deviation: 0.223579751509}, heldout_rms_deg: 7.648}
    index_mcp_abduction: {offset_deg: -12.9382309889, gain_deg_per_raw: {index_mcp: -0.023843592779, index_abduction: 0.192842414793, middle_mcp: -0.0928802022127}, heldout_rms_deg: 5.711}
    index_mcp_flexion: {offset_deg: -35.8845356958, gain_deg_per_raw: {index_mcp: 0.593040027619}, heldout_rms_deg: 4.255}
    index_pip: {offset_deg: -33.180330781, gain_deg_per_raw: {index_pip: 0.689689258348}, heldout_rms_deg: 2.87}
    index_dip: {offset_deg: -27.8108872692, gain_deg_per_raw: {index_dip: 0.669309310038}, heldout_rms_deg: 4.231}
    middle_mcp_abduction: {offset_deg: -36.2055050837, gain_deg_per_raw: {index_mcp: 0.0423500844747, middle_mcp: -0.0734346230204, middle_abduction: 0.255304208566, ring_mcp: -0.00624831151727}, heldout_rms_deg: 4.313}
    middle_mcp_flexion: {offset_deg: -49.0969845123, gain_deg_per_raw: {middle_mcp: 0.810844528859}, heldout_rms_deg: 3.118}
    middle_pip: {offset_deg: -18.8395590516, gain_deg_per_raw: {middle_pip: 0.570656260776}, heldout_rms_deg: 4.549}
    middle_dip: {offset_deg: -24.2032534975, gain_deg_per_raw: {middle_dip: 0.67821672241}, heldout_rms_deg: 3.37}
    ring_mcp_abduction: {offset_deg: -9.27565264018, gain_deg_per_raw: {middle_mcp: -0.0889706341065, ring_mcp: 0.0162165043336, ring_abduction: 0.189043174663, little_mcp: -0.0259799091}, heldout_rms_deg: 5.191}
    ring_mcp_flexion: {offset_deg: -43.3147836487, gain_deg_per_raw: {ring_mcp: 0.506123757565}, heldout_rms_deg: 4.467}
    ring_pip: {offset_deg: -35.8320637546, gain_deg_per_raw: {ring_pip: 0.656369998954}, heldout_rms_deg: 3.499}
    ring_dip: {offset_deg: -44.3093227371, gain_deg_per_raw: {ring_dip: 0.829539017011}, heldout_rms_deg: 1.952}
    little_cmc: {offset_deg: -7.12289890993, gain_deg_per_raw: {palm_arch: 0.153037562016}, heldout_rms_deg: 3.368}
    little_mcp_abduction: {offset_deg: -29.9221485533, gain_deg_per_raw: {little_abduction: 0.216975774223}, heldout_rms_deg: 5.703}
    little_mcp_flexion: {offset_deg: -48.2060385151, gain_deg_per_raw: {little_mcp: 0.634166318349}, heldout_rms_deg: 3.466}
    little_pip: {offset_deg: -31.6941811428, gain_deg_per_raw: {little_pip: 0.680281994543}, heldout_rms_deg: 3.759}
    little_dip: {offset_deg: -25.6753806479, gain_deg_per_raw: {little_dip: 0.547990772927}, heldout_rms_deg: 3.326}
    thumb_cmc_flexion: {offset_deg: -37.7529285807, gain_deg_per_raw: {thumb_cmc_flexion: 0.428732391494}, heldout_rms_deg: 3.572}
    thumb_cmc_abduction: {offset_deg: -30.4677365294, gain_deg_per_raw: {thumb_cmc_flexion: -0.0170192133284, thumb_cmc_abduction: 0.297146793495, index_mcp: -0.010105923215}, heldout_rms_deg: 5.127}
    thumb_mcp_flexion: {offset_deg: -29.2732845979, gain_deg_per_raw: {thumb_mcp: 0.434259378626}, heldout_rms_deg: 4.76}
    thumb_ip: {offset_deg: -30.4568756673, gain_deg_per_raw: {thumb_ip: 0.340354980775}, heldout_rms_deg: 6.988}
