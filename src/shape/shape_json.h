// SPDX-License-Identifier: MIT
/// @file A fitted shape as JSON, the contract of `hx fit --json`, report.json's `shape` and
/// the window's export: {"shape", "primitives": [{size_mm, epsilon, t_mm, q_wxyz}], "rms_mm",
/// "inliers", "points"}, each primitive posed in the cloud's frame as p = R(q_wxyz) p_local + t_mm.
#pragma once

#include <nlohmann/json.hpp>

#include "shape/shape_fit.h"

namespace hx::shape {

nlohmann::ordered_json primitiveJson(const Primitive& primitive);
nlohmann::ordered_json shapeFitJson(const ShapeFit& fit);

}  // namespace hx::shape
