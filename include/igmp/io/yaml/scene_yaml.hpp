/// @file scene_yaml.hpp
/// The scene file: static obstacles, the target object, the robot's base pose and start posture.
/// Part of `igmp::yaml`. Format (lengths in m, angles in rad, poses in the world frame):
///
///     name: tabletop-obstacles-can
///     robot_base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}   # world_T_root of the robot (optional)
///     start: {iiwa_joint_1: 0.0, iiwa_joint_2: 0.4}  # every arm joint by name
///     fingers: open                                   # optional: the hand starts open
///     obstacles:                                      # optional
///       - name: table
///         box: {size: [1.2, 1.6, 0.05]}              # full side lengths
///         pose: {xyz: [0.35, 0, -0.025]}
///       - {name: post, cylinder: {radius: 0.03, length: 0.3}, pose: {xyz: [0.6, 0.2, 0.15]}}
///       - {name: ball, sphere: {radius: 0.05}, pose: {xyz: [0.5, -0.2, 0.05]}}
///       - {name: rock, mesh: {file: rock.stl, scale: 0.001}, pose: {}}  # relative to the file
///     object:
///       name: soda_can
///       cylinder: {radius: 0.033, length: 0.122}     # or box {size}, sphere {radius},
///       pose: {xyz: [0.6, 0, 0.061]}                 # superellipsoid {size, exponents: [e1, e2]},
///                                                    # mesh {file, scale}
///       reference_point: [0, 0, 0]                   # optional: torques about it (object frame)
///       torque_length: 0.08                          # optional: lambda [m]
///
/// Object frame: primitives centred, z the main axis; a mesh in its file's frame. Meshes are read
/// by the scene's mesh loader (SceneMeshLoader; by default STL only, through io/stl.hpp; pass
/// load_mesh_file of igmp::mesh for OBJ, PLY and more) and checked by orient_mesh, which makes
/// their windings outward. Unknown keys, missing keys, a shape with no or two geometries,
/// non-positive sizes, a scene without an object and an unreadable or broken mesh are
/// DescriptionErrors naming the file and the key. The start posture is checked against the robot
/// when planning (limits, collision).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/geometry/mesh_orientation.hpp"
#include "igmp/geometry/shapes.hpp"
#include "igmp/io/stl.hpp"
#include "igmp/io/yaml/yaml_reader.hpp"
#include "igmp/robot/scene.hpp"

