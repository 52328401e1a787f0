// SPDX-License-Identifier: MIT
#include "vision/colour_learning.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/atomic_file.h"
#include "core/number_text.h"
#include "core/units.h"
#include "vision/band_tracker.h"
#include "vision/segmentation.h"

namespace hx::vision {

namespace {

// The casts tried, nearest the neutral first: a light from cool to warm moves blue against
// red, and green by about 0.4 of that on the log scale (the black-body locus from 2700 to
// 10000 K, as the renderer's); an exposure from as drawn to two stops dark.
std::vector<cv::Vec3d> castsToTry() {
  std::vector<cv::Vec3d> casts;
  for (const double warmth : {0.0, 0.45, -0.45, 0.9, 1.35, -0.9}) {
    for (const double stops : {0.0, 0.5, 1.0, 1.5, 2.0}) {
      const double exposure = std::exp2(stops);
      casts.emplace_back(exposure * std::exp(warmth), exposure * std::exp(0.4 * warmth), exposure);
    }
  }
  return casts;
}

// The image under `gains`; the image itself under none (no cast to take out).
cv::Mat withGains(const cv::Mat& bgr, const cv::Vec3d& gains) {
  if (gains == cv::Vec3d(1.0, 1.0, 1.0)) return bgr;
  cv::Mat out;
  cv::multiply(bgr, cv::Scalar(gains[0], gains[1], gains[2]), out);
  return out;
}

// One colour's samples in OpenCV's 8-bit HSV (hue in units of 2 degrees).
struct Samples {
  std::vector<cv::Vec3b> hsv;
  void add(const cv::Mat& hsv_image, int x, int y) { hsv.push_back(hsv_image.at<cv::Vec3b>(y, x)); }
};

double percentile(std::vector<int> values, double fraction) {
  const auto at = static_cast<std::ptrdiff_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + at, values.end());
  return values[static_cast<std::size_t>(at)];
}

// A range that holds the samples: the hue's circular mean with three of its sds and a few
// degrees to spare, never narrower than the spec's tolerance; saturation and value down to a
// little below their second percentile. (Floors kept at the spec's, where they were lower,
// tracked the warm, dim room's band worse: 7 frames lost of 150 against 1, and clutter let in.)
HsvRange rangeOf(const Samples& samples, const HsvRange& spec) {
  double c = 0.0, s = 0.0;
  std::vector<int> saturation, value;
  for (const cv::Vec3b& p : samples.hsv) {
    const double hue_rad = degToRad(2.0 * p[0]);
    c += std::cos(hue_rad);
    s += std::sin(hue_rad);
    saturation.push_back(p[1]);
    value.push_back(p[2]);
  }
  const double n = static_cast<double>(samples.hsv.size());
  const double resultant = std::hypot(c, s) / n;
  const double sd_deg = radToDeg(std::sqrt(-2.0 * std::log(std::clamp(resultant, 1e-9, 1.0))));
  HsvRange range;
  range.hue_deg = std::fmod(radToDeg(std::atan2(s, c)) + 360.0, 360.0);
  range.hue_tolerance_deg = std::clamp(3.0 * sd_deg + 4.0, spec.hue_tolerance_deg, 35.0);
  range.s_min = static_cast<int>(std::max(15.0, percentile(saturation, 0.02) - 20.0));
  range.v_min = static_cast<int>(std::max(10.0, percentile(value, 0.02) - 20.0));
  return range;
}

// From hue a to hue b the short way round the colour circle, in degrees (-180 to 180).
double hueStepDeg(double a_deg, double b_deg) {
  const double step = b_deg - a_deg;
  return step - 360.0 * std::round(step / 360.0);
}

// Two neighbouring colours' hue ranges may not meet: both shrink in proportion to leave a gap.
void keepApart(HsvRange& a, HsvRange& b) {
  const double room = hueDistanceDeg(a.hue_deg, b.hue_deg) - 2.0;
  const double wanted = a.hue_tolerance_deg + b.hue_tolerance_deg;
  if (wanted <= room || room <= 0.0) return;
  a.hue_tolerance_deg *= room / wanted;
  b.hue_tolerance_deg *= room / wanted;
}

struct BandSamples {
  Samples yellow, red, green;
  /// Whether each colour has enough samples for its range.
  bool enough() const {
    constexpr std::size_t kFewest = 12;
    return yellow.hsv.size() >= kFewest && red.hsv.size() >= kFewest && green.hsv.size() >= kFewest;
  }
  long long size() const {
    const std::size_t all = yellow.hsv.size() + red.hsv.size() + green.hsv.size();
    return static_cast<long long>(all);
  }
};

// The pixels of a band at T_left_band that `segmenter` labels as its colours in the images
// corrected by `gains`, read in the images as they came: on its markers as projected, and on
// its yellow between them (points of its surface every 5 degrees round it and every 2 mm along
// it, off the markers). Only within `within` where that is not empty (a tracker's read regions).
BandSamples sampleBand(const BandSpec& spec, const StereoRig& rig, const StereoFrame& frame,
                       const Transform3& T_left_band, const cv::Vec3d& gains, const FrameRegions& within,
                       const Segmenter& segmenter) {
  BandSamples samples;
  const std::vector<BandMarker> markers = spec.markers();
  for (const bool right : {false, true}) {
    const cv::Mat& whole = right ? frame.right : frame.left;
    const cv::Rect whole_rect(0, 0, whole.cols, whole.rows);
    const cv::Rect& kept = right ? within.right : within.left;
    const cv::Rect region =
        (within.left.area() > 0 || within.right.area() > 0) ? (kept & whole_rect) : whole_rect;
    if (region.area() == 0) continue;
    const cv::Mat image = whole(region);
    cv::Mat hsv, labels;
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
    segmenter.segment(withGains(image, gains), labels);
    const Camera& camera = right ? rig.right : rig.left;
    const Transform3 T_camera_band = (right ? rig.T_right_left : Transform3::Identity()) * T_left_band;
    const auto facing = [&](const Vector3& p_band, const Vector3& n_band) {
      return (T_camera_band.linear() * n_band).dot(T_camera_band * p_band) < 0.0;
    };
    cv::Mat on_marker(image.size(), CV_8U, cv::Scalar(0));
    for (const BandMarker& marker : markers) {
      if (!facing(marker.p_band, marker.n_band)) continue;
      std::vector<cv::Point> corners;
      for (const Vector3& corner : markerCorners(spec, marker)) {
        if (const auto uv = camera.project(T_camera_band * corner))
          corners.emplace_back(static_cast<int>(std::lround(uv->x())) - region.x,
                               static_cast<int>(std::lround(uv->y())) - region.y);
      }
      if (corners.size() != 4) continue;
      cv::Mat mask(image.size(), CV_8U, cv::Scalar(0));
      cv::fillConvexPoly(mask, corners, cv::Scalar(255));
      on_marker |= mask;
      const bool is_green = marker.colour == MarkerColour::kGreen;
      const std::uint8_t bit = is_green ? kGreenBit : kRedBit;
      for (int y = 0; y < mask.rows; ++y) {
        const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
        const std::uint8_t* l = labels.ptr<std::uint8_t>(y);
        for (int x = 0; x < mask.cols; ++x) {
          if (m[x] != 0 && (l[x] & bit) != 0) (is_green ? samples.green : samples.red).add(hsv, x, y);
        }
      }
    }
    const double half_width = spec.band_width_m / 2.0;
    for (double a = 0.0; a < 360.0; a += 5.0) {
      const Vector3 n_band(0.0, std::cos(degToRad(a)), std::sin(degToRad(a)));
      for (double x = spec.centre().x() - half_width + 0.002; x < spec.centre().x() + half_width - 0.001;
           x += 0.002) {
        const Vector3 p_band = Vector3(x, 0.0, 0.0) + spec.radius_m * n_band;
        if (!facing(p_band, n_band)) continue;
        const auto uv = camera.project(T_camera_band * p_band);
        if (!uv || !camera.contains(*uv)) continue;
        const int u = static_cast<int>(uv->x()) - region.x, v = static_cast<int>(uv->y()) - region.y;
        if (u < 0 || v < 0 || u >= image.cols || v >= image.rows) continue;
        if (on_marker.at<std::uint8_t>(v, u) == 0 && (labels.at<std::uint8_t>(v, u) & kYellowBit) != 0)
          samples.yellow.add(hsv, u, v);
      }
    }
  }
  return samples;
}

struct Found {
  TrackResult result;
  cv::Vec3d gains;
};

}  // namespace

