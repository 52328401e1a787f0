# The touch-calibration sheet on A4, printed at 100 % (docs/calibration-sheet.md). Its frame:
# the origin at the page's lower left corner as it lies in front of the cameras, x along the
# short edge, y along the long one (away from the cameras), z up out of the paper; millimetres.
format: haptic-explorer-sheet 1
name: a4
page_mm: [210, 297]
markers:
  dictionary: DICT_4X4_50     # OpenCV's ArUco dictionary the markers are from
  size_mm: 40                 # the black square's edge, border included
  placed:                     # each marker's id and the centre of its square
    - {id: 0, at_mm: [28, 28]}
    - {id: 1, at_mm: [182, 28]}
    - {id: 2, at_mm: [28, 269]}
    - {id: 3, at_mm: [182, 269]}
dots:
  diameter_mm: 6
  at_mm:                      # numbered from 1 in this order: dot 1 is the first
    - [65, 60]
    - [105, 60]
    - [145, 60]
    - [45, 105]
    - [85, 105]
    - [125, 105]
    - [165, 105]
    - [65, 150]
    - [105, 150]
    - [145, 150]
    - [45, 195]
    - [85, 195]
    - [125, 195]
    - [165, 195]
    - [65, 240]
    - [105, 240]
    - [145, 240]
