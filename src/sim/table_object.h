// SPDX-License-Identifier: MIT
/// @file The 3D objects a scenario stands on the table: their true surfaces in the world
/// frame (metres, z up, the table top z = 0), which the simulated fingers touch and every
/// shape figure is measured against.
#pragma once

#include <filesystem>
#include <optional>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "shape/superquadric.h"

namespace hx::sim {

/// Where an object stands: its footprint's centre on the table and its turn about z.
struct TablePose {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

/// A mesh scaled so that the largest extent of its bounding box is `size_m`, turned so that
/// its file's `up_in_file` axis is the world's z (Inventor and VRML models are drawn y up), and
/// stood on the table with its bounding box centred over the pose.
TriangleMesh placeOnTable(TriangleMesh mesh, double size_m, const TablePose& pose,
                          const Vector3& up_in_file = Vector3::UnitY());

/// A model file (anything Coin reads) placed on the table.
/// @throws hx::FileError when the model cannot be read or has no triangles.
TriangleMesh modelOnTable(const std::filesystem::path& file, double size_m, const TablePose& pose,
                          const Vector3& up_in_file = Vector3::UnitY());

/// A superquadric standing on the table: its z axis up, its lowest point on z = 0.
shape::Superquadric superquadricOnTable(const Vector3& size_m, const Eigen::Vector2d& epsilon,
                                        const TablePose& pose);

}  // namespace hx::sim
