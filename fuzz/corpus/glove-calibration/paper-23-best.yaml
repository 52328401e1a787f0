# Glove calibration: theta_deg = offset_deg + sum(gain_deg_per_raw * raw) per sensed joint
format: haptic-explorer-glove-calibration 1
profile: paper-23
method: best
date_utc: 2026-12-13T12:09:58Z
raw_data_fnv1a64: 2dd4a795fa7eb4be
poses: [fingers_radial, fist, flat, hook, point, spread, table, thumb_in, wrist_flexed, wrist_ulnar]
joints:
  wrist_flexion: {offset_deg: -105.902740314, gain_deg_per_raw: {wrist_flexion: 0.795372894052}, heldout_rms_deg: 3.932}
  wrist_deviation: {offset_deg: -36.3844090245, gain_deg_per_raw: {wrist_deviation: 0.191072692534}, heldout_rms_deg: 3.392}
  index_mcp_abduction: {offset_deg: -10.8193794721, gain_deg_per_raw: {index_mcp: -0.02638866982, index_abduction: 0.140195155017, middle_mcp: -0.0830198689711}, heldout_rms_deg: 3.731}
  index_mcp_flexion: {offset_deg: -39.2656639867, gain_deg_per_raw: {index_mcp: 0.589132242861}, heldout_rms_deg: 4.323}
  index_pip: {offset_deg: -35.7627010204, gain_deg_per_raw: {index_pip: 0.696596214862}, heldout_rms_deg: 4.083}
  index_dip: {offset_deg: -28.3088518316, gain_deg_per_raw: {index_dip: 0.68779550222}, heldout_rms_deg: 3.071}
  middle_mcp_abduction: {offset_deg: -14.5741172389, gain_deg_per_raw: {index_mcp: -0.010197424323, middle_mcp: -0.0240728668434, middle_abduction: 0.187147112887, ring_mcp: -0.0446630024396}, heldout_rms_deg: 2.979}
  middle_mcp_flexion: {offset_deg: -52.940636785, gain_deg_per_raw: {middle_mcp: 0.842463764285}, heldout_rms_deg: 4.698}
  middle_pip: {offset_deg: -15.59751016, gain_deg_per_raw: {middle_pip: 0.514429754617}, heldout_rms_deg: 4.029}
  middle_dip: {offset_deg: -30.647589589, gain_deg_per_raw: {middle_dip: 0.744531562318}, heldout_rms_deg: 2.703}
  ring_mcp_abduction: {offset_deg: -11.3791564951, gain_deg_per_raw: {middle_mcp: -0.0368444726409, ring_mcp: 0.00620872951355, ring_abduction: 0.177730960614, little_mcp: -0.0859518324133}, heldout_rms_deg: 4.445}
  ring_mcp_flexion: {offset_deg: -48.7124818086, gain_deg_per_raw: {ring_mcp: 0.554890301588}, heldout_rms_deg: 6.548}
  ring_pip: {offset_deg: -39.390645319, gain_deg_per_raw: {ring_pip: 0.71203532138}, heldout_rms_deg: 3.151}
  ring_dip: {offset_deg: -39.9985785681, gain_deg_per_raw: {ring_dip: 0.780435198185}, heldout_rms_deg: 4.804}
  little_cmc: {offset_deg: -7.77039079341, gain_deg_per_raw: {palm_arch: 0.14080340903}, heldout_rms_deg: 4.557}
  little_mcp_abduction: {offset_deg: -22.8111197634, gain_deg_per_raw: {ring_mcp: 0.16587775929, little_mcp: -0.278527681086, little_abduction: 0.219644504413}, heldout_rms_deg: 4.723}
  little_mcp_flexion: {offset_deg: -51.8179674681, gain_deg_per_raw: {little_mcp: 0.645044529553}, heldout_rms_deg: 2.775}
  little_pip: {offset_deg: -31.61900689, gain_deg_per_raw: {little_pip: 0.68467396127}, heldout_rms_deg: 3.627}
  little_dip: {offset_deg: -26.4210530083, gain_deg_per_raw: {little_dip: 0.561845734357}, heldout_rms_deg: 5.334}
  thumb_cmc_flexion: {offset_deg: -28.5858609736, gain_deg_per_raw: {thumb_cmc_flexion: 0.347902108704}, heldout_rms_deg: 5.209}
  thumb_cmc_abduction: {offset_deg: -13.5320818621, gain_deg_per_raw: {thumb_cmc_flexion: -0.0480872002314, thumb_cmc_abduction: 0.256932765734, index_mcp: -0.0711300365713}, heldout_rms_deg: 3.227}
  thumb_mcp_flexion: {offset_deg: -39.7868290826, gain_deg_per_raw: {thumb_mcp: 0.57099352874}, heldout_rms_deg: 7.473}
  thumb_ip: {offset_deg: -29.0330863473, gain_deg_per_raw: {thumb_ip: 0.366810945639}, heldout_rms_deg: 5.313}
