// SPDX-License-Identifier: MIT
/// @file A 3D model as triangles: any file Coin reads (Open Inventor .iv, ASCII or binary;
/// VRML .wrl) taken apart by Coin's own tessellation, every shape in the root's frame.
#pragma once

#include <Inventor/nodes/SoNode.h>

#include <filesystem>

#include "core/triangle_mesh.h"

namespace hx::inventor {

/// Every triangle Coin generates for the shapes under `root` (faces, strips, cubes, spheres,
/// ...), in the root's frame and the file's units. Lines, points and text give none.
TriangleMesh trianglesOf(SoNode* root);

/// Reads a model file and takes it apart into triangles.
/// @throws hx::FileError when Coin cannot read the file, or it holds no triangles (naming
///   the file and what it does hold).
TriangleMesh readModelMesh(const std::filesystem::path& file);

}  // namespace hx::inventor
