// SPDX-License-Identifier: MIT
#include "inventor/model_mesh.h"

#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoShape.h>

#include "core/error.h"
#include "inventor/coin.h"

namespace hx::inventor {
namespace {

struct Collected {
  TriangleMesh mesh;
};

void addTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* a, const SoPrimitiveVertex* b,
                 const SoPrimitiveVertex* c) {
  auto& mesh = static_cast<Collected*>(data)->mesh;
  const SbMatrix& to_root = action->getModelMatrix();
  const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const SoPrimitiveVertex* v : {a, b, c}) {
    SbVec3f p;
    to_root.multVecMatrix(v->getPoint(), p);
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  mesh.triangles.push_back({first, first + 1, first + 2});
}

}  // namespace

TriangleMesh trianglesOf(SoNode* root) {
  Collected collected;
  SoCallbackAction action;
  action.addTriangleCallback(SoShape::getClassTypeId(), addTriangle, &collected);
  action.apply(root);
  return collected.mesh;
}

TriangleMesh readModelMesh(const std::filesystem::path& file) {
  auto root = readInventorFile(file);
  TriangleMesh mesh = trianglesOf(root.get());
  if (mesh.triangles.empty()) {
    throw FileError(
        {file, std::nullopt, std::nullopt},
        "the model has no triangles (only lines, points or text): a touched object needs surfaces");
  }
  return mesh;
}

}  // namespace hx::inventor