LearnedColours learnBandColours(const BandSpec& spec, const StereoRig& rig, const StereoFrame& frame) {
  LearnedColours learned;
  learned.colours = spec.colours;
  // 1. Find the band under each cast in turn; the fit that explains the most markers wins.
  std::optional<Found> best;
  for (const cv::Vec3d& gains : castsToTry()) {
    StereoFrame corrected;
    corrected.time = frame.time;
    corrected.left = withGains(frame.left, gains);
    corrected.right = withGains(frame.right, gains);
    BandTracker tracker(spec, rig);
    const TrackResult result = tracker.track(corrected);
    if (result.status == TrackingStatus::kLost) continue;
    // A cast further from the neutral (tried later) must explain two markers more: one more
    // is the noise of a blob at the edge of a range.
    if (!best || result.markers_used > best->result.markers_used + 1) best = Found{result, gains};
  }
  if (!best) {
    learned.why_not =
        "no band found under any light from 2700 to 10000 K and up to two stops dark: show the band to both "
        "cameras, with its green marker in view, and nothing of its colours in front of it";
    return learned;
  }

  // 2. Read the colours where the found band's markers and its yellow between them are.
  const BandSamples samples = sampleBand(spec, rig, frame, *best->result.T_left_band, best->gains,
                                         FrameRegions{}, Segmenter(spec.colours));
  const Samples& yellow = samples.yellow;
  const Samples& red = samples.red;
  const Samples& green = samples.green;
  if (!samples.enough()) {
    learned.why_not = "the band was found, but too little of it was seen to read its colours (" +
                      std::to_string(yellow.hsv.size()) + " yellow, " + std::to_string(red.hsv.size()) +
                      " red, " + std::to_string(green.hsv.size()) +
                      " green pixels): bring it closer, with its green marker towards both cameras";
    return learned;
  }
  BandColours colours{rangeOf(yellow, spec.colours.yellow), rangeOf(red, spec.colours.red),
                      rangeOf(green, spec.colours.green)};
  keepApart(colours.yellow, colours.red);
  keepApart(colours.yellow, colours.green);

  // 3. The colours must find the band again in the images as they came.
  BandSpec relearned = spec;
  relearned.colours = colours;
  BandTracker check(relearned, rig);
  const TrackResult again = check.track(frame);
  if (again.status == TrackingStatus::kLost) {
    learned.why_not = "the colours read from the band do not find it again (" + again.why_lost +
                      "): light the band more evenly, or bring it closer";
    return learned;
  }
  learned.found = true;
  learned.colours = colours;
  learned.correction = best->gains;
  learned.markers = best->result.markers_used;
  learned.samples = samples.size();
  return learned;
}

