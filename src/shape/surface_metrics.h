// SPDX-License-Identifier: MIT
/// @file How close a fitted surface is to the true one, from points sampled on both: the
/// symmetric Chamfer distance, the F-score at a tolerance, and how much of the truth the
/// contacts covered. Surfaces are sampled uniformly by area, so no part counts more for
/// being finely meshed.
#pragma once

#include <cstdint>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"

namespace hx::shape {

/// `count` points spread uniformly over the mesh's area (the same `seed`, the same points).
std::vector<Vector3> sampleSurface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed = 1);

/// The mean of the two mean nearest distances, from `a` to `b` and from `b` to `a` (metres).
double chamferDistance(const std::vector<Vector3>& a, const std::vector<Vector3>& b);

/// The Chamfer distance between two surfaces: `samples` points of each against forty times as
/// many of the other, so the sampling's own gaps add little (a ball of 50 mm at the default:
/// 0.2 mm).
double chamferDistance(const TriangleMesh& a, const TriangleMesh& b, std::size_t samples = 5000);

/// The F-score at `tolerance_m` of `fitted` against `truth`: the harmonic mean of precision
/// (the share of fitted points within the tolerance of the truth) and recall (the share of
/// true points within it of the fit). 0 when either side is empty.
double fScore(const std::vector<Vector3>& fitted, const std::vector<Vector3>& truth, double tolerance_m);

/// The share of `truth` points within `tolerance_m` of a contact.
double coverage(const std::vector<Vector3>& truth, const std::vector<Vector3>& contacts, double tolerance_m);

}  // namespace hx::shape
