// SPDX-License-Identifier: MIT
/// @file The touch-calibration sheet: a printed page with numbered dots at known positions to
/// touch, and ArUco markers from which the stereo rig finds where the page lies. Its spec is
/// a YAML (models/sheets/*.yaml, docs/calibration-sheet.md); the page prints at 1:1 from
/// calibrationSheetSvg(), and calibrationSheetImage() is the same page as pixels.
///
/// The sheet's frame: origin at the page's lower left corner, x along its width, y along its
/// height, z up out of the paper; every position of the spec is in it.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/transform.h"
#include "vision/frame_source.h"
#include "vision/stereo_rig.h"  // Vector2

namespace hx::vision {

struct SheetMarker {
  int id = 0;
  Vector2 centre_m = Vector2::Zero();  ///< of its square, sheet frame
};

struct CalibrationSheet {
  std::string name;
  double width_m = 0.210, height_m = 0.297;
  std::string dictionary = "DICT_4X4_50";  ///< OpenCV's name of the markers' ArUco dictionary
  double marker_size_m = 0.030;            ///< the square's edge, its black border included
  std::vector<SheetMarker> markers;
  double dot_diameter_m = 0.006;
  std::vector<Vector2> dots_m;  ///< dot n (from 1) is dots_m[n - 1], sheet frame

  /// Dot `number` (from 1) on the page, z = 0. @throws std::out_of_range for another number.
  Vector3 dot(int number) const;
  /// A marker's four corners in the sheet frame, in OpenCV's order (top left, top right,
  /// bottom right, bottom left as the page is read: top is +y).
  std::vector<Vector3> markerCorners(const SheetMarker& marker) const;
};

/// Reads a sheet spec. @throws hx::FileError naming the file, the line and what was expected:
/// a malformed value, or a sheet that contradicts itself (a marker or a dot off the page,
/// overlapping another or a marker, a marker id twice or not in its dictionary, fewer than two
/// markers, fewer than four dots or all of them on one line).
CalibrationSheet readCalibrationSheet(const std::filesystem::path& file);
/// The shipped sheet of that name (a4) or a path to a spec.
std::filesystem::path calibrationSheetPath(const std::string& name_or_file);

/// The sheet as the stereo rig sees it.
struct SheetSighting {
  Transform3 T_left_sheet = Transform3::Identity();
  std::vector<int> markers;  ///< the ids both cameras saw, ascending
  double rms_m = 0.0;        ///< of the triangulated corners about the fitted page
};
/// Where the sheet lies in the left camera's frame: the corners of the markers both images
/// show, triangulated and fitted with the page's (least squares, rigid). Nothing when no
/// marker is in both images. Images: 8-bit BGR or grey.
std::optional<SheetSighting> findSheet(const CalibrationSheet& sheet, const StereoRig& rig,
                                       const cv::Mat& left, const cv::Mat& right);

/// The table's frame found on the sheet lying on it: where the rig stands in the sheet's frame.
struct SheetWorld {
  Transform3 T_world_left = Transform3::Identity();
  int sightings = 0;    ///< the frames it is the mean of; 0: the sheet was not found
  int frames_read = 0;  ///< before it was found, or in vain
  double rms_m = 0.0;   ///< the worst sighting's corners about the fitted page
};
/// The mean of the sheet's poses (findSheet()) in the first frames in which both cameras see at
/// least two of its markers, up to `sightings` of them among the first `max_frames` frames (a
/// live source is given as long as those frames would take, and some seconds more).
SheetWorld findSheetWorld(const CalibrationSheet& sheet, const StereoRig& rig, StereoSource& cameras,
                          int sightings = 10, int max_frames = 90);

/// The page as SVG in millimetres (printers keep the size), with a 100 mm scale bar.
std::string calibrationSheetSvg(const CalibrationSheet& sheet);
/// The page as an 8-bit grey image at `pixels_per_mm`, row 0 at the top (+y) edge.
cv::Mat calibrationSheetImage(const CalibrationSheet& sheet, double pixels_per_mm);

}  // namespace hx::vision