StreamLearning learnBandColours(const BandSpec& spec, const StereoRig& rig, StereoSource& source,
                                long long max_pairs,
                                const std::function<bool(const StereoFrame&, long long)>& before_each) {
  StreamLearning learning;
  // A live source may miss a pair now and then; one that gives none in this many asks is gone.
  constexpr int kMissesAllowed = 300;
  int misses = 0;
  while (learning.tried < max_pairs && !source.finished() && misses < kMissesAllowed) {
    std::optional<StereoFrame> frame = source.next();
    if (!frame) {
      ++misses;
      continue;
    }
    if (before_each && !before_each(*frame, learning.tried)) break;
    ++learning.tried;
    learning.index = frame->index;
    learning.learned = learnBandColours(spec, rig, *frame);
    if (learning.learned.found) break;
  }
  if (learning.tried == 0) learning.learned.why_not = "no pairs came from " + source.description();
  return learning;
}

std::string bandColoursText(const LearnedColours& learned, const std::string& learned_from) {
  // A double-quoted YAML string: its own quotes and backslashes would end or escape it.
  const auto replaceQuotes = [](std::string text) {
    std::replace(text.begin(), text.end(), '"', '\'');
    std::replace(text.begin(), text.end(), '\\', '/');
    return text;
  };
  std::string text =
      "# The band's colours, learned from its images (hx band learn-colours): HSV ranges as in the band\n"
      "# spec, hue and tolerance in degrees (0-360), S and V in 0-255.\n"
      "format: haptic-explorer-band-colours 1\n"
      "learned_from: \"" +
      replaceQuotes(learned_from) + "\"\n";
  text += "correction_bgr: [" + fixedText(learned.correction[0], 4) + ", " +
          fixedText(learned.correction[1], 4) + ", " + fixedText(learned.correction[2], 4) +
          "]  # the light's cast it was found under\n";
  text += "markers: " + std::to_string(learned.markers) + "\nsamples: " + std::to_string(learned.samples) +
          "\ncolours:\n";
  const std::pair<const char*, const HsvRange*> named[] = {
      {"yellow", &learned.colours.yellow}, {"red", &learned.colours.red}, {"green", &learned.colours.green}};
  for (const auto& [name, range] : named) {
    text += std::string("  ") + name + ": { hue_deg: " + fixedText(range->hue_deg, 1) +
            ", hue_tolerance_deg: " + fixedText(range->hue_tolerance_deg, 1) + ", s: [" +
            std::to_string(range->s_min) + ", " + std::to_string(range->s_max) + "], v: [" +
            std::to_string(range->v_min) + ", " + std::to_string(range->v_max) + "] }\n";
  }
  return text;
}

