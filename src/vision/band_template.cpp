// SPDX-License-Identifier: MIT
#include "vision/band_template.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/number_text.h"
#include "core/units.h"

namespace hx::vision {

namespace {
std::string number(double value) { return fixedText(value, 3); }
}  // namespace

std::string bandTemplateSvg(const BandSpec& spec) {
  const double circumference = mToMm(2.0 * std::numbers::pi * spec.radius_m);
  const double overlap = 15.0;
  const double width = mToMm(spec.band_width_m);
  const double marker = mToMm(spec.marker_size_m);
  const double margin = 10.0;
  const double page_width = circumference + overlap + 2 * margin;
  const double page_height = width + 2 * margin + 25.0;
  // Ring A lies half the free width from the top edge; ring B the ring spacing below it.
  const double ring_a = margin + (width - mToMm(spec.ring_spacing_m)) / 2.0;
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(page_width) + "mm\" height=\"" +
         number(page_height) + "mm\" viewBox=\"0 0 " + number(page_width) + " " + number(page_height) +
         "\">\n";
  svg += "  <title>Haptic Explorer wristband, radius " + number(mToMm(spec.radius_m)) +
         " mm: print at 100 %</title>\n";
  svg += "  <rect x=\"" + number(margin) + "\" y=\"" + number(margin) + "\" width=\"" +
         number(circumference + overlap) + "\" height=\"" + number(width) +
         "\" fill=\"#f2d50f\" stroke=\"#000\" stroke-width=\"0.2\"/>\n";
  svg += "  <line x1=\"" + number(margin + circumference) + "\" y1=\"" + number(margin) + "\" x2=\"" +
         number(margin + circumference) + "\" y2=\"" + number(margin + width) +
         "\" stroke=\"#000\" stroke-width=\"0.2\" stroke-dasharray=\"1,1\"/>\n";
  svg += "  <text x=\"" + number(margin + circumference + 1) + "\" y=\"" + number(margin + width / 2) +
         "\" font-size=\"3\" font-family=\"sans-serif\">glue</text>\n";
  // The strip starts 15 deg before 0 deg, so that no marker straddles its ends.
  const double start_rad = std::numbers::pi / 12.0;
  for (const BandMarker& m : spec.markers()) {
    double angle = std::fmod(m.angle_rad + start_rad, 2.0 * std::numbers::pi);
    if (angle < 0) angle += 2.0 * std::numbers::pi;
    const double along = margin + mToMm(spec.radius_m) * angle;
    const double across = ring_a + (m.ring == 'a' ? 0.0 : mToMm(spec.ring_spacing_m));
    const char* fill = m.colour == MarkerColour::kGreen ? "#1faa2e" : "#d81f1f";
    svg += "  <rect x=\"" + number(along - marker / 2) + "\" y=\"" + number(across - marker / 2) +
           "\" width=\"" + number(marker) + "\" height=\"" + number(marker) + "\" fill=\"" + fill + "\"/>\n";
  }
  // A 50 mm scale bar to check the print.
  const double bar_y = margin + width + 10.0;
  svg += "  <rect x=\"" + number(margin) + "\" y=\"" + number(bar_y) +
         "\" width=\"50\" height=\"2\" fill=\"#000\"/>\n";
  svg +=
      "  <text x=\"" + number(margin + 52) + "\" y=\"" + number(bar_y + 2) +
      "\" font-size=\"3.5\" font-family=\"sans-serif\">50 mm: check with a ruler. Ring A on top; the green "
      "marker is 0 deg</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace hx::vision
