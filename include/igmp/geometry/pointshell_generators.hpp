/// @file pointshell_generators.hpp
/// Pointshells of the thesis' objects (chapter 6): a cylinder (soda can), a superellipsoid (shampoo
/// bottle, a rounded box), a sphere, and area-uniform samples of any triangle mesh. Object frame:
/// origin at the object centre, z = the main axis.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/core/types.hpp"
#include "igmp/geometry/detail/neighbor_graph.hpp"
#include "igmp/geometry/pointshell.hpp"
#include "igmp/geometry/shapes.hpp"
#include "igmp/geometry/superellipsoid.hpp"

namespace igmp {

/// Which points a triangle-mesh object gets (make_mesh_object_pointshell).
enum class MeshShell {
  /// The mesh's own vertices when the mesh is fine enough for `spacing` (no edge longer than
  /// 2 spacing, at most 4 times as many vertices as area / spacing^2), resampled otherwise.
  kAuto,
  /// The mesh's own vertices, normals and edges (make_mesh_vertex_pointshell); a mesh with an
  /// edge longer than 2 spacing is an error.
  kVertices,
  /// Area-uniform samples at `spacing` (make_mesh_pointshell with a fixed seed).
  kResampled,
};

/// Sampling density and neighbor graph of the generated pointshells.
struct PointshellSettings {
  /// Target distance between neighboring surface points (m). > 0; default 0.004, the library's
  /// choice: ~2000 points on the soda can, fine enough for regions of tens of points under a
  /// fingertip and coarse enough for fast region growing (see BM_IcrRegionGrowing in
  /// benchmarks/micro/bench_grasp_analysis.cpp).
  double spacing = 0.004;
  /// Neighbor radius as a multiple of `spacing`. > 0 when k_nearest is 0; default 1.6, which links
  /// the 6-8 nearest points on a regular grid.
  double neighbor_radius_factor = 1.6;
  /// If > 0, link k nearest neighbors instead of a radius (symmetrised; see NeighborSettings).
  /// Default 0, the radius graph, which suits the regular shells generated here.
  std::size_t k_nearest = 0;
  /// The points of a mesh object (make_mesh_object_pointshell). Default kAuto.
  MeshShell mesh_shell = MeshShell::kAuto;
};

// TriangleMesh (vertices + outward-wound triangles) is defined in geometry/shapes.hpp.

namespace detail {

inline void validate_pointshell_settings(const PointshellSettings& s) {
  require_positive(s.spacing, "settings.spacing");
  if (s.k_nearest == 0)
    require_positive(s.neighbor_radius_factor, "settings.neighbor_radius_factor");
}

inline NeighborSettings neighbor_settings(const PointshellSettings& s) {
  return {s.spacing * s.neighbor_radius_factor, s.k_nearest};
}

/// Guards against a spacing so small that the shell would exhaust memory.
inline std::size_t checked_count(double area, double spacing) {
  const double n = area / (spacing * spacing);
  if (!(n < 2.0e7))
    throw InvalidArgumentError(
        "settings.spacing",
        "too small: " + std::to_string(spacing) + " m would give " + std::to_string(n) + " points");
  return static_cast<std::size_t>(std::max(1.0, std::round(n)));
}

/// Removes points closer than `min_distance` to an earlier kept point (keeps the first).
inline void thin_points(std::vector<Vector3>& points, std::vector<Vector3>& normals,
                        double min_distance) {
  std::vector<Vector3> kept_points, kept_normals;
  kept_points.reserve(points.size());
  kept_normals.reserve(points.size());
  // Grid over the kept points, rebuilt lazily by a simple hash map of cells.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const auto cell_of = [&](const Vector3& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / min_distance)),
                           static_cast<int>(std::floor(p.y() / min_distance)),
                           static_cast<int>(std::floor(p.z() / min_distance)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    const auto u = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffffu; };
    return (u(c.x()) << 42) | (u(c.y()) << 21) | u(c.z());
  };
  const double d2 = min_distance * min_distance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i c = cell_of(points[i]);
    bool close = false;
    for (int dx = -1; dx <= 1 && !close; ++dx)
      for (int dy = -1; dy <= 1 && !close; ++dy)
        for (int dz = -1; dz <= 1 && !close; ++dz) {
          const auto it = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second)
            if ((kept_points[j] - points[i]).squaredNorm() < d2) {
              close = true;
              break;
            }
        }
    if (close) continue;
    cells[key(c)].push_back(static_cast<std::uint32_t>(kept_points.size()));
    kept_points.push_back(points[i]);
    kept_normals.push_back(normals[i]);
  }
  points = std::move(kept_points);
  normals = std::move(kept_normals);
}

}  // namespace detail

