/// @file mesh_orientation.hpp
/// Checks a triangle mesh before it becomes an object (its pointshell normals and its collision
/// geometry): finite vertices, valid indices, zero-area triangles left out, and one consistent
/// outward winding. Windings are made consistent by propagation over the triangle adjacency (a
/// triangle that shares an edge with an oriented one must run along that edge the other way), one
/// connected component at a time; a component then faces outward when its signed volume about its
/// own centroid is positive. Only edges of exactly two triangles carry the propagation; an edge
/// of one triangle (an open mesh) or of more (non-manifold) is counted in the report, and the
/// triangles on it are oriented through their other edges. Eigen only.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"
#include "igmp/geometry/shapes.hpp"

namespace igmp {

/// What orient_mesh found and did.
struct MeshReport {
  std::size_t vertices = 0;             ///< vertices of the input
  std::size_t triangles = 0;            ///< triangles kept (zero-area ones left out)
  std::size_t zero_area_triangles = 0;  ///< triangles left out: area <= MeshSettings::min_area
  std::size_t boundary_edges = 0;       ///< edges of one triangle: the mesh is open there
  std::size_t non_manifold_edges = 0;   ///< edges of more than two triangles
  std::size_t components = 0;           ///< edge-connected components
  std::size_t flipped = 0;              ///< triangles whose winding was reversed
  /// Closed two-manifold: every edge belongs to exactly two triangles.
  [[nodiscard]] bool watertight() const noexcept {
    return boundary_edges == 0 && non_manifold_edges == 0;
  }
};

/// A mesh that passed orient_mesh, and what the check found.
struct MeshFile {
  TriangleMesh mesh;
  MeshReport report;
};

/// What orient_mesh may do.
struct MeshSettings {
  /// Reverse the winding of triangles that disagree with their neighbours or of components that
  /// face inward. Default true; false makes any such triangle an error (the winding as given is
  /// then guaranteed to be consistent and outward).
  bool repair = true;
  /// Triangles of area at most this [m^2] are left out. >= 0; default 0 (exactly degenerate ones).
  double min_area = 0.0;
};

namespace detail {

/// An undirected edge (smaller vertex index first) and the triangle and corner it comes from.
struct MeshEdge {
  std::uint32_t a = 0, b = 0;
  std::uint32_t triangle = 0;
  bool forward = true;  ///< the triangle runs a -> b (else b -> a)
  [[nodiscard]] bool same_edge(const MeshEdge& o) const noexcept { return a == o.a && b == o.b; }
};

}  // namespace detail

/// The mesh with consistent outward windings and without zero-area triangles (see the file
/// comment); `report`, if given, receives what was found. Throws InvalidArgumentError naming
/// `argument` for an empty mesh, a non-finite vertex, an index out of range, no triangle of
/// positive area, a component whose windings cannot be made consistent (a non-orientable surface
/// such as a Moebius strip), or, without `repair`, any triangle that would have to be reversed.
[[nodiscard]] inline TriangleMesh orient_mesh(const TriangleMesh& mesh,
                                              const MeshSettings& settings = {},
                                              MeshReport* report = nullptr,
                                              const std::string& argument = "mesh") {
  require_non_negative(settings.min_area, "settings.min_area");
  if (mesh.vertices.empty()) throw InvalidArgumentError(argument + ".vertices", "is empty");
  if (mesh.triangles.empty()) throw InvalidArgumentError(argument + ".triangles", "is empty");
  if (mesh.vertices.size() > 0xffffffffu)
    throw InvalidArgumentError(argument + ".vertices", "more than 2^32 - 1");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    require_finite(mesh.vertices[i], argument + ".vertices[" + std::to_string(i) + "]");
  MeshReport r;
  r.vertices = mesh.vertices.size();
  TriangleMesh out;
  out.vertices = mesh.vertices;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (const std::uint32_t v : tri)
      if (v >= mesh.vertices.size())
        throw InvalidArgumentError(
            argument + ".triangles[" + std::to_string(t) + "]",
            "vertex index " + std::to_string(v) + " >= " + std::to_string(mesh.vertices.size()));
    const Vector3& p0 = mesh.vertices[tri[0]];
    const double area = 0.5 * (mesh.vertices[tri[1]] - p0).cross(mesh.vertices[tri[2]] - p0).norm();
    if (!(area > settings.min_area) || tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      ++r.zero_area_triangles;
      continue;
    }
    out.triangles.push_back(tri);
  }
  if (out.triangles.empty())
    throw InvalidArgumentError(argument, "has no triangle of positive area (" +
                                             std::to_string(mesh.triangles.size()) +
                                             " degenerate)");
  r.triangles = out.triangles.size();

