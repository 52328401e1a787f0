# Glove profile: The paper's 23-sensor glove (reconstruction): flexion and abduction of every finger joint, four thumb sensors, palm arch, two wrist sensors
# Joint angles follow the sensors as listed under 'joints'; angles in degrees.
format: haptic-explorer-glove-profile 1
name: paper-23
description: "The paper's 23-sensor glove (reconstruction): flexion and abduction of every finger joint, four thumb sensors, palm arch, two wrist sensors"
resolution_bits: 8
sensor_count: 23
sensors:
  - {name: thumb_cmc_flexion, raw_min: 0, raw_max: 255}
  - {name: thumb_cmc_abduction, raw_min: 0, raw_max: 255}
  - {name: thumb_mcp, raw_min: 0, raw_max: 255}
  - {name: thumb_ip, raw_min: 0, raw_max: 255}
  - {name: index_mcp, raw_min: 0, raw_max: 255}
  - {name: index_pip, raw_min: 0, raw_max: 255}
  - {name: index_dip, raw_min: 0, raw_max: 255}
  - {name: index_abduction, raw_min: 0, raw_max: 255}
  - {name: middle_mcp, raw_min: 0, raw_max: 255}
  - {name: middle_pip, raw_min: 0, raw_max: 255}
  - {name: middle_dip, raw_min: 0, raw_max: 255}
  - {name: middle_abduction, raw_min: 0, raw_max: 255}
  - {name: ring_mcp, raw_min: 0, raw_max: 255}
  - {name: ring_pip, raw_min: 0, raw_max: 255}
  - {name: ring_dip, raw_min: 0, raw_max: 255}
  - {name: ring_abduction, raw_min: 0, raw_max: 255}
  - {name: little_mcp, raw_min: 0, raw_max: 255}
  - {name: little_pip, raw_min: 0, raw_max: 255}
  - {name: little_dip, raw_min: 0, raw_max: 255}
  - {name: little_abduction, raw_min: 0, raw_max: 255}
  - {name: palm_arch, raw_min: 0, raw_max: 255}
  - {name: wrist_flexion, raw_min: 0, raw_max: 255}
  - {name: wrist_deviation, raw_min: 0, raw_max: 255}
switches: {thumb: switch_thumb, index: switch_index, middle: switch_middle, ring: switch_ring, little: switch_little}
joints:
  wrist_flexion: {sensor: wrist_flexion}
  wrist_deviation: {sensor: wrist_deviation}
  index_mcp_abduction: {sensor: index_abduction}
  index_mcp_flexion: {sensor: index_mcp}
  index_pip: {sensor: index_pip}
  index_dip: {sensor: index_dip}
  middle_mcp_abduction: {sensor: middle_abduction}
  middle_mcp_flexion: {sensor: middle_mcp}
  middle_pip: {sensor: middle_pip}
  middle_dip: {sensor: middle_dip}
  ring_mcp_abduction: {sensor: ring_abduction}
  ring_mcp_flexion: {sensor: ring_mcp}
  ring_pip: {sensor: ring_pip}
  ring_dip: {sensor: ring_dip}
  little_mcp_abduction: {sensor: little_abduction}
  little_mcp_flexion: {sensor: little_mcp}
  little_pip: {sensor: little_pip}
  little_dip: {sensor: little_dip}
  little_cmc: {sensor: palm_arch}
  ring_cmc: {follows: little_cmc, ratio: 0.5}
  thumb_cmc_flexion: {sensor: thumb_cmc_flexion}
  thumb_cmc_abduction: {sensor: thumb_cmc_abduction}
  thumb_cmc_rotation: {follows: thumb_cmc_flexion, ratio: 0.5}   # the constrained axial DoF, unsensed
  thumb_mcp_flexion: {sensor: thumb_mcp}
  thumb_mcp_abduction: {fixed_deg: 0}
  thumb_ip: {sensor: thumb_ip}
