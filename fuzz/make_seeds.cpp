/// @file make_seeds.cpp
/// Writes the seed corpora of the fuzz targets: a small valid capability map (plus a copy without
/// a workspace box) for fuzz_capability_map_loader, and a tetrahedron, a cube and a degenerate
/// mesh in the input layout of fuzz_mesh_pointshell. Usage: igmp_fuzz_make_seeds <dir>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "igmp/sampling/capability_map_io.hpp"

namespace {

void write(const std::filesystem::path& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

igmp::CapabilityMap small_map(bool with_workspace) {
  igmp::CapabilityMapSettings s;
  s.voxel_size = 0.25;
  s.direction_count = 20;
  s.roll_bin_count = 4;  // 80 bins: 2 words per voxel, 48 spare bits
  if (with_workspace)
    s.workspace =
        Eigen::AlignedBox3d(igmp::Vector3(-0.5, -0.5, -0.5), igmp::Vector3(0.5, 0.5, 0.5));
  igmp::CapabilityMapGrid g;
  g.voxel_size = s.voxel_size;
  g.origin = igmp::Vector3(-0.5, -0.5, -0.5);
  g.dims = {4, 4, 4};
  std::vector<std::uint32_t> occupied{0, 5, 21, 42, 63};
  std::vector<std::uint64_t> words;
  for (std::size_t b = 0; b < occupied.size(); ++b) {
    words.push_back(0x9e3779b97f4a7c15ull * (b + 1));
    words.push_back((0xffffull >> b) & 0xffffull);
  }
  return igmp::CapabilityMap(s, g, 0x1234abcdull, occupied, words);
}

void mesh_seed(const std::filesystem::path& path, std::uint8_t flags,
               const std::vector<std::array<int, 3>>& vertices_mm,
               const std::vector<std::array<std::uint8_t, 3>>& triangles) {
  std::vector<std::uint8_t> b{flags, 63, static_cast<std::uint8_t>(vertices_mm.size())};
  for (const auto& v : vertices_mm)
    for (const int c : v) {
      const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(c));
      b.push_back(static_cast<std::uint8_t>(u & 0xffu));
      b.push_back(static_cast<std::uint8_t>(u >> 8));
    }
  for (const auto& t : triangles) b.insert(b.end(), t.begin(), t.end());
  write(path, b.data(), b.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir / "capability_map");
  std::filesystem::create_directories(dir / "mesh");
  for (const bool ws : {true, false}) {
    const std::vector<std::byte> image = igmp::serialize_capability_map(small_map(ws));
    write(dir / "capability_map" / (ws ? "small_with_box.capmap" : "small.capmap"), image.data(),
          image.size());
  }
  mesh_seed(dir / "mesh" / "tetrahedron_knn8", 0x08 | (2 << 5),
            {{0, 0, 0}, {50, 0, 0}, {0, 50, 0}, {0, 0, 50}},
            {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  mesh_seed(dir / "mesh" / "cube_radius", 0x00 | (3 << 5),
            {{-20, -20, -20},
             {20, -20, -20},
             {20, 20, -20},
             {-20, 20, -20},
             {-20, -20, 20},
             {20, -20, 20},
             {20, 20, 20},
             {-20, 20, 20}},
            {{0, 2, 1},
             {0, 3, 2},
             {4, 5, 6},
             {4, 6, 7},
             {0, 1, 5},
             {0, 5, 4},
             {1, 2, 6},
             {1, 6, 5},
             {2, 3, 7},
             {2, 7, 6},
             {3, 0, 4},
             {3, 4, 7}});
  mesh_seed(dir / "mesh" / "degenerate", 0x04, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},
            {{0, 1, 2}, {0, 0, 9}});
  return 0;
}