/// A closed cylinder of `radius` and `height` along z, centred at the origin, caps included (the
/// soda can: radius 0.033, height 0.122, the 211x413 can size). The side is sampled in rings of
/// constant z (alternate rings turned by half a step, a near-hexagonal pattern), each cap in
/// concentric rings. Normals: radial on the side, +-z on the caps (the rim has no sample, so no
/// ambiguous normal). Reference point: the origin.
[[nodiscard]] inline Pointshell make_cylinder_pointshell(double radius, double height,
                                                         const PointshellSettings& settings = {}) {
  require_positive(radius, "radius");
  require_positive(height, "height");
  detail::validate_pointshell_settings(settings);
  const double h = settings.spacing;
  detail::checked_count(2.0 * std::numbers::pi * radius * (radius + height), h);
  std::vector<Vector3> points, normals;
  const int n_theta =
      std::max(3, static_cast<int>(std::lround(2.0 * std::numbers::pi * radius / h)));
  const int n_z = std::max(1, static_cast<int>(std::lround(height / h)));
  for (int i = 0; i < n_z; ++i) {
    const double z = -0.5 * height + (i + 0.5) * height / n_z;
    const double shift = (i % 2) ? 0.5 : 0.0;
    for (int j = 0; j < n_theta; ++j) {
      const double a = 2.0 * std::numbers::pi * (j + shift) / n_theta;
      normals.emplace_back(std::cos(a), std::sin(a), 0.0);
      points.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    }
  }
  const int n_r = std::max(1, static_cast<int>(std::lround(radius / h)));
  for (const double side : {-1.0, 1.0}) {
    for (int k = 0; k < n_r; ++k) {
      const double rho = (k + 0.5) * radius / n_r;
      const int count =
          std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi * rho / h)));
      for (int j = 0; j < count; ++j) {
        const double a = 2.0 * std::numbers::pi * (j + 0.5 * (k % 2)) / count;
        points.emplace_back(rho * std::cos(a), rho * std::sin(a), side * 0.5 * height);
        normals.emplace_back(0.0, 0.0, side);
      }
    }
  }
  return Pointshell::from_points(std::move(points), std::move(normals),
                                 detail::neighbor_settings(settings), Vector3::Zero());
}

/// The surface of `shape` (e.g. the shampoo bottle: semi-axes 0.024, 0.033, 0.0915, half the KIT
/// object model's bounding box, with exponents 0.25, a rounded box). The faces of the bounding box
/// are sampled on a grid of the given spacing and projected radially onto the surface (exact, since
/// the inside/outside function is homogeneous); points crowded together where the box edges fold
/// onto the rounded edges are thinned to 0.7 spacing. Normals: the gradient of the inside/outside
/// function. Reference: origin.
[[nodiscard]] inline Pointshell make_superellipsoid_pointshell(
    const Superellipsoid& shape, const PointshellSettings& settings = {}) {
  detail::validate_pointshell_settings(settings);
  const double h = settings.spacing;
  const Vector3 a = shape.semi_axes();
  detail::checked_count(8.0 * (a.x() * a.y() + a.y() * a.z() + a.z() * a.x()), h);
  std::vector<Vector3> points, normals;
  for (int axis = 0; axis < 3; ++axis) {
    const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
    const int n_u = std::max(1, static_cast<int>(std::lround(2.0 * a(u_axis) / h)));
    const int n_v = std::max(1, static_cast<int>(std::lround(2.0 * a(v_axis) / h)));
    for (const double side : {-1.0, 1.0})
      for (int i = 0; i < n_u; ++i)
        for (int j = 0; j < n_v; ++j) {
          Vector3 d;
          d(axis) = side * a(axis);
          d(u_axis) = -a(u_axis) + (i + 0.5) * 2.0 * a(u_axis) / n_u;
          d(v_axis) = -a(v_axis) + (j + 0.5) * 2.0 * a(v_axis) / n_v;
          const Vector3 p = shape.project_to_surface(d);
          points.push_back(p);
          normals.push_back(shape.outward_normal(p));
        }
  }
  detail::thin_points(points, normals, 0.7 * h);
  return Pointshell::from_points(std::move(points), std::move(normals),
                                 detail::neighbor_settings(settings), Vector3::Zero());
}

