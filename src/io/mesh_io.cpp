// SPDX-License-Identifier: MIT
#include "io/mesh_io.h"

#include <bit>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"

namespace hx::io {
namespace {

template <typename T>
void appendLittleEndian(std::string& bytes, T value) {
  static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian machine");
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string plyBytes(const TriangleMesh& mesh, bool ascii) {
  std::string bytes = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
                      " 1.0\ncomment Haptic Explorer fitted surface; millimetres\nelement vertex " +
                      std::to_string(mesh.vertices.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                      std::to_string(mesh.triangles.size()) +
                      "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vector3& v : mesh.vertices) {
    if (ascii) {
      bytes += fixedText(mToMm(v.x()), 4) + " " + fixedText(mToMm(v.y()), 4) + " " +
               fixedText(mToMm(v.z()), 4) + "\n";
    } else {
      for (int i = 0; i < 3; ++i) appendLittleEndian(bytes, static_cast<float>(mToMm(v[i])));
    }
  }
  for (const auto& t : mesh.triangles) {
    if (ascii) {
      bytes += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    } else {
      appendLittleEndian(bytes, static_cast<std::uint8_t>(3));
      for (std::uint32_t index : t) appendLittleEndian(bytes, static_cast<std::int32_t>(index));
    }
  }
  return bytes;
}

std::string inventorBytes(const TriangleMesh& mesh) {
  std::string text =
      "#Inventor V2.1 ascii\n\n# Haptic Explorer fitted surface; millimetres\nSeparator {\n"
      "  ShapeHints { vertexOrdering COUNTERCLOCKWISE shapeType SOLID }\n  Coordinate3 {\n    point [\n";
  for (const Vector3& v : mesh.vertices) {
    text += "      " + fixedText(mToMm(v.x()), 4) + " " + fixedText(mToMm(v.y()), 4) + " " +
            fixedText(mToMm(v.z()), 4) + ",\n";
  }
  text += "    ]\n  }\n  IndexedFaceSet {\n    coordIndex [\n";
  for (const auto& t : mesh.triangles) {
    text += "      " + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
            ", -1,\n";
  }
  text += "    ]\n  }\n}\n";
  return text;
}

}  // namespace

std::string meshBytes(const TriangleMesh& mesh, const std::filesystem::path& file, bool ascii) {
  if (mesh.triangles.empty()) throwInvalidArgument("hx::io::writeMesh()", "the mesh has no triangles");
  const std::string extension = file.extension().string();
  if (extension == ".ply") return plyBytes(mesh, ascii);
  if (extension == ".iv") return inventorBytes(mesh);
  throwInvalidArgument("hx::io::writeMesh()", expectedGot("a .ply or .iv file", "'" + file.string() + "'"));
}

void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& file, bool ascii) {
  writeFileAtomically(file, meshBytes(mesh, file, ascii));
}

}  // namespace hx::io
