// SPDX-License-Identifier: MIT
#include "vision/band_spec.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::vision {

namespace {

constexpr const char* kFormat = "haptic-explorer-band 1";
constexpr const char* kColoursFormat = "haptic-explorer-band-colours 1";

BandMarker makeMarker(const BandSpec& spec, MarkerColour colour, char ring, double angle) {
  const Vector3 n(0.0, std::cos(angle), std::sin(angle));
  const double x = ring == 'a' ? 0.0 : spec.ring_spacing_m;
  return {colour, ring, angle, Vector3(x, 0.0, 0.0) + spec.radius_m * n, n};
}

HsvRange readRange(const io::YamlNode& node) {
  HsvRange range;
  range.hue_deg = node["hue_deg"].asDouble(0, 360);
  range.hue_tolerance_deg = node["hue_tolerance_deg"].asDouble(0, 90);
  const std::vector<double> s = node["s"].asDoubles(2);
  const std::vector<double> v = node["v"].asDoubles(2);
  for (double value : {s[0], s[1], v[0], v[1]}) {
    if (value < 0 || value > 255) node.fail("expected S and V ranges within 0-255");
  }
  if (s[0] > s[1] || v[0] > v[1]) node.fail("expected [min, max] ranges for S and V");
  range.s_min = static_cast<int>(s[0]);
  range.s_max = static_cast<int>(s[1]);
  range.v_min = static_cast<int>(v[0]);
  range.v_max = static_cast<int>(v[1]);
  return range;
}

}  // namespace

std::vector<BandMarker> BandSpec::redMarkers() const {
  std::vector<BandMarker> red;
  for (double angle : red_a_rad) red.push_back(makeMarker(*this, MarkerColour::kRed, 'a', angle));
  for (double angle : red_b_rad) red.push_back(makeMarker(*this, MarkerColour::kRed, 'b', angle));
  return red;
}

BandMarker BandSpec::greenMarker() const {
  return makeMarker(*this, MarkerColour::kGreen, green_ring, green_rad);
}

std::vector<BandMarker> BandSpec::markers() const {
  std::vector<BandMarker> all = redMarkers();
  all.push_back(greenMarker());
  return all;
}

std::array<Vector3, 4> markerCorners(const BandSpec& spec, const BandMarker& marker) {
  const Vector3 tangent(0.0, -std::sin(marker.angle_rad), std::cos(marker.angle_rad));
  const double half = spec.marker_size_m / 2.0;
  return {marker.p_band + half * (-Vector3::UnitX() - tangent),
          marker.p_band + half * (Vector3::UnitX() - tangent),
          marker.p_band + half * (Vector3::UnitX() + tangent),
          marker.p_band + half * (-Vector3::UnitX() + tangent)};
}

std::vector<std::string> bandSpecProblems(const BandSpec& spec) {
  std::vector<std::string> problems;
  const std::vector<BandMarker> all = spec.markers();
  // Squares of edge s on the cylinder overlap when their centres are closer than s along
  // both the axis and the circumference.
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const double along = std::abs(all[i].p_band.x() - all[j].p_band.x());
      double angle = std::abs(all[i].angle_rad - all[j].angle_rad);
      angle = std::min(angle, 2.0 * std::numbers::pi - angle);
      if (along < spec.marker_size_m && angle * spec.radius_m < spec.marker_size_m) {
        problems.push_back("markers at " + std::to_string(radToDeg(all[i].angle_rad)) + " deg (ring " +
                           all[i].ring + ") and " + std::to_string(radToDeg(all[j].angle_rad)) +
                           " deg (ring " + all[j].ring + ") overlap");
      }
    }
  }
  if (spec.band_width_m < spec.ring_spacing_m + spec.marker_size_m) {
    problems.push_back("the band (" + std::to_string(mToMm(spec.band_width_m)) +
                       " mm) is narrower than the markers need (ring spacing + marker size)");
  }
  const BandMarker green = spec.greenMarker();
  std::vector<BandMarker> red = spec.redMarkers();
  if (red.size() < 3) {
    problems.push_back("expected at least three red markers");
  } else {
    std::sort(red.begin(), red.end(), [&](const BandMarker& a, const BandMarker& b) {
      return (a.p_band - green.p_band).norm() < (b.p_band - green.p_band).norm();
    });
    if (red[1].ring != green.ring || red[2].ring != green.ring) {
      problems.push_back(
          "the green marker's 2nd and 3rd closest red markers are not on its ring, as the "
          "initialization needs; the ring spacing must stay below 2 r sin(half the red spacing)");
    }
  }
  return problems;
}