void writeBandColours(const std::filesystem::path& file, const LearnedColours& learned,
                      const std::string& learned_from) {
  writeFileAtomically(file, bandColoursText(learned, learned_from));
}

const char* colourChangeName(ColourChange::Kind kind) {
  return kind == ColourChange::Kind::kLearned ? "learned" : "adapted";
}

BandColourKeeper::BandColourKeeper(const BandSpec& spec, const StereoRig& rig, bool learned,
                                   ColourKeepingOptions options)
    : spec_(spec),
      rig_(rig),
      options_(options),
      colours_(spec.colours),
      anchor_(spec.colours),
      given_(spec.colours),
      learned_(learned) {}

std::optional<ColourChange> BandColourKeeper::see(const StereoFrame& frame, const TrackResult& result,
                                                  const FrameRegions& read) {
  if (result.status != TrackingStatus::kLost) {
    lost_since_.reset();
    return learned_ ? adapt(frame, result, read) : std::nullopt;
  }
  tracked_since_adapting_ = 0;
  if (!lost_since_) lost_since_ = frame.time;
  if (toSeconds(frame.time - *lost_since_) < options_.learn_after_lost_s) return std::nullopt;
  if (next_attempt_ && frame.time < *next_attempt_) return std::nullopt;
  // Only from a frame the tracker read whole: a recording keeps such frames whole.
  const auto whole = [](const cv::Rect& region, const cv::Mat& image) {
    return region == cv::Rect(0, 0, image.cols, image.rows);
  };
  if (!whole(read.left, frame.left) || !whole(read.right, frame.right)) return std::nullopt;
  return learn(frame);
}

