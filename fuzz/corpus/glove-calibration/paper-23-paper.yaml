# Glove calibration: theta_deg = offset_deg + sum(gain_deg_per_raw * raw) per sensed joint
format: haptic-explorer-glove-calibration 1
profile: paper-23
method: paper
date_utc: 2026-12-13T12:09:58Z
raw_data_fnv1a64: 2dd4a795fa7eb4be
poses: [fingers_radial, fist, flat, hook, point, spread, table, thumb_in, wrist_flexed, wrist_ulnar]
joints:
  wrist_flexion: {offset_deg: -102.521613833, gain_deg_per_raw: {wrist_flexion: 0.80051232789}, heldout_rms_deg: 6.321}
  wrist_deviation: {offset_deg: -39.131633103, gain_deg_per_raw: {wrist_deviation: 0.183742466559}, heldout_rms_deg: 5.887}
  index_mcp_abduction: {offset_deg: -30.5196920343, gain_deg_per_raw: {index_abduction: 0.22209061297}, heldout_rms_deg: 9.684}
  index_mcp_flexion: {offset_deg: -39.2656639867, gain_deg_per_raw: {index_mcp: 0.589132242861}, heldout_rms_deg: 4.829}
  index_pip: {offset_deg: -39.7819179665, gain_deg_per_raw: {index_pip: 0.722125938764}, heldout_rms_deg: 5.002}
  index_dip: {offset_deg: -24.7511727514, gain_deg_per_raw: {index_dip: 0.662859473792}, heldout_rms_deg: 3.907}
  middle_mcp_abduction: {offset_deg: -17.2620707135, gain_deg_per_raw: {middle_abduction: 0.190089975922}, heldout_rms_deg: 9.851}
  middle_mcp_flexion: {offset_deg: -53.8375433383, gain_deg_per_raw: {middle_mcp: 0.842000990589}, heldout_rms_deg: 5.279}
  middle_pip: {offset_deg: -15.59751016, gain_deg_per_raw: {middle_pip: 0.514429754617}, heldout_rms_deg: 4.501}
  middle_dip: {offset_deg: -32.7386963507, gain_deg_per_raw: {middle_dip: 0.745926095938}, heldout_rms_deg: 3.673}
  ring_mcp_abduction: {offset_deg: -29.3336306869, gain_deg_per_raw: {ring_abduction: 0.267618198037}, heldout_rms_deg: 13.941}
  ring_mcp_flexion: {offset_deg: -46.1607967287, gain_deg_per_raw: {ring_mcp: 0.560612056457}, heldout_rms_deg: 9.07}
  ring_pip: {offset_deg: -47.4365652206, gain_deg_per_raw: {ring_pip: 0.744102983853}, heldout_rms_deg: 6.702}
  ring_dip: {offset_deg: -41.412483527, gain_deg_per_raw: {ring_dip: 0.778722894453}, heldout_rms_deg: 5.856}
  little_cmc: {offset_deg: -6.42932345486, gain_deg_per_raw: {palm_arch: 0.155975823747}, heldout_rms_deg: 5.642}
  little_mcp_abduction: {offset_deg: -29.3468468468, gain_deg_per_raw: {little_abduction: 0.20475020475}, heldout_rms_deg: 6.811}
  little_mcp_flexion: {offset_deg: -54.6730632552, gain_deg_per_raw: {little_mcp: 0.671246939904}, heldout_rms_deg: 3.178}
  little_pip: {offset_deg: -30.8848767763, gain_deg_per_raw: {little_pip: 0.686483146839}, heldout_rms_deg: 4.187}
  little_dip: {offset_deg: -29.706287683, gain_deg_per_raw: {little_dip: 0.559862187769}, heldout_rms_deg: 6.767}
  thumb_cmc_flexion: {offset_deg: -16.5120542162, gain_deg_per_raw: {thumb_cmc_flexion: 0.277746917009}, heldout_rms_deg: 7.537}
  thumb_cmc_abduction: {offset_deg: -11.3906289151, gain_deg_per_raw: {thumb_cmc_abduction: 0.12528188424}, heldout_rms_deg: 7.278}
  thumb_mcp_flexion: {offset_deg: -39.7868290826, gain_deg_per_raw: {thumb_mcp: 0.57099352874}, heldout_rms_deg: 8.35}
  thumb_ip: {offset_deg: -29.0330863473, gain_deg_per_raw: {thumb_ip: 0.366810945639}, heldout_rms_deg: 5.938}
