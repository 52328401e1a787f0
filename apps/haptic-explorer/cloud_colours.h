// SPDX-License-Identifier: MIT
/// @file How the window colours contact points: by the finger that touched, or by the
/// signed distance to the fitted plane (red below, green above, as in the paper's figure 6).
#pragma once

#include "inventor/cloud_graph.h"

namespace hx::gui {

enum class Colouring { kByFinger, kBySignedDistance };

/// One colour per finger (thumb orange, index red, middle blue, ring green, little violet);
/// white for an unknown finger (-1).
inventor::Rgb fingerColour(int finger);
/// Red below the plane, green above, the stronger the further, full at two sigma; grey on it.
inventor::Rgb signedDistanceColour(double distance_m, double sigma_m);
/// Selected points, whatever the colouring.
inline const inventor::Rgb kSelectedColour{1.0f, 0.95f, 0.2f};

}  // namespace hx::gui
