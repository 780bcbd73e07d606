/// @file shapes.hpp
/// Collision shapes (Eigen only, no FCL): primitives with a local pose and triangle meshes, plus
/// the tessellation that turns every primitive into a fine triangle mesh.
///
/// Two geometric models of the same robot are needed to reproduce thesis Table 6.6 ("simple model"
/// vs "full model", section 6): the simple one uses the primitives directly, the detailed one the
/// meshes produced by `tessellate()`. Every primitive is centred on its own frame; cylinders and
/// capsules run along their local z axis. A `Shape` couples a geometry with `frame_T_shape`, its
/// pose in the frame that owns it (a link frame for robot geometry, the world frame for scene
/// geometry).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"

namespace igmp {

/// Axis-aligned box centred on its frame.
struct Box {
  Eigen::Vector3d half_extents{0.5, 0.5, 0.5};  ///< half side lengths along x, y, z [m], all > 0
};

/// Solid cylinder centred on its frame, axis along z.
struct Cylinder {
  double radius = 0.5;       ///< [m], > 0
  double half_length = 0.5;  ///< half the height along z [m], > 0
};

/// Capsule (swept sphere) centred on its frame: the segment z in [-half_length, half_length] swept
/// by a sphere of `radius`. Total length 2 (half_length + radius). half_length may be 0 (a sphere).
struct Capsule {
  double radius = 0.5;       ///< [m], > 0
  double half_length = 0.5;  ///< half the length of the inner segment [m], >= 0
};

/// Solid sphere centred on its frame.
struct Sphere {
  double radius = 0.5;  ///< [m], > 0
};

/// A closed triangle mesh. Triangles index `vertices` counter-clockwise seen from outside (outward
/// normals), as produced by `tessellate()`; user meshes only need valid indices.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Any collision geometry.
using ShapeGeometry = std::variant<Box, Cylinder, Capsule, Sphere, TriangleMesh>;

/// A geometry placed in an owning frame: `frame_T_shape` is the pose of the shape's own frame (the
/// one its geometry is centred on) in the owner's frame. `name` is for reports and test messages.
struct Shape {
  ShapeGeometry geometry;
  Eigen::Isometry3d frame_T_shape = Eigen::Isometry3d::Identity();
  std::string name;

  /// Convenience constructors (pose defaults to identity).
  static Shape box(const Eigen::Vector3d& half_extents,
                   const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                   std::string name = "box") {
    return {Box{half_extents}, pose, std::move(name)};
  }
  static Shape cylinder(double radius, double half_length,
                        const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                        std::string name = "cylinder") {
    return {Cylinder{radius, half_length}, pose, std::move(name)};
  }
  static Shape capsule(double radius, double half_length,
                       const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                       std::string name = "capsule") {
    return {Capsule{radius, half_length}, pose, std::move(name)};
  }
  static Shape sphere(double radius, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                      std::string name = "sphere") {
    return {Sphere{radius}, pose, std::move(name)};
  }
};

/// A capsule of `radius` whose inner segment runs from `a` to `b` (owner frame), as a Shape; the
/// capsule's z axis points from a to b. When a == b it degenerates to a sphere-like capsule.
inline Shape capsule_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                             std::string name = "capsule") {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = 0.5 * (a + b);
  if (length > 1e-12)
    pose.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length).toRotationMatrix();
  return Shape::capsule(radius, 0.5 * length, pose, std::move(name));
}

/// Throws InvalidArgumentError naming `argument` unless the shape is usable: sizes positive and
/// finite (capsule half_length >= 0), pose a valid rigid transform, mesh non-empty with finite
/// vertices and in-range indices.
inline void validate_shape(const Shape& shape, const std::string& argument) {
  require_valid_pose(shape.frame_T_shape, argument + ".frame_T_shape");
  std::visit(
      [&](const auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>) {
          require_finite(g.half_extents, argument + ".half_extents");
          if (!(g.half_extents.minCoeff() > 0.0))
            throw InvalidArgumentError(argument + ".half_extents",
                                       "must be > 0, got " + detail::format_values(g.half_extents));
        } else if constexpr (std::is_same_v<G, Cylinder>) {
          require_positive(g.radius, argument + ".radius");
          require_positive(g.half_length, argument + ".half_length");
        } else if constexpr (std::is_same_v<G, Capsule>) {
          require_positive(g.radius, argument + ".radius");
          require_non_negative(g.half_length, argument + ".half_length");
        } else if constexpr (std::is_same_v<G, Sphere>) {
          require_positive(g.radius, argument + ".radius");
        } else {
          if (g.vertices.empty() || g.triangles.empty())
            throw InvalidArgumentError(argument, "mesh has no vertices or no triangles");
          for (const auto& v : g.vertices) require_finite(v, argument + ".vertices");
          for (const auto& t : g.triangles)
            for (const auto index : t)
              if (index >= g.vertices.size())
                throw InvalidArgumentError(argument + ".triangles",
                                           "index " + std::to_string(index) + " >= vertex count " +
                                               std::to_string(g.vertices.size()));
        }
      },
      shape.geometry);
}

