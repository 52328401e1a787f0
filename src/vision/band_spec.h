// SPDX-License-Identifier: MIT
/// @file The marker wristband: its geometry and colours, from a band spec file.
///
/// Band frame: origin at the centre of ring A; x along the band axis from ring A towards
/// ring B; y towards the green marker (0 deg); z = x cross y. Marker angles are measured
/// about x, from y towards z.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/transform.h"

namespace hx::vision {

enum class MarkerColour { kRed, kGreen };

/// One square marker: its centre and outward normal in the band frame (metres).
struct BandMarker {
  MarkerColour colour = MarkerColour::kRed;
  char ring = 'a';
  double angle_rad = 0.0;
  Vector3 p_band = Vector3::Zero();
  Vector3 n_band = Vector3::UnitY();
};

/// An HSV colour class as the paper segments it: a hue with a tolerance, and S and V ranges.
struct HsvRange {
  double hue_deg = 0.0;  ///< 0-360
  double hue_tolerance_deg = 10.0;
  int s_min = 0, s_max = 255;
  int v_min = 0, v_max = 255;
  bool operator==(const HsvRange&) const = default;
};

/// How far apart two hues are on the colour circle, in degrees (0 to 180).
double hueDistanceDeg(double a_deg, double b_deg);

struct BandColours {
  HsvRange yellow, red, green;
  bool operator==(const BandColours&) const = default;
};

struct BandSpec {
  double radius_m = 0.040;
  double ring_spacing_m = 0.018;
  double marker_size_m = 0.010;
  double band_width_m = 0.044;
  std::vector<double> red_a_rad, red_b_rad;
  char green_ring = 'a';
  double green_rad = 0.0;
  BandColours colours;

  /// All markers: the twelve red ones (ring A then ring B, in file order), then the green one.
  std::vector<BandMarker> markers() const;
  std::vector<BandMarker> redMarkers() const;
  BandMarker greenMarker() const;
  /// The band axis' centre between the rings, in the band frame.
  Vector3 centre() const { return {ring_spacing_m / 2.0, 0.0, 0.0}; }
};

/// The corners of a marker square on the band's tangent plane at its centre (band frame,
/// metres), in order around the square.
std::array<Vector3, 4> markerCorners(const BandSpec& spec, const BandMarker& marker);

/// Reads a band spec. @throws hx::FileError naming file and line for a malformed spec or one
/// that contradicts itself: markers that overlap, a green marker on a red one's place, or a
/// layout where the green marker's 2nd and 3rd closest red markers do not share its ring
/// (the initialization needs that).
BandSpec readBandSpec(const std::filesystem::path& file);

/// Colours for `spec`'s band from a colours file (`hx band learn-colours`), in the band spec's
/// own `colours:` layout. @throws hx::FileError naming file and line for a malformed file, or
/// colours that contradict the spec (bandColoursProblems()).
BandColours readBandColours(const std::filesystem::path& file, const BandSpec& spec);

/// What makes `colours` unfit for `spec`'s band: two colours whose hue ranges meet (the
/// segmentation could not tell them apart), or a colour further than 60 degrees from the
/// spec's own (another band's colours); empty when they fit.
std::vector<std::string> bandColoursProblems(const BandColours& colours, const BandSpec& spec);

/// The checks readBandSpec() makes, as a list of problems (empty when the spec is sound).
std::vector<std::string> bandSpecProblems(const BandSpec& spec);

}  // namespace hx::vision
