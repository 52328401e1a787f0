# Joint data of hand.iv: axes (in each joint's frame), limits, fingertip sensor frames and reference configurations. Angles in degrees.
format: haptic-explorer-hand 1
inventor_file: hand.iv
root_frame: wrist
dimensions_mm: {length: 190, breadth: 85}
joints:
  - {name: wrist_flexion, axis: [0, 1, 0], min_deg: -70, max_deg: 80}
  - {name: wrist_deviation, axis: [0, 0, 1], min_deg: -30, max_deg: 20}
  - {name: index_mcp_abduction, axis: [0, 0, 1], min_deg: -20, max_deg: 20}
  - {name: index_mcp_flexion, axis: [0, 1, 0], min_deg: -20, max_deg: 90}
  - {name: index_pip, axis: [0, 1, 0], min_deg: 0, max_deg: 110}
  - {name: index_dip, axis: [0, 1, 0], min_deg: -5, max_deg: 90}
  - {name: middle_mcp_abduction, axis: [0, 0, 1], min_deg: -20, max_deg: 20}
  - {name: middle_mcp_flexion, axis: [0, 1, 0], min_deg: -20, max_deg: 90}
  - {name: middle_pip, axis: [0, 1, 0], min_deg: 0, max_deg: 110}
  - {name: middle_dip, axis: [0, 1, 0], min_deg: -5, max_deg: 90}
  - {name: ring_cmc, axis: [0, 1, 0], min_deg: 0, max_deg: 15}
  - {name: ring_mcp_abduction, axis: [0, 0, 1], min_deg: -20, max_deg: 20}
  - {name: ring_mcp_flexion, axis: [0, 1, 0], min_deg: -20, max_deg: 90}
  - {name: ring_pip, axis: [0, 1, 0], min_deg: 0, max_deg: 110}
  - {name: ring_dip, axis: [0, 1, 0], min_deg: -5, max_deg: 90}
  - {name: little_cmc, axis: [0, 1, 0], min_deg: 0, max_deg: 25}
  - {name: little_mcp_abduction, axis: [0, 0, 1], min_deg: -20, max_deg: 20}
  - {name: little_mcp_flexion, axis: [0, 1, 0], min_deg: -20, max_deg: 90}
  - {name: little_pip, axis: [0, 1, 0], min_deg: 0, max_deg: 110}
  - {name: little_dip, axis: [0, 1, 0], min_deg: -5, max_deg: 90}
  - {name: thumb_cmc_flexion, axis: [0, 1, 0], min_deg: -20, max_deg: 50}
  - {name: thumb_cmc_abduction, axis: [0, 0, 1], min_deg: -20, max_deg: 40}
  - {name: thumb_cmc_rotation, axis: [1, 0, 0], min_deg: -10, max_deg: 40}
  - {name: thumb_mcp_flexion, axis: [0, 1, 0], min_deg: -10, max_deg: 60}
  - {name: thumb_mcp_abduction, axis: [0, 0, 1], min_deg: -10, max_deg: 15}
  - {name: thumb_ip, axis: [0, 1, 0], min_deg: -15, max_deg: 80}
fingertips:
  thumb: thumb_tip
  index: index_tip
  middle: middle_tip
  ring: ring_tip
  little: little_tip
rest_pose: point
configurations:
  fingers_radial:
    index_mcp_abduction: 15
    middle_mcp_abduction: 15
    ring_mcp_abduction: 15
    little_mcp_abduction: 15
  fist:
    index_mcp_flexion: 85
    index_pip: 100
    index_dip: 65
    middle_mcp_flexion: 85
    middle_pip: 100
    middle_dip: 65
    ring_cmc: 8
    ring_mcp_flexion: 85
    ring_pip: 100
    ring_dip: 65
    little_cmc: 16
    little_mcp_flexion: 85
    little_pip: 100
    little_dip: 65
    thumb_cmc_flexion: 25
    thumb_cmc_abduction: 10
    thumb_cmc_rotation: 20
    thumb_mcp_flexion: 45
    thumb_ip: 50
  flat:
    {}
  hook:
    index_pip: 90
    index_dip: 60
    middle_pip: 90
    middle_dip: 60
    ring_pip: 90
    ring_dip: 60
    little_pip: 90
    little_dip: 60
  point:
    middle_mcp_flexion: 80
    middle_pip: 95
    middle_dip: 55
    ring_mcp_flexion: 80
    ring_pip: 95
    ring_dip: 55
    little_mcp_flexion: 80
    little_pip: 95
    little_dip: 55
    thumb_cmc_flexion: 35
    thumb_cmc_rotation: 17.5
    thumb_mcp_flexion: 30
    thumb_ip: 30
  spread:
    index_mcp_abduction: 15
    ring_mcp_abduction: -12
    little_mcp_abduction: -20
    thumb_cmc_abduction: 35
  table:
    index_mcp_flexion: 80
    middle_mcp_flexion: 80
    ring_cmc: 5
    ring_mcp_flexion: 80
    little_cmc: 10
    little_mcp_flexion: 80
  thumb_in:
    thumb_cmc_flexion: 45
    thumb_cmc_abduction: 20
    thumb_cmc_rotation: 22.5
    thumb_mcp_flexion: 40
    thumb_ip: 60
  wrist_flexed:
    wrist_flexion: 50
  wrist_ulnar:
    wrist_deviation: -25