std::optional<ColourChange> BandColourKeeper::learn(const StereoFrame& frame) {
  LearnedColours learned = learnBandColours(spec_, rig_, frame);
  if (!learned.found) {
    next_attempt_ =
        frame.time + std::chrono::duration_cast<Duration>(std::chrono::duration<double>(options_.retry_s));
    return std::nullopt;
  }
  next_attempt_.reset();
  lost_since_.reset();
  learned_ = true;
  colours_ = anchor_ = given_ = learned.colours;
  return ColourChange{ColourChange::Kind::kLearned, frame.time, frame.index, std::move(learned)};
}

std::optional<ColourChange> BandColourKeeper::adapt(const StereoFrame& frame, const TrackResult& result,
                                                    const FrameRegions& read) {
  if (result.status != TrackingStatus::kTracking || result.quality < options_.adapt_min_quality ||
      result.markers_used < options_.adapt_min_markers || !result.T_left_band)
    return std::nullopt;
  if (++tracked_since_adapting_ < options_.adapt_every) return std::nullopt;
  tracked_since_adapting_ = 0;
  const BandSamples samples = sampleBand(spec_, rig_, frame, *result.T_left_band, cv::Vec3d(1.0, 1.0, 1.0),
                                         read, Segmenter(colours_));
  if (!samples.enough()) return std::nullopt;
  // A quarter of the way to what the band shows now, the hue never far from the last learned.
  const auto toward = [&](const HsvRange& now, const Samples& seen, const HsvRange& anchor,
                          const HsvRange& floor) {
    const HsvRange target = rangeOf(seen, floor);
    const double rate = options_.adapt_rate;
    HsvRange next = now;
    const double off_anchor =
        std::clamp(hueStepDeg(anchor.hue_deg, now.hue_deg + rate * hueStepDeg(now.hue_deg, target.hue_deg)),
                   -options_.adapt_max_drift_deg, options_.adapt_max_drift_deg);
    next.hue_deg = std::fmod(anchor.hue_deg + off_anchor + 360.0, 360.0);
    next.hue_tolerance_deg =
        now.hue_tolerance_deg + rate * (target.hue_tolerance_deg - now.hue_tolerance_deg);
    // The floors are whole levels: they move once off by three, by at least one.
    const auto level = [rate](int now_level, int target_level) {
      const int off = target_level - now_level;
      if (std::abs(off) < 3) return now_level;
      const int step = static_cast<int>(std::lround(rate * off));
      return now_level + (step != 0 ? step : (off > 0 ? 1 : -1));
    };
    next.s_min = level(now.s_min, target.s_min);
    next.v_min = level(now.v_min, target.v_min);
    return next;
  };
  BandColours next{toward(colours_.yellow, samples.yellow, anchor_.yellow, spec_.colours.yellow),
                   toward(colours_.red, samples.red, anchor_.red, spec_.colours.red),
                   toward(colours_.green, samples.green, anchor_.green, spec_.colours.green)};
  keepApart(next.yellow, next.red);
  keepApart(next.yellow, next.green);
  if (!bandColoursProblems(next, spec_).empty()) return std::nullopt;
  colours_ = next;
  // The tracker gets them once they have moved by what its segmentation resolves (a hue's
  // lookup table has steps of two degrees).
  const auto moved = [](const HsvRange& a, const HsvRange& b) {
    return hueDistanceDeg(a.hue_deg, b.hue_deg) >= 2.0 ||
           std::abs(a.hue_tolerance_deg - b.hue_tolerance_deg) >= 2.0 || a.s_min != b.s_min ||
           a.v_min != b.v_min;
  };
  if (!moved(next.yellow, given_.yellow) && !moved(next.red, given_.red) && !moved(next.green, given_.green))
    return std::nullopt;
  given_ = next;
  LearnedColours adapted;
  adapted.found = true;
  adapted.colours = next;
  adapted.markers = result.markers_used;
  adapted.samples = samples.size();
  return ColourChange{ColourChange::Kind::kAdapted, frame.time, frame.index, std::move(adapted)};
}

}  // namespace hx::vision
