// The mesh loader of the benchmark programs' scene files: every format assimp reads when the
// build has igmp::mesh (IGMP_BENCHMARKS_WITH_MESH), STL only otherwise.
#pragma once

#ifdef IGMP_BENCHMARKS_WITH_MESH
#include "igmp/io/mesh/mesh_file.hpp"
#endif
#include "igmp/io/yaml/scene_yaml.hpp"

namespace igmp::bench {

[[nodiscard]] inline SceneMeshLoader scene_mesh_loader() {
#ifdef IGMP_BENCHMARKS_WITH_MESH
  return load_scaled_mesh_file;
#else
  return load_stl_mesh_file;
#endif
}

}  // namespace igmp::bench
