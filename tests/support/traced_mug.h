// SPDX-License-Identifier: MIT
/// @file The shipped mug as the simulated operator traces it, for the decomposition's tests
/// and benchmark: points along its strokes, and whether a fit gave its handle a part.
#pragma once

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "shape/shape_fit.h"
#include "sim/scenario.h"

namespace hx::testing {

/// Points along the strokes, `spacing_m` apart, each moved by Gaussian noise of `noise_m` per
/// coordinate (none when 0).
inline std::vector<Vector3> pointsAlong(const std::vector<sim::Stroke>& strokes, double spacing_m,
                                        double noise_m = 0.0, std::uint64_t seed = 1) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, noise_m > 0.0 ? noise_m : 1.0);
  std::vector<Vector3> points;
  for (const sim::Stroke& stroke : strokes) {
    for (std::size_t i = 1; i < stroke.size(); ++i) {
      const Vector3 step = stroke[i] - stroke[i - 1];
      const int count = std::max(1, static_cast<int>(step.norm() / spacing_m));
      for (int k = 0; k < count; ++k) {
        Vector3 p = stroke[i - 1] + step * (static_cast<double>(k) / count);
        if (noise_m > 0.0) p += Vector3(noise(random), noise(random), noise(random));
        points.push_back(p);
      }
    }
  }
  return points;
}

/// Whether one solid of the fit holds most of the mug's handle contacts (those on the +x side
/// beyond its body's 27.5 mm, where the shipped scenario stands it), at least 70 %, and little
/// else (at least 80 % of its contacts are on the handle). `counts` says how many there were.
inline bool hasHandlePart(const shape::ShapeFit& fit, const std::vector<Vector3>& contacts,
                          std::string* counts = nullptr) {
  const auto on_handle = [](const Vector3& p) { return p.x() > 0.029; };
  std::size_t handle_contacts = 0;
  for (const Vector3& p : contacts) handle_contacts += on_handle(p);
  bool handle_part = false;
  for (std::size_t k = 0; k < fit.primitives.size(); ++k) {
    if (fit.primitives[k].cavity) continue;
    std::size_t members = 0, on_it = 0;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      if (fit.parts[i] != static_cast<int>(k)) continue;
      ++members;
      on_it += on_handle(contacts[i]);
    }
    handle_part = handle_part || (on_it >= 0.7 * static_cast<double>(handle_contacts) &&
                                  on_it >= 0.8 * static_cast<double>(members));
  }
  if (counts) {
    *counts = std::to_string(handle_contacts) + " of " + std::to_string(contacts.size()) +
              " contacts on the handle, " + std::to_string(fit.primitives.size()) + " parts";
  }
  return handle_part;
}

inline bool hasCavity(const shape::ShapeFit& fit) {
  return std::any_of(fit.primitives.begin(), fit.primitives.end(),
                     [](const shape::Primitive& primitive) { return primitive.cavity; });
}

}  // namespace hx::testing
