# Glove profile: CyberGlove, 18 sensors: two flexion sensors per finger (no DIP), four abduction sensors, thumb rotation, palm arch, wrist flexion and abduction
# Joint angles follow the sensors as listed under 'joints'; angles in degrees.
format: haptic-explorer-glove-profile 1
name: cyberglove-18
description: "CyberGlove, 18 sensors: two flexion sensors per finger (no DIP), four abduction sensors, thumb rotation, palm arch, wrist flexion and abduction"
resolution_bits: 8
sensor_count: 18
sensors:
  - {name: thumb_rotation, raw_min: 1, raw_max: 254}
  - {name: thumb_mpj, raw_min: 1, raw_max: 254}
  - {name: thumb_ij, raw_min: 1, raw_max: 254}
  - {name: thumb_abduction, raw_min: 1, raw_max: 254}
  - {name: index_mpj, raw_min: 1, raw_max: 254}
  - {name: index_pij, raw_min: 1, raw_max: 254}
  - {name: middle_mpj, raw_min: 1, raw_max: 254}
  - {name: middle_pij, raw_min: 1, raw_max: 254}
  - {name: middle_index_abduction, raw_min: 1, raw_max: 254}
  - {name: ring_mpj, raw_min: 1, raw_max: 254}
  - {name: ring_pij, raw_min: 1, raw_max: 254}
  - {name: ring_middle_abduction, raw_min: 1, raw_max: 254}
  - {name: pinky_mpj, raw_min: 1, raw_max: 254}
  - {name: pinky_pij, raw_min: 1, raw_max: 254}
  - {name: pinky_ring_abduction, raw_min: 1, raw_max: 254}
  - {name: palm_arch, raw_min: 1, raw_max: 254}
  - {name: wrist_flexion, raw_min: 1, raw_max: 254}
  - {name: wrist_abduction, raw_min: 1, raw_max: 254}
switches: {thumb: switch_thumb, index: switch_index, middle: switch_middle, ring: switch_ring, little: switch_little}
joints:
  wrist_flexion: {sensor: wrist_flexion}
  wrist_deviation: {sensor: wrist_abduction}
  index_mcp_abduction: {sensor: middle_index_abduction}
  index_mcp_flexion: {sensor: index_mpj}
  index_pip: {sensor: index_pij}
  index_dip: {follows: index_pip, ratio: 0.67}   # no DIP sensor: DIP ~ 2/3 PIP
  middle_mcp_abduction: {fixed_deg: 0}   # the reference finger for the abduction sensors
  middle_mcp_flexion: {sensor: middle_mpj}
  middle_pip: {sensor: middle_pij}
  middle_dip: {follows: middle_pip, ratio: 0.67}   # no DIP sensor: DIP ~ 2/3 PIP
  ring_mcp_abduction: {sensor: ring_middle_abduction}
  ring_mcp_flexion: {sensor: ring_mpj}
  ring_pip: {sensor: ring_pij}
  ring_dip: {follows: ring_pip, ratio: 0.67}   # no DIP sensor: DIP ~ 2/3 PIP
  little_mcp_abduction: {sensor: pinky_ring_abduction}
  little_mcp_flexion: {sensor: pinky_mpj}
  little_pip: {sensor: pinky_pij}
  little_dip: {follows: little_pip, ratio: 0.67}   # no DIP sensor: DIP ~ 2/3 PIP
  little_cmc: {sensor: palm_arch}
  ring_cmc: {follows: little_cmc, ratio: 0.5}
  thumb_cmc_flexion: {sensor: thumb_rotation}
  thumb_cmc_abduction: {sensor: thumb_abduction}
  thumb_cmc_rotation: {follows: thumb_cmc_flexion, ratio: 0.5}   # the constrained axial DoF, unsensed
  thumb_mcp_flexion: {sensor: thumb_mpj}
  thumb_mcp_abduction: {fixed_deg: 0}
  thumb_ip: {sensor: thumb_ij}
