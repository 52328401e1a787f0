// SPDX-License-Identifier: MIT
#include "explore/cloud_colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hx::explore {

Rgb fingerColour(int finger) {
  static const std::array<Rgb, 5> kColours{Rgb(1.0f, 0.55f, 0.1f), Rgb(0.95f, 0.15f, 0.1f),
                                           Rgb(0.2f, 0.45f, 1.0f), Rgb(0.15f, 0.8f, 0.3f),
                                           Rgb(0.75f, 0.35f, 0.95f)};
  if (finger < 0 || finger >= static_cast<int>(kColours.size())) return {0.95f, 0.95f, 0.95f};
  return kColours[static_cast<std::size_t>(finger)];
}

Rgb signedDistanceColour(double distance_m, double sigma_m) {
  Rgb on_plane(0.6f, 0.6f, 0.6f);
  if (!std::isfinite(distance_m)) return on_plane;
  const double scale = sigma_m > 0.0 ? 2.0 * sigma_m : 1e-3;
  const float strength = static_cast<float>(std::clamp(std::abs(distance_m) / scale, 0.0, 1.0));
  const Rgb side = distance_m < 0.0 ? Rgb(0.95f, 0.1f, 0.08f) : Rgb(0.1f, 0.85f, 0.2f);
  return on_plane + strength * (side - on_plane);
}

}  // namespace hx::explore
