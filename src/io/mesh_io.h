// SPDX-License-Identifier: MIT
/// @file Triangle meshes other tools open: PLY (binary little-endian, or ASCII) with a vertex
/// and a face element, as MeshLab, CloudCompare and Blender read it, and Open Inventor 2.1
/// ASCII (.iv), which Coin and SGI's viewers read. Vertices in millimetres, like the clouds.
/// Written atomically, as every file here.
#pragma once

#include <filesystem>
#include <string>

#include "core/triangle_mesh.h"

namespace hx::io {

/// The file's bytes: PLY for `.ply`, Inventor for `.iv`.
/// @throws std::invalid_argument for another extension or an empty mesh.
std::string meshBytes(const TriangleMesh& mesh, const std::filesystem::path& file, bool ascii = false);

/// @throws as meshBytes(); hx::FileError when the file cannot be written.
void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& file, bool ascii = false);

}  // namespace hx::io
