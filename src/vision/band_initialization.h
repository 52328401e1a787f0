// SPDX-License-Identifier: MIT
/// @file The paper's initialization of the band pose from one stereo pair, with no prior.
///
/// Red and green markers inside yellow are matched left to right (same colour, least
/// distance to the epipolar line) and triangulated. The green marker p2 and its 2nd and 3rd
/// closest red markers p1 and p3 lie on ring A; each chord gives the ring's centre from the
/// known radius, `m = midpoint + (d x n)/|d x n| * sqrt(r^2 - |d|^2/4)` (PAPER-NOTES'
/// corrected eq. 4), on the side of the third marker. The two centres must agree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/transform.h"
#include "vision/band_spec.h"
#include "vision/markers.h"
#include "vision/stereo_rig.h"

namespace hx::vision {

/// A marker seen in both images, and its triangulated position in the left camera frame.
struct StereoMarker {
  MarkerColour colour = MarkerColour::kRed;
  Vector2 uv_left = Vector2::Zero(), uv_right = Vector2::Zero();
  Vector3 p_left = Vector3::Zero();
  double epipolar_distance_px = 0.0;
};

struct InitializationOptions {
  double max_epipolar_distance_px = 3.0;
  double min_depth_m = 0.15, max_depth_m = 3.0;
  /// The two ring-centre estimates must agree within this.
  double max_centre_disagreement_m = 0.006;
};

struct InitializationResult {
  bool success = false;
  std::string failure;  ///< why not, when it failed
  Transform3 T_left_band = Transform3::Identity();
  std::vector<StereoMarker> markers;  ///< all matched markers
  double centre_disagreement_m = 0.0;
};

/// Left-right matching of same-coloured blobs by the least epipolar distance.
std::vector<StereoMarker> matchStereoMarkers(const StereoRig& rig, const std::vector<MarkerBlob>& left,
                                             const std::vector<MarkerBlob>& right,
                                             const InitializationOptions& options = {});

/// The paper's initialization from matched markers. Every green marker is tried.
InitializationResult initializeBandPose(const BandSpec& spec, const std::vector<StereoMarker>& markers,
                                        const InitializationOptions& options = {});

/// Our initialization: the green marker and any two red ones whose distances to it and to
/// each other fit the band model identify their model markers; the pose is the rigid fit
/// (Kabsch) of all markers that agree with it. Unlike the paper's rule it needs neither
/// ring-A neighbour of the green marker, so it also works when one is hidden.
InitializationResult initializeBandPoseByModelFit(const BandSpec& spec,
                                                  const std::vector<StereoMarker>& markers,
                                                  double tolerance_m = 0.003);

}  // namespace hx::vision