/// A sphere of `radius` at the origin: a Fibonacci spiral of round(4 pi r^2 / spacing^2) points
/// (near-uniform), normals radial. Reference point: the origin.
[[nodiscard]] inline Pointshell make_sphere_pointshell(double radius,
                                                       const PointshellSettings& settings = {}) {
  require_positive(radius, "radius");
  detail::validate_pointshell_settings(settings);
  const std::size_t n = std::max<std::size_t>(
      4, detail::checked_count(4.0 * std::numbers::pi * radius * radius, settings.spacing));
  std::vector<Vector3> points, normals;
  points.reserve(n);
  normals.reserve(n);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * static_cast<double>(i);
    const Vector3 u(r * std::cos(phi), r * std::sin(phi), z);
    normals.push_back(u);
    points.push_back(radius * u);
  }
  return Pointshell::from_points(std::move(points), std::move(normals),
                                 detail::neighbor_settings(settings), Vector3::Zero());
}

/// Area-uniform random samples of a triangle mesh (round(area / spacing^2) points, or `count`
/// if non-zero) drawn with the caller's rng: a triangle with probability proportional to its area,
/// then a uniform point in it. Normals are the (outward, by winding) face normals. Zero-area
/// triangles are skipped. Reference point: the area-weighted centroid of the surface (the centre
/// of a symmetric object; pass your own centre of mass to the Pointshell constructor otherwise).
/// Random samples are irregular, so k-nearest neighbors (settings.k_nearest, e.g. 8) usually make
/// a better graph than a radius. Throws InvalidArgumentError on an empty mesh, out-of-range or
/// non-finite data, or zero total area.
[[nodiscard]] inline Pointshell make_mesh_pointshell(const TriangleMesh& mesh,
                                                     std::uniform_random_bit_generator auto& rng,
                                                     const PointshellSettings& settings = {},
                                                     std::size_t count = 0) {
  detail::validate_pointshell_settings(settings);
  if (mesh.vertices.empty()) throw InvalidArgumentError("mesh.vertices", "is empty");
  if (mesh.triangles.empty()) throw InvalidArgumentError("mesh.triangles", "is empty");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    require_finite(mesh.vertices[i], "mesh.vertices[" + std::to_string(i) + "]");
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double area = 0.0;
  Vector3 centroid = Vector3::Zero();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::uint32_t v : mesh.triangles[t])
      if (v >= mesh.vertices.size())
        throw InvalidArgumentError(
            "mesh.triangles[" + std::to_string(t) + "]",
            "vertex index " + std::to_string(v) + " >= " + std::to_string(mesh.vertices.size()));
    const auto& [i, j, k] = mesh.triangles[t];
    const Vector3 c =
        (mesh.vertices[j] - mesh.vertices[i]).cross(mesh.vertices[k] - mesh.vertices[i]);
    const double a = 0.5 * c.norm();
    area += a;
    centroid += a * (mesh.vertices[i] + mesh.vertices[j] + mesh.vertices[k]) / 3.0;
    cumulative.push_back(area);
  }
  if (!(area > 0.0)) throw InvalidArgumentError("mesh", "has zero surface area");
  centroid /= area;
  const std::size_t n = count > 0 ? count : detail::checked_count(area, settings.spacing);
  std::vector<Vector3> points, normals;
  points.reserve(n);
  normals.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double target = uniform01(rng) * area;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    if (it == cumulative.end()) --it;
    const auto& [i, j, k] = mesh.triangles[static_cast<std::size_t>(it - cumulative.begin())];
    const Vector3 &a = mesh.vertices[i], &b = mesh.vertices[j], &c = mesh.vertices[k];
    // Uniform in the triangle: fold the unit square onto it.
    double u = uniform01(rng), v = uniform01(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    points.push_back(a + u * (b - a) + v * (c - a));
    normals.push_back((b - a).cross(c - a).normalized());
  }
  return Pointshell::from_points(std::move(points), std::move(normals),
                                 detail::neighbor_settings(settings), centroid);
}

