/// @file fuzz_mesh_pointshell.cpp
/// libFuzzer target: pointshell construction from arbitrary triangle meshes (area sampling), and
/// the mesh check orient_mesh followed by the vertex pointshell, the mesh object's pointshell
/// (make_mesh_object_pointshell) and its collision margin (padded).
///
/// Input layout (missing bytes read as zero):
///   byte 0      flags: bits 0-3 k_nearest (0 = radius graph), bit 4 raw-double vertices,
///               bits 5-7 spacing exponent (spacing = 10^-(1 + e/2) m)
///   byte 1      sample count - 1 (1..256 samples; bounded so each run stays fast)
///   byte 2      vertex count (0..255)
///   vertices    3 coordinates each: raw IEEE-754 doubles (any bit pattern, NaN/inf/huge/denormal
///               included) when bit 4 is set, else int16 millimetres (well-formed small meshes)
///   rest        triangles, 3 bytes each: vertex indices, possibly out of range
/// The only acceptable outcomes are a Pointshell satisfying its invariants, an oriented mesh whose
/// indices are valid and which a second orient_mesh leaves unchanged, a padded mesh with the same
/// triangles and finite vertices moved by at most 5 margins, or igmp::InvalidArgumentError;
/// anything else is a finding.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <variant>

#include "igmp/geometry/mesh_orientation.hpp"
#include "igmp/geometry/pointshell_generators.hpp"

namespace {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  double millimetres() {
    const auto lo = static_cast<std::uint16_t>(byte());
    const auto hi = static_cast<std::uint16_t>(byte());
    return static_cast<double>(
               static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)))) *
           1e-3;
  }
  [[nodiscard]] std::size_t remaining() const { return pos_ < size_ ? size_ - pos_ : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

void check_invariants(const igmp::Pointshell& shell) {
  if (shell.size() == 0 || !(shell.torque_length() > 0.0) || !std::isfinite(shell.torque_length()))
    std::abort();
  const auto& offsets = shell.neighbor_offsets();
  if (offsets.size() != shell.size() + 1) std::abort();
  for (std::size_t i = 0; i < shell.size(); ++i) {
    if (!shell.point(i).allFinite()) std::abort();
    if (std::abs(shell.normal(i).norm() - 1.0) > 1e-9) std::abort();
    for (const std::uint32_t j : shell.neighbors(i))
      if (j >= shell.size() || j == i) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  const std::uint8_t flags = in.byte();
  igmp::PointshellSettings settings;
  settings.k_nearest = flags & 0x0fu;
  const bool raw = (flags & 0x10u) != 0;
  settings.spacing = std::pow(10.0, -(1.0 + 0.5 * static_cast<double>(flags >> 5)));
  const std::size_t count = std::size_t{in.byte()} + 1;
  const std::size_t vertex_count = in.byte();
  igmp::TriangleMesh mesh;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    igmp::Vector3 p;
    for (int a = 0; a < 3; ++a) p[a] = raw ? in.raw_double() : in.millimetres();
    mesh.vertices.push_back(p);
  }
  while (in.remaining() >= 3) mesh.triangles.push_back({in.byte(), in.byte(), in.byte()});
  std::mt19937_64 rng(size);
  try {
    check_invariants(igmp::make_mesh_pointshell(mesh, rng, settings, count));
  } catch (const igmp::InvalidArgumentError&) {
    // the expected rejection of a bad mesh
  }
  try {
    igmp::MeshReport report;
    const igmp::TriangleMesh oriented = igmp::orient_mesh(mesh, {}, &report);
    if (oriented.triangles.size() != report.triangles || oriented.triangles.empty() ||
        report.triangles + report.zero_area_triangles != mesh.triangles.size())
      std::abort();
    for (const auto& t : oriented.triangles)
      for (const std::uint32_t v : t)
        if (v >= oriented.vertices.size()) std::abort();
    igmp::MeshReport again;
    if (igmp::orient_mesh(oriented, {}, &again).triangles != oriented.triangles ||
        again.flipped != 0)
      std::abort();
    try {
      check_invariants(igmp::make_mesh_vertex_pointshell(oriented));
    } catch (const igmp::InvalidArgumentError&) {
      // normals that cancel at a vertex (a fold)
    }
    // The mesh as an object: its collision margin keeps the triangles and moves every vertex by
    // at most 5 margins; its pointshell (vertices or resampled, at a spacing that bounds the
    // sample count) satisfies the invariants.
    try {
      constexpr double kMargin = 0.005;
      const igmp::Shape grown =
          igmp::padded(igmp::Shape{oriented, Eigen::Isometry3d::Identity(), "mesh"}, kMargin);
      const auto& g = std::get<igmp::TriangleMesh>(grown.geometry);
      if (g.triangles != oriented.triangles || g.vertices.size() != oriented.vertices.size())
        std::abort();
      for (std::size_t v = 0; v < g.vertices.size(); ++v)
        if (!g.vertices[v].allFinite() ||
            (g.vertices[v] - oriented.vertices[v]).norm() > 5.0 * kMargin * (1.0 + 1e-9))
          std::abort();
    } catch (const igmp::InvalidArgumentError&) {
      // normals that cancel at a vertex
    }
    try {
      Eigen::AlignedBox3d box;
      for (const auto& v : oriented.vertices) box.extend(v);
      igmp::PointshellSettings object = settings;
      object.mesh_shell = static_cast<igmp::MeshShell>(flags % 3);
      object.spacing = std::max(settings.spacing, box.diagonal().norm() / 20.0);
      if (std::isfinite(object.spacing))
        check_invariants(igmp::make_mesh_object_pointshell(oriented, object));
    } catch (const igmp::InvalidArgumentError&) {
      // a fold, a mesh too coarse for kVertices, a spacing the shell cannot take
    }
  } catch (const igmp::InvalidArgumentError&) {
    // the expected rejection of a bad mesh
  }
  return 0;
}
