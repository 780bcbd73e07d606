/// @file mesh_file.hpp
/// Triangle meshes of objects from files through assimp (target igmp::mesh): STL (binary and
/// ASCII), OBJ and PLY, and whatever else the installed assimp reads. Faces are triangulated,
/// node transforms applied, points and lines left out; vertices equal bit for bit after scaling
/// (with -0 read as +0) are merged (detail::VertexMerger) (files such as STL repeat every corner
/// per face), so the mesh keeps its triangle adjacency; then orient_mesh
/// (geometry/mesh_orientation.hpp) checks it and makes its windings consistent and outward. The
/// only place that includes assimp.
#pragma once

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/geometry/detail/vertex_merger.hpp"
#include "igmp/geometry/mesh_orientation.hpp"
#include "igmp/geometry/shapes.hpp"

namespace igmp {

/// Largest number of triangles a mesh file may hold (10^7: about 500 MB of binary STL).
inline constexpr std::size_t kMaxMeshFileTriangles = 10'000'000;

/// How load_mesh_file reads a file.
struct MeshFileSettings {
  /// Factor applied to every vertex (e.g. 0.001 for a file in millimetres). > 0; default 1.
  double scale = 1.0;
  /// The check and repair of the windings (orient_mesh; its defaults: repair on).
  MeshSettings orientation{};
};

/// Reads the mesh at `path` (see the file comment). Throws InvalidArgumentError naming the path
/// for a missing file, a file assimp cannot read (with assimp's message), a file without
/// triangles or with more than kMaxMeshFileTriangles, a bad scale, and for everything orient_mesh
/// rejects (non-finite vertices, no triangle of positive area, windings that cannot be made
/// consistent).
[[nodiscard]] inline MeshFile load_mesh_file(const std::filesystem::path& path,
                                             const MeshFileSettings& settings = {}) {
  const std::string name = path.string();
  require_positive(settings.scale, "settings.scale");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InvalidArgumentError(name, "no such file");
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (scene == nullptr)
    throw InvalidArgumentError(name, std::string("cannot be read: ") + importer.GetErrorString());
  MeshFile out;
  detail::VertexMerger merger(out.mesh.vertices);
  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh == nullptr || (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      if (++triangles > kMaxMeshFileTriangles)
        throw InvalidArgumentError(
            name, "has more than " + std::to_string(kMaxMeshFileTriangles) + " triangles");
      std::array<std::uint32_t, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const unsigned i = face.mIndices[c];
        if (i >= mesh->mNumVertices)
          throw InvalidArgumentError(name, "a face refers to vertex " + std::to_string(i) + " of " +
                                               std::to_string(mesh->mNumVertices));
        const aiVector3D& p = mesh->mVertices[i];
        tri[static_cast<std::size_t>(c)] =
            merger.index(settings.scale * Eigen::Vector3d(p.x, p.y, p.z));
      }
      out.mesh.triangles.push_back(tri);
    }
  }
  if (out.mesh.triangles.empty()) throw InvalidArgumentError(name, "holds no triangle");
  out.mesh = orient_mesh(out.mesh, settings.orientation, &out.report, name);
  return out;
}

/// load_mesh_file with only the scale set: the signature of a scene file's mesh loader
/// (SceneMeshLoader of io/yaml/scene_yaml.hpp), e.g. `load_scene_file(path,
/// load_scaled_mesh_file)`.
[[nodiscard]] inline MeshFile load_scaled_mesh_file(const std::filesystem::path& path,
                                                    double scale) {
  return load_mesh_file(path, {.scale = scale});
}

}  // namespace igmp