  // Edges sorted by vertex pair: equal edges become neighbours in the list.
  std::vector<detail::MeshEdge> edges;
  edges.reserve(3 * out.triangles.size());
  for (std::size_t t = 0; t < out.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t u = out.triangles[t][c], v = out.triangles[t][(c + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), static_cast<std::uint32_t>(t), u < v});
    }
  std::sort(edges.begin(), edges.end(), [](const detail::MeshEdge& x, const detail::MeshEdge& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.triangle < y.triangle;
  });
  // Adjacency: for each triangle, (neighbour, same_direction) over edges of exactly two
  // triangles.
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> adjacent(out.triangles.size());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].same_edge(edges[i])) ++j;
    const std::size_t count = j - i;
    if (count == 1) ++r.boundary_edges;
    if (count > 2) ++r.non_manifold_edges;
    if (count == 2) {
      // Two triangles agree along an edge when they run along it in opposite directions.
      const bool same_direction = edges[i].forward == edges[i + 1].forward;
      adjacent[edges[i].triangle].emplace_back(edges[i + 1].triangle, same_direction);
      adjacent[edges[i + 1].triangle].emplace_back(edges[i].triangle, same_direction);
    }
    i = j;
  }

  // Propagation: flip[t] says whether triangle t is reversed relative to its component's seed.
  constexpr std::uint8_t kUnset = 2;
  std::vector<std::uint8_t> flip(out.triangles.size(), kUnset);
  std::vector<std::uint32_t> queue, component, component_vertices;
  std::vector<std::uint8_t> in_component(out.vertices.size(), 0);
  for (std::size_t seed = 0; seed < out.triangles.size(); ++seed) {
    if (flip[seed] != kUnset) continue;
    ++r.components;
    flip[seed] = 0;
    queue.assign(1, static_cast<std::uint32_t>(seed));
    component.clear();
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t t = queue[head];
      component.push_back(t);
      for (const auto& [n, same_direction] : adjacent[t]) {
        // Same direction along the shared edge: the neighbour needs the other flip state.
        const std::uint8_t wanted = same_direction ? (flip[t] ^ 1u) : flip[t];
        if (flip[n] == kUnset) {
          flip[n] = wanted;
          queue.push_back(n);
        } else if (flip[n] != wanted) {
          throw InvalidArgumentError(
              argument, "its windings cannot be made consistent: triangles " + std::to_string(t) +
                            " and " + std::to_string(n) +
                            " (after zero-area ones are left out) contradict each "
                            "other (a non-orientable surface)");
        }
      }
    }
    // Outward: the signed volume about the centroid of the component's vertices (each counted
    // once, in index order, so that the centre does not depend on the windings and a second
    // pass sees the volume exactly negated by the flips), with the flips applied.
    component_vertices.clear();
    for (const std::uint32_t t : component)
      for (const std::uint32_t v : out.triangles[t])
        if (!in_component[v]) {
          in_component[v] = 1;
          component_vertices.push_back(v);
        }
    std::sort(component_vertices.begin(), component_vertices.end());
    Vector3 centre = Vector3::Zero();
    for (const std::uint32_t v : component_vertices) {
      centre += out.vertices[v];
      in_component[v] = 0;
    }
    centre /= static_cast<double>(component_vertices.size());
    double volume = 0.0;
    for (const std::uint32_t t : component) {
      const auto& tri = out.triangles[t];
      const Vector3 a = out.vertices[tri[0]] - centre, b = out.vertices[tri[1]] - centre,
                    c = out.vertices[tri[2]] - centre;
      const double v = a.dot(b.cross(c));
      volume += flip[t] ? -v : v;
    }
    if (volume < 0.0)
      for (const std::uint32_t t : component) flip[t] ^= 1u;
  }
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    if (!flip[t]) continue;
    if (!settings.repair)
      throw InvalidArgumentError(argument, "triangle " + std::to_string(t) +
                                               " is wound against its neighbours or inward "
                                               "(settings.repair is off)");
    std::swap(out.triangles[t][1], out.triangles[t][2]);
    ++r.flipped;
  }
  if (report != nullptr) *report = r;
  return out;
}

}  // namespace igmp
