// SPDX-License-Identifier: MIT
/// @file Meshes as other tools write them (STL, COLLADA .dae, Wavefront OBJ, PLY and the
/// other formats assimp reads), for the links of robot hands: every mesh of the file's scene
/// in the scene's root frame, triangulated, in the file's own units.
#pragma once

#include <filesystem>

#include "core/triangle_mesh.h"

namespace hx::io {

/// @throws hx::FileError naming the file and assimp's reason when it cannot be read, or when
///   it holds no triangles.
TriangleMesh importMesh(const std::filesystem::path& file);

}  // namespace hx::io