/// How finely `tessellate()` approximates the primitives. The defaults give the "detailed" model
/// (hundreds of triangles per link, like the thesis' full meshes, section 6 / Fig. 6.3).
struct TessellationSettings {
  int segments = 32;         ///< vertices around the axis of cylinders, capsules, spheres (>= 3)
  int rings = 8;             ///< latitude steps per hemisphere of capsules and spheres (>= 1)
  int axial_segments = 4;    ///< steps along the side of cylinders and capsules (>= 1)
  int box_subdivisions = 4;  ///< grid cells per box face edge (>= 1)
};

/// Collision geometry as given (primitives: the thesis' "simple model", Table 6.6) or with every
/// primitive replaced by its tessellation (the "full model" of triangle meshes).
enum class GeometryDetail { kSimple, kDetailed };

}  // namespace igmp

#include "igmp/geometry/detail/mesh_normals.hpp"
#include "igmp/geometry/detail/tessellation.hpp"

namespace igmp {

/// Triangle mesh of a primitive, in the primitive's own frame: vertices lie on the primitive's
/// surface (the mesh is inscribed, so it never reaches outside the primitive), closed, outward
/// oriented. A TriangleMesh is returned unchanged. Throws on bad settings.
inline TriangleMesh tessellate(const ShapeGeometry& geometry,
                               const TessellationSettings& settings = {}) {
  if (settings.segments < 3)
    throw InvalidArgumentError("settings.segments",
                               "must be >= 3, got " + std::to_string(settings.segments));
  if (settings.rings < 1)
    throw InvalidArgumentError("settings.rings",
                               "must be >= 1, got " + std::to_string(settings.rings));
  if (settings.axial_segments < 1)
    throw InvalidArgumentError("settings.axial_segments",
                               "must be >= 1, got " + std::to_string(settings.axial_segments));
  if (settings.box_subdivisions < 1)
    throw InvalidArgumentError("settings.box_subdivisions",
                               "must be >= 1, got " + std::to_string(settings.box_subdivisions));
  return std::visit(
      [&](const auto& g) -> TriangleMesh {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>) {
          return detail::tessellate_box(g.half_extents, settings.box_subdivisions);
        } else if constexpr (std::is_same_v<G, Cylinder>) {
          return detail::tessellate_revolved(
              detail::cylinder_profile(g.radius, g.half_length, settings.axial_segments),
              settings.segments);
        } else if constexpr (std::is_same_v<G, Capsule>) {
          return detail::tessellate_revolved(
              detail::capsule_profile(g.radius, g.half_length, settings.rings,
                                      settings.axial_segments),
              settings.segments);
        } else if constexpr (std::is_same_v<G, Sphere>) {
          return detail::tessellate_revolved(
              detail::capsule_profile(g.radius, 0.0, settings.rings, settings.axial_segments),
              settings.segments);
        } else {
          return g;
        }
      },
      geometry);
}

/// The same shape with its geometry replaced by `tessellate(geometry)` (pose and name kept).
inline Shape tessellated(const Shape& shape, const TessellationSettings& settings = {}) {
  return {tessellate(shape.geometry, settings), shape.frame_T_shape, shape.name};
}

/// The shape grown by `padding` (m, >= 0) so that it contains every point within `padding` of
/// the original (a safety margin for planning): box half extents, cylinder radius and half length
/// grow by `padding` (a superset of the exact offset body at edges and corners); capsule and
/// sphere radii grow by it (exact); a triangle mesh has its vertices moved out along their
/// normals so that every triangle lies at least `padding` outside the plane of the original
/// one (detail::offset_mesh; windings must be outward, as orient_mesh makes them). Pose and name
/// are kept. Throws InvalidArgumentError for a negative or non-finite padding and for a mesh vertex
/// whose triangles' normals cancel.
inline Shape padded(const Shape& shape, double padding) {
  require_non_negative(padding, "padding");
  Shape out = shape;
  std::visit(
      [&](auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>) {
          g.half_extents.array() += padding;
        } else if constexpr (std::is_same_v<G, Cylinder>) {
          g.radius += padding;
          g.half_length += padding;
        } else if constexpr (std::is_same_v<G, Capsule> || std::is_same_v<G, Sphere>) {
          g.radius += padding;
        } else if (padding > 0.0) {
          validate_shape(shape, "shape '" + shape.name + "'");
          g = detail::offset_mesh(g, padding, "shape '" + shape.name + "'");
        }
      },
      out.geometry);
  return out;
}

/// Volume enclosed by a closed, outward-oriented mesh (divergence theorem); for tests and sanity
/// checks of tessellations.
inline double mesh_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles)
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_volume / 6.0;
}

/// Exact volume of a primitive (mesh: `mesh_volume`).
inline double shape_volume(const ShapeGeometry& geometry) {
  constexpr double kPi = 3.14159265358979323846;
  return std::visit(
      [&](const auto& g) -> double {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>) {
          return 8.0 * g.half_extents.prod();
        } else if constexpr (std::is_same_v<G, Cylinder>) {
          return kPi * g.radius * g.radius * 2.0 * g.half_length;
        } else if constexpr (std::is_same_v<G, Capsule>) {
          return kPi * g.radius * g.radius * (2.0 * g.half_length + 4.0 / 3.0 * g.radius);
        } else if constexpr (std::is_same_v<G, Sphere>) {
          return 4.0 / 3.0 * kPi * g.radius * g.radius * g.radius;
        } else {
          return mesh_volume(g);
        }
      },
      geometry);
}

}  // namespace igmp
