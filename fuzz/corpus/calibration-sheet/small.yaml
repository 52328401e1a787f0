format: haptic-explorer-sheet 1
name: small
page_mm: [100, 80]
markers:
  dictionary: DICT_5X5_100
  size_mm: 20
  placed:
    - {id: 7, at_mm: [15, 15]}
    - {id: 9, at_mm: [85, 65]}
dots:
  diameter_mm: 4
  at_mm:
    - [40, 20]
    - [60, 20]
    - [40, 50]
    - [60, 50]
