// SPDX-License-Identifier: MIT
/// @file How a cloud's points are coloured for display: by the finger that touched, or by the
/// signed distance to the fitted plane (red below, green above, as in the paper's figure 6).
#pragma once

#include <Eigen/Core>

namespace hx::explore {

using Rgb = Eigen::Vector3f;  ///< 0..1 each

enum class Colouring { kByFinger, kBySignedDistance };

/// One colour per finger (thumb orange, index red, middle blue, ring green, little violet);
/// white for an unknown finger (-1).
Rgb fingerColour(int finger);
/// Red below the plane, green above, the stronger the further, full at two sigma; grey on it.
Rgb signedDistanceColour(double distance_m, double sigma_m);
/// Selected points, whatever the colouring.
inline const Rgb kSelectedColour{1.0f, 0.95f, 0.2f};

}  // namespace hx::explore