namespace igmp {

/// Reads the mesh file at `path` with every coordinate multiplied by `scale` and checks it
/// (orient_mesh). Throws igmp::Error naming the file when it cannot.
using SceneMeshLoader = std::function<MeshFile(const std::filesystem::path& path, double scale)>;

/// The loader scene files use by default: STL (binary or ASCII) through io/stl.hpp, then
/// orient_mesh.
[[nodiscard]] inline MeshFile load_stl_mesh_file(const std::filesystem::path& path, double scale) {
  MeshFile out;
  out.mesh = orient_mesh(load_stl(path, scale), {}, &out.report, path.string());
  return out;
}

namespace detail {

/// The one geometry key of an obstacle or object entry, among `kinds`.
inline std::string geometry_key(const YamlNode& entry, std::initializer_list<const char*> kinds) {
  std::string found;
  for (const char* kind : kinds)
    if (entry.has(kind)) {
      if (!found.empty())
        entry.fail("has two geometries ('" + found + "' and '" + std::string(kind) + "')");
      found = kind;
    }
  if (found.empty()) {
    std::string list;
    for (const char* k : kinds) list += std::string(list.empty() ? "" : ", ") + k;
    entry.fail("has no geometry (one of: " + list + ")");
  }
  return found;
}

inline double positive_number(const YamlNode& node) {
  const double v = node.number();
  if (!(v > 0.0)) node.fail("must be > 0");
  return v;
}

inline Eigen::Vector3d positive_size(const YamlNode& node) {
  const Eigen::Vector3d v = node.vector3();
  if (!(v.array() > 0.0).all()) node.fail("every side must be > 0");
  return v;
}

inline MeshFile read_mesh_entry(const YamlNode& g, const std::filesystem::path& base_dir,
                                const SceneMeshLoader& loader, std::string& file, double& scale) {
  g.only_keys({"file", "scale"});
  file = g.at("file").text();
  std::filesystem::path path = file;
  if (path.is_relative()) path = base_dir / path;
  scale = g.has("scale") ? positive_number(g.at("scale")) : 1.0;
  try {
    return loader ? loader(path, scale) : load_stl_mesh_file(path, scale);
  } catch (const Error& e) {
    g.at("file").fail(std::string("cannot be loaded: ") + e.what());
  }
}

inline Shape read_obstacle(const YamlNode& entry, const std::filesystem::path& base_dir,
                           std::size_t index, const SceneMeshLoader& loader) {
  entry.only_keys({"name", "box", "cylinder", "sphere", "mesh", "pose"});
  Shape shape;
  shape.name = entry.has("name") ? entry.at("name").text() : "obstacle_" + std::to_string(index);
  if (entry.has("pose")) shape.frame_T_shape = entry.at("pose").pose();
  const std::string kind = geometry_key(entry, {"box", "cylinder", "sphere", "mesh"});
  const YamlNode g = entry.at(kind);
  if (kind == "box") {
    g.only_keys({"size"});
    shape.geometry = Box{0.5 * positive_size(g.at("size"))};
  } else if (kind == "cylinder") {
    g.only_keys({"radius", "length"});
    shape.geometry =
        Cylinder{positive_number(g.at("radius")), 0.5 * positive_number(g.at("length"))};
  } else if (kind == "sphere") {
    g.only_keys({"radius"});
    shape.geometry = Sphere{positive_number(g.at("radius"))};
  } else {
    std::string file;
    double scale = 1.0;
    shape.geometry = read_mesh_entry(g, base_dir, loader, file, scale).mesh;
  }
  return shape;
}

inline SceneObject read_object(const YamlNode& entry, const std::filesystem::path& base_dir,
                               const SceneMeshLoader& loader) {
  entry.only_keys({"name", "box", "cylinder", "sphere", "superellipsoid", "mesh", "pose",
                   "reference_point", "torque_length"});
  SceneObject object;
  if (entry.has("name")) object.name = entry.at("name").text();
  if (entry.has("pose")) object.world_T_object = entry.at("pose").pose();
  if (entry.has("reference_point")) object.reference_point = entry.at("reference_point").vector3();
  if (entry.has("torque_length")) object.torque_length = positive_number(entry.at("torque_length"));
  const std::string kind =
      geometry_key(entry, {"box", "cylinder", "sphere", "superellipsoid", "mesh"});
  const YamlNode g = entry.at(kind);
  if (kind == "box") {
    g.only_keys({"size"});
    object.surface = Box{0.5 * positive_size(g.at("size"))};
  } else if (kind == "cylinder") {
    g.only_keys({"radius", "length"});
    object.surface =
        Cylinder{positive_number(g.at("radius")), 0.5 * positive_number(g.at("length"))};
  } else if (kind == "sphere") {
    g.only_keys({"radius"});
    object.surface = Sphere{positive_number(g.at("radius"))};
  } else if (kind == "mesh") {
    MeshObject mesh;
    MeshFile read = read_mesh_entry(g, base_dir, loader, mesh.file, mesh.scale);
    mesh.mesh = std::move(read.mesh);
    mesh.report = read.report;
    object.surface = std::move(mesh);
  } else {
    g.only_keys({"size", "exponents"});
    SuperellipsoidObject s;
    s.half_extents = 0.5 * positive_size(g.at("size"));
    const Eigen::VectorXd e = g.at("exponents").numbers(2);
    if (!(e(0) > 0.0 && e(0) <= 2.0 && e(1) > 0.0 && e(1) <= 2.0))
      g.at("exponents").fail("must both be in (0, 2]");
    s.e1 = e(0);
    s.e2 = e(1);
    object.surface = s;
  }
  return object;
}

inline RobotScene read_scene_file(const YamlNode& root, const std::filesystem::path& base_dir,
                                  const SceneMeshLoader& loader) {
  root.only_keys({"name", "robot_base", "start", "fingers", "obstacles", "object"});
  RobotScene scene;
  scene.name = root.has("name") ? root.at("name").text() : "scene";
  if (root.has("robot_base")) scene.world_T_base = root.at("robot_base").pose();
  const YamlNode start = root.at("start");
  for (const std::string& joint : start.keys()) {
    const double value = start.at(joint).number();
    for (const auto& [name, v] : scene.start)
      if (name == joint) start.at(joint).fail("is given twice");
    scene.start.emplace_back(joint, value);
  }
  if (root.has("fingers") && root.at("fingers").text() != "open")
    root.at("fingers").fail("must be 'open' (the hand starts at its open pre-shape)");
  if (root.has("obstacles")) {
    const std::vector<YamlNode> list = root.at("obstacles").items();
    for (std::size_t i = 0; i < list.size(); ++i)
      scene.obstacles.push_back(read_obstacle(list[i], base_dir, i, loader));
  }
  scene.object = read_object(root.at("object"), base_dir, loader);
  try {
    validate_scene(scene);
  } catch (const InvalidArgumentError& e) {
    throw DescriptionError(root.source(), e.argument(), e.what());
  }
  return scene;
}

}  // namespace detail

/// Reads a scene file (mesh paths relative to its folder; meshes through `loader`, by default
/// load_stl_mesh_file). Throws DescriptionError.
[[nodiscard]] inline RobotScene load_scene_file(const std::filesystem::path& path,
                                                const SceneMeshLoader& loader = {}) {
  return detail::read_scene_file(detail::YamlNode::load(path), path.parent_path(), loader);
}

/// Parses the text of a scene file; `source` names it in errors, mesh paths are relative to
/// `base_dir`.
[[nodiscard]] inline RobotScene parse_scene_file(const std::string& text,
                                                 const std::string& source = "<scene file>",
                                                 const std::filesystem::path& base_dir = ".",
                                                 const SceneMeshLoader& loader = {}) {
  return detail::read_scene_file(detail::YamlNode::parse(text, source), base_dir, loader);
}

}  // namespace igmp
