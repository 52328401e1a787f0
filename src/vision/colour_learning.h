// SPDX-License-Identifier: MIT
/// @file The band's colours learned from its images, for a room whose light is not the one the
/// band spec's ranges were set in.
///
/// A warm or dim room moves every colour: under 3000 K light seen by cameras balanced for
/// daylight, one stop dark, the band's yellow turns orange and its green turns yellow-green,
/// and the spec's fixed ranges find no band at all (docs/scenarios.md). Learning goes in two
/// steps. First the band is found: each of a set of colour casts (a light from warm to cool,
/// and an exposure up to two stops dark) is taken out of the images, and the spec's ranges
/// look for the band there; the band model's fit verifies what they find, so a distractor of
/// the band's colour cannot pass for it. Then, under the cast that found the most markers,
/// the pixels that lie on the found band's markers and between them are read back in the
/// images as they came, and their hue, saturation and value give each colour's new range.
/// Segmenting with these needs no correction per frame: the tracker runs as fast as before.
#pragma once

#include <filesystem>
#include <string>

#include "vision/band_spec.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::vision {

struct LearnedColours {
  bool found = false;
  BandColours colours;  ///< the spec's when nothing was found
  /// The cast under which the band was found: the gains that took it out, blue, green, red.
  cv::Vec3d correction{1.0, 1.0, 1.0};
  int markers = 0;        ///< the verified markers the colours were read from
  long long samples = 0;  ///< pixels read: yellow, red and green together
  std::string why_not;    ///< when not found: what to do
};

/// Learns the band's colours from one stereo pair in which the band is in view.
LearnedColours learnBandColours(const BandSpec& spec, const StereoRig& rig, const StereoFrame& frame);

/// Writes found colours as a colours file (readBandColours() reads it back), saying in
/// `learned_from` what they were learned from. @throws FileError when it cannot be written.
void writeBandColours(const std::filesystem::path& file, const LearnedColours& learned,
                      const std::string& learned_from);

}  // namespace hx::vision