BandSpec readBandSpec(const std::filesystem::path& file) {
  const io::YamlNode root = io::loadYamlFile(file);
  if (root["format"].asString() != kFormat) root["format"].fail(std::string("expected '") + kFormat + "'");
  BandSpec spec;
  spec.radius_m = mmToM(root["radius_mm"].asDouble(5, 500));
  spec.ring_spacing_m = mmToM(root["ring_spacing_mm"].asDouble(1, 500));
  spec.marker_size_m = mmToM(root["marker_size_mm"].asDouble(1, 200));
  spec.band_width_m = root.find("band_width_mm") ? mmToM(root["band_width_mm"].asDouble(1, 1000))
                                                 : spec.ring_spacing_m + 2.5 * spec.marker_size_m;
  for (double deg : root["red_deg"]["a"].asDoubles()) spec.red_a_rad.push_back(degToRad(deg));
  for (double deg : root["red_deg"]["b"].asDoubles()) spec.red_b_rad.push_back(degToRad(deg));
  const std::string ring = root["green"]["ring"].asString();
  if (ring != "a" && ring != "b") root["green"]["ring"].fail("expected a or b");
  spec.green_ring = ring[0];
  spec.green_rad = degToRad(root["green"]["deg"].asDouble(-360, 360));
  if (std::abs(spec.green_rad) > 1e-9) {
    root["green"]["deg"].fail("expected 0: the band frame's y axis points to the green marker");
  }
  const io::YamlNode colours = root["colours"];
  spec.colours = {readRange(colours["yellow"]), readRange(colours["red"]), readRange(colours["green"])};
  const std::vector<std::string> problems = bandSpecProblems(spec);
  if (!problems.empty()) root.fail("the band spec contradicts itself: " + problems.front());
  root.rejectUnknownKeys();
  return spec;
}

double hueDistanceDeg(double a_deg, double b_deg) {
  const double d = std::abs(a_deg - b_deg);
  return std::min(d, 360.0 - d);
}

std::vector<std::string> bandColoursProblems(const BandColours& colours, const BandSpec& spec) {
  std::vector<std::string> problems;
  const std::pair<const char*, const HsvRange*> named[] = {
      {"yellow", &colours.yellow}, {"red", &colours.red}, {"green", &colours.green}};
  const HsvRange* spec_ranges[] = {&spec.colours.yellow, &spec.colours.red, &spec.colours.green};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      const HsvRange& a = *named[i].second;
      const HsvRange& b = *named[j].second;
      if (hueDistanceDeg(a.hue_deg, b.hue_deg) <= a.hue_tolerance_deg + b.hue_tolerance_deg) {
        problems.push_back(std::string("the ") + named[i].first + " and " + named[j].first +
                           " hue ranges meet, so the segmentation could not tell them apart");
      }
    }
    if (hueDistanceDeg(named[i].second->hue_deg, spec_ranges[i]->hue_deg) > 60.0) {
      problems.push_back(std::string("the ") + named[i].first +
                         " hue is further than 60 degrees from the band " +
                         "spec's: these are another band's colours");
    }
  }
  return problems;
}

BandColours readBandColours(const std::filesystem::path& file, const BandSpec& spec) {
  const io::YamlNode root = io::loadYamlFile(file);
  if (root["format"].asString() != kColoursFormat)
    root["format"].fail(std::string("expected '") + kColoursFormat + "'");
  const io::YamlNode colours = root["colours"];
  const BandColours read{readRange(colours["yellow"]), readRange(colours["red"]),
                         readRange(colours["green"])};
  const std::vector<std::string> problems = bandColoursProblems(read, spec);
  if (!problems.empty()) {
    colours.fail("the colours contradict the band spec: " + problems.front() +
                 "; learn them again (hx band learn-colours)");
  }
  // What the learning recorded about itself is for people to read.
  for (const char* key : {"learned_from", "correction_bgr", "markers", "samples"}) (void)root.find(key);
  root.rejectUnknownKeys();
  return read;
}

}  // namespace hx::vision
