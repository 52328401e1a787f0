// SPDX-License-Identifier: MIT
// Meshes as other tools write them, read through assimp: the same tetrahedron as ASCII STL and
// as Wavefront OBJ, and a file that is no mesh named with assimp's reason.
#include "io/mesh_import.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/temporary_directory.h"

namespace hx::io {
namespace {

// The unit tetrahedron's four faces, outward.
constexpr const char* kStl =
    "solid tetra\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "endsolid tetra\n";
constexpr const char* kObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(MeshImport, TheSameTetrahedronFromStlAndObj) {
  const testing::TemporaryDirectory folder;
  writeFileAtomically(folder / "tetra.stl", kStl);
  writeFileAtomically(folder / "tetra.obj", kObj);
  for (const char* name : {"tetra.stl", "tetra.obj"}) {
    const TriangleMesh mesh = importMesh(folder / name);
    EXPECT_EQ(mesh.triangles.size(), 4u) << name;
    const auto [low, high] = mesh.bounds();
    EXPECT_EQ(low, Vector3::Zero()) << name;
    EXPECT_EQ(high, Vector3::Ones()) << name;
    // Three right triangles of area 1/2 and an equilateral one of side sqrt(2).
    EXPECT_NEAR(mesh.area(), 1.5 + std::sqrt(3.0) / 2.0, 1e-6) << name;
  }
}

TEST(MeshImport, WhatIsNoMeshIsNamedWithTheReason) {
  const testing::TemporaryDirectory folder;
  writeFileAtomically(folder / "notes.stl", "these are not triangles\n");
  try {
    importMesh(folder / "notes.stl");
    FAIL() << "no error";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("notes.stl"), std::string::npos) << error.what();
  }
  EXPECT_THROW(importMesh(folder / "missing.dae"), FileError);
}

}  // namespace
}  // namespace hx::io
