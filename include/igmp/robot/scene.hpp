/// @file scene.hpp
/// A planning scene for any robot, as data: static obstacles, the target object (its surface
/// model for the pointshell and its collision shape), where the robot stands and its start
/// posture. io/yaml/scene_yaml.hpp reads it from a file. Eigen only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"
#include "igmp/geometry/mesh_orientation.hpp"
#include "igmp/geometry/shapes.hpp"

namespace igmp {

/// A rounded box: the superellipsoid of thesis Fig. 4.1 over the object's bounding box.
struct SuperellipsoidObject {
  Eigen::Vector3d half_extents = Eigen::Vector3d::Constant(0.05);  ///< semi-axes [m], > 0
  double e1 = 1.0;                                                 ///< exponent along z, in (0, 2]
  double e2 = 1.0;                                                 ///< exponent around z, in (0, 2]
};

/// An object given by a closed triangle mesh (e.g. load_mesh_file of io/mesh/mesh_file.hpp),
/// windings outward (orient_mesh): its surface is both the pointshell's source (the vertices or
/// samples, PointshellSettings::mesh_shell) and the collision geometry.
struct MeshObject {
  TriangleMesh mesh;   ///< object frame; the frame need not be centred on the mesh
  MeshReport report;   ///< what orient_mesh found (open or non-manifold edges, flips)
  std::string file;    ///< the file it was read from (scene files; may be empty)
  double scale = 1.0;  ///< the factor applied to the file's coordinates
};

/// The surface the object's pointshell samples (object frame: primitives centred, z the main
/// axis).
using ObjectSurface = std::variant<Cylinder, Box, Sphere, SuperellipsoidObject, MeshObject>;

/// The target object.
struct SceneObject {
  std::string name = "object";
  ObjectSurface surface = Cylinder{0.033, 0.061};
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  /// The point torques are taken about (object frame; e.g. the centre of mass). Unset: the
  /// primitive's centre (the frame origin), a mesh's area-weighted surface centroid.
  std::optional<Eigen::Vector3d> reference_point;
  /// Torque length lambda of the wrenches (Pointshell::torque_length) [m], > 0. Unset: the
  /// largest distance from the reference point to a pointshell point.
  std::optional<double> torque_length;

  /// Collision shape in the object frame: the primitive or mesh itself; a superellipsoid's
  /// bounding box (it contains the surface, so verdicts are conservative).
  [[nodiscard]] Shape collision_shape() const {
    return std::visit(
        [&](const auto& s) -> Shape {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, SuperellipsoidObject>)
            return Shape::box(s.half_extents, Eigen::Isometry3d::Identity(), name);
          else if constexpr (std::is_same_v<S, MeshObject>)
            return Shape{s.mesh, Eigen::Isometry3d::Identity(), name};
          else
            return Shape{s, Eigen::Isometry3d::Identity(), name};
        },
        surface);
  }
  /// The object's axis-aligned bounding box in its frame (a mesh's: over its vertices).
  [[nodiscard]] Eigen::AlignedBox3d bounding_box() const {
    return std::visit(
        [](const auto& s) -> Eigen::AlignedBox3d {
          using S = std::decay_t<decltype(s)>;
          Eigen::Vector3d half;
          if constexpr (std::is_same_v<S, MeshObject>) {
            Eigen::AlignedBox3d box;
            for (const Eigen::Vector3d& v : s.mesh.vertices) box.extend(v);
            return box;
          } else if constexpr (std::is_same_v<S, Cylinder>) {
            half = Eigen::Vector3d(s.radius, s.radius, s.half_length);
          } else if constexpr (std::is_same_v<S, Box>) {
            half = s.half_extents;
          } else if constexpr (std::is_same_v<S, Sphere>) {
            half = Eigen::Vector3d::Constant(s.radius);
          } else {
            half = s.half_extents;
          }
          return Eigen::AlignedBox3d(-half, half);
        },
        surface);
  }
  /// Half extents of the object's bounding box.
  [[nodiscard]] Eigen::Vector3d half_extents() const { return 0.5 * bounding_box().sizes(); }
};

/// A scene: obstacles in the world frame, the object, the robot's base pose (world_T_root of its
/// kinematic tree) and its start: arm joint values by joint name.
struct RobotScene {
  std::string name;
  std::vector<Shape> obstacles;
  SceneObject object;
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  std::vector<std::pair<std::string, double>> start;
};

/// Validates a scene: every obstacle shape and the object's collision shape valid, poses rigid,
/// superellipsoid exponents in (0, 2], a reference point finite, a torque length > 0, the
/// object's bounding box not flat, names of the start joints unique. Throws
/// InvalidArgumentError naming the part.
inline void validate_scene(const RobotScene& scene) {
  require_valid_pose(scene.world_T_base, "scene.robot_base");
  require_valid_pose(scene.object.world_T_object, "scene.object.pose");
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
    validate_shape(scene.obstacles[i], "scene.obstacles[" + std::to_string(i) + "] ('" +
                                           scene.obstacles[i].name + "')");
  if (const auto* s = std::get_if<SuperellipsoidObject>(&scene.object.surface)) {
    for (const double e : {s->e1, s->e2})
      if (!(e > 0.0 && e <= 2.0))
        throw InvalidArgumentError("scene.object.superellipsoid.exponents",
                                   "must be in (0, 2], got " + std::to_string(e));
  }
  validate_shape(scene.object.collision_shape(), "scene.object");
  if (scene.object.reference_point)
    require_finite(*scene.object.reference_point, "scene.object.reference_point");
  if (scene.object.torque_length)
    require_positive(*scene.object.torque_length, "scene.object.torque_length");
  if (!(scene.object.bounding_box().sizes().array() > 0.0).all())
    throw InvalidArgumentError("scene.object", "is flat: its bounding box has a zero side");
  for (std::size_t i = 0; i < scene.start.size(); ++i) {
    require_finite(scene.start[i].second, "scene.start." + scene.start[i].first);
    for (std::size_t k = 0; k < i; ++k)
      if (scene.start[k].first == scene.start[i].first)
        throw InvalidArgumentError("scene.start",
                                   "joint '" + scene.start[i].first + "' is given twice");
  }
}

/// The arm configuration of `scene.start` in the order of `joint_names` (the arm's joints).
/// Throws InvalidArgumentError for a start that names a joint the arm lacks or leaves one out.
inline Eigen::VectorXd start_configuration(const RobotScene& scene,
                                           const std::vector<std::string>& joint_names) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(joint_names.size()));
  for (const auto& [name, value] : scene.start) {
    bool found = false;
    for (std::size_t k = 0; k < joint_names.size(); ++k)
      if (joint_names[k] == name) found = true;
    if (!found)
      throw InvalidArgumentError(
          "scene.start", "names joint '" + name + "', which is not an arm joint of the robot");
  }
  for (std::size_t k = 0; k < joint_names.size(); ++k) {
    bool found = false;
    for (const auto& [name, value] : scene.start)
      if (name == joint_names[k]) {
        q(static_cast<Eigen::Index>(k)) = value;
        found = true;
      }
    if (!found)
      throw InvalidArgumentError("scene.start",
                                 "gives no value for arm joint '" + joint_names[k] + "'");
  }
  return q;
}

}  // namespace igmp
