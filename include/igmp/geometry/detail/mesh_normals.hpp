/// @file mesh_normals.hpp
/// Internals of geometry/shapes.hpp and pointshell_generators.hpp: angle-weighted vertex normals
/// of a triangle mesh and the outward offset of a mesh by a margin. Not part of the public API;
/// included only by shapes.hpp, after TriangleMesh is defined.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "igmp/core/error.hpp"

namespace igmp::detail {

/// Per vertex the sum of its triangles' unit normals (outward by winding) weighted by the
/// triangle's corner angle at the vertex (Thurmer and Wuthrich, Computing vertex normals from
/// polygonal facets, J. Graphics Tools 3(1), 1998): independent of how a face is split into
/// triangles. Zero-area triangles add nothing. Indices must be valid (callers check them).
/// `incident[v]` is true when v is a corner of a triangle of positive area.
inline void angle_weighted_normal_sums(const TriangleMesh& mesh, std::vector<Eigen::Vector3d>& sums,
                                       std::vector<bool>& incident) {
  sums.assign(mesh.vertices.size(), Eigen::Vector3d::Zero());
  incident.assign(mesh.vertices.size(), false);
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d face = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                     .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const double twice_area = face.norm();
    if (!(twice_area > 0.0)) continue;
    const Eigen::Vector3d unit = face / twice_area;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = tri[c], next = tri[(c + 1) % 3], prev = tri[(c + 2) % 3];
      const Eigen::Vector3d e1 = mesh.vertices[next] - mesh.vertices[v];
      const Eigen::Vector3d e2 = mesh.vertices[prev] - mesh.vertices[v];
      sums[v] += std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * unit;
      incident[v] = true;
    }
  }
}

/// Longest offset offset_mesh gives a vertex, in margins: where its faces' normals leave no
/// direction within 78.5 degrees of all of them, the vertex moves by 5 margins.
inline constexpr double kMaxOffsetFactor = 5.0;

/// The mesh with every vertex v moved out by margin * d_v, d_v a direction with n_f . d_v >= 1
/// for the unit normal n_f of each triangle f at v: found by cyclic projections onto those
/// half-spaces (Kaczmarz) from the angle-weighted normal, at most kMaxOffsetFactor long. Each
/// triangle of the result then lies at least `margin` outside the plane of the original one (for
/// vertices whose d_v needs no cut): the margin of mesh collision geometry. Windings must be
/// outward (orient_mesh, geometry/mesh_orientation.hpp). Triangles and indices are kept. Throws
/// InvalidArgumentError naming `name` when the normals around a vertex cancel.
inline TriangleMesh offset_mesh(const TriangleMesh& mesh, double margin, const std::string& name) {
  std::vector<Eigen::Vector3d> sums;
  std::vector<bool> incident;
  angle_weighted_normal_sums(mesh, sums, incident);
  const std::size_t n = mesh.vertices.size();
  // Unit face normals and, per vertex, its faces (CSR).
  std::vector<Eigen::Vector3d> face_normals(mesh.triangles.size(), Eigen::Vector3d::Zero());
  std::vector<std::uint32_t> offsets(n + 1, 0), faces;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d face = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                                     .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const double twice_area = face.norm();
    if (!(twice_area > 0.0)) continue;
    face_normals[t] = face / twice_area;
    for (const std::uint32_t v : tri) ++offsets[v + 1];
  }
  for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  faces.resize(offsets[n]);
  std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (face_normals[t] != Eigen::Vector3d::Zero())
      for (const std::uint32_t v : mesh.triangles[t])
        faces[fill[v]++] = static_cast<std::uint32_t>(t);
  TriangleMesh out = mesh;
  for (std::size_t v = 0; v < n; ++v) {
    if (!incident[v]) continue;
    const double length = sums[v].norm();
    if (!(length > 1e-12))
      throw InvalidArgumentError(name, "the triangles around vertex " + std::to_string(v) +
                                           " have normals that cancel; it cannot be offset");
    Eigen::Vector3d d = sums[v] / length;
    for (int sweep = 0; sweep < 64; ++sweep) {
      double worst = 0.0;
      for (std::uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) {
        const Eigen::Vector3d& nf = face_normals[faces[k]];
        const double gap = 1.0 - nf.dot(d);
        if (gap > 0.0) {
          d += gap * nf;
          worst = std::max(worst, gap);
        }
      }
      if (worst < 1e-12) break;
    }
    const double norm = d.norm();
    if (norm > kMaxOffsetFactor) d *= kMaxOffsetFactor / norm;
    out.vertices[v] += margin * d;
  }
  return out;
}

}  // namespace igmp::detail
