// SPDX-License-Identifier: MIT
#include "io/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.h"

namespace hx::io {
namespace {

Transform3 transformOf(const aiMatrix4x4& m) {
  Transform3 T = Transform3::Identity();
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 4; ++c) T.matrix()(r, c) = m[r][c];
  }
  return T;
}

// Every mesh below `node`, placed by the node transforms on the way down. A COLLADA file
// places its parts by nodes; the scale it gives (its <unit>) is one of them.
void collect(const aiScene& scene, const aiNode& node, const Transform3& T_root_parent, TriangleMesh& mesh) {
  const Transform3 T_root_node = T_root_parent * transformOf(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& part = *scene.mMeshes[node.mMeshes[i]];
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      mesh.vertices.push_back(T_root_node * Vector3(p.x, p.y, p.z));
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines, left by the triangulation
      mesh.triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect(scene, *node.mChildren[i], T_root_node, mesh);
}

}  // namespace

TriangleMesh importMesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw FileError({file, {}, {}},
                    std::string("is not a mesh that assimp can read: ") + importer.GetErrorString());
  }
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, Transform3::Identity(), mesh);
  if (mesh.triangles.empty()) throw FileError({file, {}, {}}, "holds no triangles; expected a surface mesh");
  return mesh;
}

}  // namespace hx::io
