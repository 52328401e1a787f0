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
#include <functional>
#include <optional>
#include <string>

#include "vision/band_spec.h"
#include "vision/band_tracker.h"
#include "vision/frame_source.h"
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

/// Colours learned from a stream of pairs: those of the first pair that taught them.
struct StreamLearning {
  LearnedColours learned;  ///< found is false when no pair did; why_not says what to do
  long long index = -1;    ///< the pair's frame index
  long long tried = 0;     ///< pairs tried
};

/// Tries the pairs of `source` in turn, at most `max_pairs` of them (a second of video, in
/// which the band should come into view), until one teaches the band's colours.
/// `before_each(frame, tried)` sees each pair first: it may throw (a pair of the wrong size)
/// or return false to stop (the user cancelled).
StreamLearning learnBandColours(const BandSpec& spec, const StereoRig& rig, StereoSource& source,
                                long long max_pairs,
                                const std::function<bool(const StereoFrame&, long long)>& before_each = {});

/// Found colours as the text of a colours file (writeBandColours()).
std::string bandColoursText(const LearnedColours& learned, const std::string& learned_from);

/// Writes found colours as a colours file (readBandColours() reads it back), saying in
/// `learned_from` what they were learned from. @throws FileError when it cannot be written.
void writeBandColours(const std::filesystem::path& file, const LearnedColours& learned,
                      const std::string& learned_from);

/// How a session follows its room's light (BandColourKeeper).
struct ColourKeepingOptions {
  /// The band lost this long (in frames that reached the tracker) and the colours are learned
  /// from the frame in hand; an attempt that finds nothing waits `retry_s` before the next.
  double learn_after_lost_s = 1.0;
  double retry_s = 5.0;
  /// Adaptation: every `adapt_every` frames tracked at least `adapt_min_quality`, the colours move
  /// `adapt_rate` of the way to those read from the tracked band, but never further than
  /// `adapt_max_drift_deg` in hue from the colours last learned.
  int adapt_every = 15;
  double adapt_min_quality = 0.9;
  int adapt_min_markers = 6;
  double adapt_rate = 0.25;
  double adapt_max_drift_deg = 10.0;
};

/// A change of the band's colours in a session: learned from scratch, or adapted.
struct ColourChange {
  enum class Kind { kLearned, kAdapted };
  Kind kind = Kind::kLearned;
  Timestamp time;
  std::int64_t frame_index = 0;
  LearnedColours learned;  ///< the new colours, with what they were read from
};
const char* colourChangeName(ColourChange::Kind kind);

/// Follows the room's light through a session, frame by frame after the tracker.
///
/// When the band has been lost for a while in frames the tracker saw, the light may not be the
/// one the colours were set in: the colours are learned from the frame in hand
/// (learnBandColours()), which finds nothing when the band is simply out of view. Once the
/// colours have been learned, in the session or from a colours file, they adapt slowly to the
/// band as tracked. The guards that keep the adaptation off distractors: it reads only pixels
/// that the current colours already label, on the markers and the yellow of a pose that the
/// model fit verified in this frame (status tracking, of high quality); it moves a quarter of
/// the way at a time; it never takes a hue more than a few degrees from the colours last
/// learned; and it never gives colours that contradict the spec (bandColoursProblems()).
///
/// Everything it reads lies in the tracker's read regions (BandTracker::lastRead()), so a
/// session recorded with roi frames makes the same changes again on replay.
class BandColourKeeper {
 public:
  /// `spec` with the colours the session starts on; `learned`: those were learned (a colours
  /// file), so they adapt from the start.
  BandColourKeeper(const BandSpec& spec, const StereoRig& rig, bool learned,
                   ColourKeepingOptions options = {});
  /// Sees a frame as tracked, `read` being what the tracker read of it. @return new colours
  /// for the tracker, when they change.
  std::optional<ColourChange> see(const StereoFrame& frame, const TrackResult& result,
                                  const FrameRegions& read);
  /// The colours the tracker was last given.
  const BandColours& colours() const { return given_; }

 private:
  std::optional<ColourChange> learn(const StereoFrame& frame);
  std::optional<ColourChange> adapt(const StereoFrame& frame, const TrackResult& result,
                                    const FrameRegions& read);

  BandSpec spec_;  // with the colours learning searches with: the session's first
  StereoRig rig_;
  ColourKeepingOptions options_;
  BandColours colours_, anchor_, given_;  // as adapted, as last learned, as the tracker has them
  bool learned_ = false;
  std::optional<Timestamp> lost_since_, next_attempt_;
  int tracked_since_adapting_ = 0;
};

}  // namespace hx::vision