/// A pointshell on the mesh's own vertices: the vertices that belong to a triangle, each with the
/// angle-weighted mean of its triangles' normals (outward by winding: pass the mesh through
/// orient_mesh of mesh_orientation.hpp first), linked to the vertices it shares a triangle edge
/// with. Reference point: `reference_point`, else the area-weighted centroid of the surface.
/// Throws InvalidArgumentError for an empty mesh, non-finite vertices, out-of-range indices, zero
/// surface area, or a vertex whose triangles' normals cancel (a fold with no outward side).
[[nodiscard]] inline Pointshell make_mesh_vertex_pointshell(
    const TriangleMesh& mesh, std::optional<Vector3> reference_point = std::nullopt) {
  if (mesh.vertices.empty()) throw InvalidArgumentError("mesh.vertices", "is empty");
  if (mesh.triangles.empty()) throw InvalidArgumentError("mesh.triangles", "is empty");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    require_finite(mesh.vertices[i], "mesh.vertices[" + std::to_string(i) + "]");
  const std::size_t n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (const std::uint32_t v : mesh.triangles[t])
      if (v >= n)
        throw InvalidArgumentError(
            "mesh.triangles[" + std::to_string(t) + "]",
            "vertex index " + std::to_string(v) + " >= " + std::to_string(n));
  std::vector<Vector3> normal_sum;
  std::vector<bool> incident;
  detail::angle_weighted_normal_sums(mesh, normal_sum, incident);
  std::vector<std::vector<std::uint32_t>> links(n);
  double area = 0.0;
  Vector3 centroid = Vector3::Zero();
  for (const auto& tri : mesh.triangles) {
    const double a = 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                               .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                               .norm();
    if (!(a > 0.0)) continue;
    area += a;
    centroid += a * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    for (int c = 0; c < 3; ++c) {
      links[tri[c]].push_back(tri[(c + 1) % 3]);
      links[tri[c]].push_back(tri[(c + 2) % 3]);
    }
  }
  if (!(area > 0.0)) throw InvalidArgumentError("mesh", "has zero surface area");
  centroid /= area;
  // Keep the vertices of positive-area triangles, renumbered in their original order.
  std::vector<std::uint32_t> index(n, 0xffffffffu);
  std::vector<Vector3> points, normals;
  for (std::size_t v = 0; v < n; ++v) {
    if (links[v].empty()) continue;
    const double length = normal_sum[v].norm();
    if (!(length > 1e-12))
      throw InvalidArgumentError("mesh", "the triangles around vertex " + std::to_string(v) +
                                             " have normals that cancel (no outward side)");
    index[v] = static_cast<std::uint32_t>(points.size());
    points.push_back(mesh.vertices[v]);
    normals.push_back(normal_sum[v] / length);
  }
  std::vector<std::uint32_t> offsets(1, 0), indices;
  for (std::size_t v = 0; v < n; ++v) {
    if (links[v].empty()) continue;
    std::vector<std::uint32_t>& l = links[v];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    for (const std::uint32_t w : l) indices.push_back(index[w]);
    offsets.push_back(static_cast<std::uint32_t>(indices.size()));
  }
  return Pointshell(std::move(points), std::move(normals), std::move(offsets), std::move(indices),
                    reference_point ? *reference_point : centroid);
}

/// Length of the longest edge of the mesh's triangles of positive area (0 for none). Indices
/// must be valid.
[[nodiscard]] inline double longest_mesh_edge(const TriangleMesh& mesh) {
  double longest = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vector3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]],
                  &c = mesh.vertices[tri[2]];
    if (!((b - a).cross(c - a).norm() > 0.0)) continue;
    longest = std::max({longest, (b - a).norm(), (c - b).norm(), (a - c).norm()});
  }
  return longest;
}

/// The pointshell of a mesh object, outward-oriented (orient_mesh): its own vertices or samples
/// at settings.spacing, as settings.mesh_shell chooses. Reference point: the area-weighted centroid
/// of the surface (Pointshell::with_reference sets another). Throws InvalidArgumentError for what
/// make_mesh_vertex_pointshell and make_mesh_pointshell reject, and (settings.mesh_shell) for
/// kVertices on a mesh too coarse for the spacing.
[[nodiscard]] inline Pointshell make_mesh_object_pointshell(const TriangleMesh& mesh,
                                                            const PointshellSettings& settings) {
  detail::validate_pointshell_settings(settings);
  Rng rng(1);
  if (settings.mesh_shell == MeshShell::kResampled)
    return make_mesh_pointshell(mesh, rng, settings);
  const Pointshell vertices = make_mesh_vertex_pointshell(mesh);  // checks the mesh
  const double longest = longest_mesh_edge(mesh);
  const bool fine_enough = longest <= 2.0 * settings.spacing;
  if (settings.mesh_shell == MeshShell::kVertices && !fine_enough)
    throw InvalidArgumentError("settings.mesh_shell",
                               "is kVertices, but the mesh's longest edge (" +
                                   std::to_string(longest) + " m) is longer than 2 x spacing (" +
                                   std::to_string(2.0 * settings.spacing) +
                                   " m); use kResampled or a finer mesh");
  if (settings.mesh_shell == MeshShell::kVertices) return vertices;
  if (settings.mesh_shell == MeshShell::kAuto && fine_enough) {
    double area = 0.0;
    for (const auto& tri : mesh.triangles)
      area += 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                        .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                        .norm();
    if (static_cast<double>(vertices.size()) <= 4.0 * area / (settings.spacing * settings.spacing))
      return vertices;
  }
  return make_mesh_pointshell(mesh, rng, settings);
}

}  // namespace igmp
