// SPDX-License-Identifier: MIT
/// @file A picture of a contact cloud as the paper's figure 6 shows it: a top view and a side
/// view, points coloured red below the fitted plane and green above, the true geometry in grey.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

#include "explore/analysis.h"

namespace hx::explore {

/// Two panels side by side: top (x right, y up) and side (x right, z up), in the plane fit's
/// own frame when the fit is valid so that "below" and "above" read at a glance.
cv::Mat plotCloud(const std::vector<Vector3>& points_world, const std::vector<Segment>& truth);

/// Writes the plot as PNG (atomically). @throws hx::FileError.
void writeCloudPlot(const std::vector<Vector3>& points_world, const std::vector<Segment>& truth,
                    const std::filesystem::path& file);

}  // namespace hx::explore
