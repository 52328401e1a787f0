// SPDX-License-Identifier: MIT
/// @file Point cloud files other tools open: PLY (binary little-endian or ASCII), PCD v0.7
/// (binary, binary_compressed or ASCII), XYZ and CSV. Positions are written in millimetres; non-finite points
/// are never written; every writer goes through a temporary file and an atomic rename, so a failed export
/// never damages an existing file. The readers accept what PCL, CloudCompare, MeshLab and Open3D write for
/// point clouds, and name the file, the line or byte, and what was expected when a file is malformed.
#pragma once

#include <filesystem>
#include <string>

#include "core/point_cloud.h"

namespace hx::io {

enum class CloudFormat { kPly, kPcd, kXyz, kCsv };

/// The format of a file name's extension (.ply, .pcd, .xyz, .csv).
/// @throws std::invalid_argument for any other.
CloudFormat cloudFormatOf(const std::filesystem::path& file);

struct CloudWriteOptions {
  bool ascii = false;       ///< PLY and PCD only; XYZ and CSV are always text
  bool compressed = false;  ///< PCD only: DATA binary_compressed (LZF), as PCL writes it
  std::string comment = "Haptic Explorer contact points; millimetres; world frame (table top z = 0, z up)";
};

/// The file's bytes in `format`: PLY and PCD carry every scalar as a property or field, CSV
/// as a column, XYZ only the positions. Points with a non-finite coordinate are left out.
std::string cloudBytes(const PointCloud& cloud, CloudFormat format, const CloudWriteOptions& options = {});

/// Writes a cloud in the format of the file's extension.
/// @throws std::invalid_argument for an empty cloud (no finite point) or attributes of the
///   wrong length; hx::FileError when the file cannot be written.
void writePointCloud(const PointCloud& cloud, const std::filesystem::path& file,
                     const CloudWriteOptions& options = {});

/// What a reader left out of the points a file holds.
struct CloudReadReport {
  std::size_t points_in_file = 0;
  /// Points with a NaN or infinite coordinate (a depth camera's pixel without depth), left out.
  std::size_t without_coordinates = 0;
  /// "4 of 6 points kept: 2 had no coordinates"; empty when every point was kept.
  std::string summary() const;
};

/// Reads a PLY (ASCII, binary little- or big-endian) or PCD (ASCII, binary or
/// binary_compressed, organized or not) file, or XYZ or CSV as written here. Positions are taken as
/// millimetres. Other vertex properties become scalars; faces and other elements are skipped. Points without
/// finite coordinates are left out, with their scalars, and counted in `report`.
/// @throws hx::FileError naming the file, line or byte and what was expected.
PointCloud readPointCloud(const std::filesystem::path& file, CloudReadReport* report = nullptr);

}  // namespace hx::io
