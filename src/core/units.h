// SPDX-License-Identifier: MIT
/// @file Unit conversions at the edges: the libraries work in SI (metres, radians, seconds),
/// files and people in millimetres and degrees.
#pragma once

#include <cmath>
#include <numbers>

namespace hx {

inline constexpr double kMetresPerMillimetre = 1e-3;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

constexpr double mmToM(double millimetres) { return millimetres * kMetresPerMillimetre; }
constexpr double mToMm(double metres) { return metres / kMetresPerMillimetre; }
constexpr double degToRad(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double radToDeg(double radians) { return radians / kRadiansPerDegree; }

/// `value` to a multiple of `step`, as the short decimal it is (9.216, not 9.216000000000001).
inline double roundTo(double value, double step) {
  if (step >= 1.0) return std::round(value / step) * step;
  // Divide by the inverse step, itself rounded to a whole number (1e-9 has no exact inverse):
  // a multiple of 0.001 then prints as written.
  const double per_unit = std::round(1.0 / step);
  return std::round(value * per_unit) / per_unit;
}

namespace literals {
/// `40.0_mm` is 0.04 (metres); `30.0_deg` is pi/6 (radians).
constexpr double operator""_mm(long double v) { return mmToM(static_cast<double>(v)); }
constexpr double operator""_mm(unsigned long long v) { return mmToM(static_cast<double>(v)); }
constexpr double operator""_deg(long double v) { return degToRad(static_cast<double>(v)); }
constexpr double operator""_deg(unsigned long long v) { return degToRad(static_cast<double>(v)); }
}  // namespace literals

}  // namespace hx
