/// @file robot_file_writer.hpp
/// Writes hand files and scene files (the formats of io/yaml/hand_yaml.hpp and
/// io/yaml/scene_yaml.hpp) from their C++ form, every number with 17 significant digits so that
/// reading the text back gives the same doubles. Eigen only (the text is plain YAML). Rotations are
/// written as rpy angles, which read back exactly for rotations about one axis by 0; other
/// rotations read back to within rounding.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/geometry/shapes.hpp"
#include "igmp/robot/robot_description.hpp"
#include "igmp/robot/scene.hpp"

namespace igmp {

namespace detail {

inline std::string yaml_number(double value) {
  if (!std::isfinite(value))
    throw InvalidArgumentError("value", "a file cannot hold a non-finite number");
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value + 0.0);  // + 0.0: no "-0"
  return text;
}

template <class Derived>
std::string yaml_numbers(const Eigen::MatrixBase<Derived>& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + yaml_number(v(i));
  return out + "]";
}

/// {xyz: [...], rpy: [...]} with R = Rz(yaw) Ry(pitch) Rx(roll).
inline std::string yaml_pose(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  double roll = 0.0, yaw = 0.0;
  if (std::hypot(r(0, 0), r(1, 0)) > 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return "{xyz: " + yaml_numbers(pose.translation()) +
         ", rpy: " + yaml_numbers(Eigen::Vector3d(roll, pitch, yaw)) + "}";
}

inline std::string yaml_texts(const std::vector<std::string>& texts) {
  std::string out = "[";
  for (std::size_t i = 0; i < texts.size(); ++i) out += (i == 0 ? "" : ", ") + texts[i];
  return out + "]";
}

}  // namespace detail

/// The text of a scene file for `scene`; `comment` (one line, may be empty) heads it. Throws
/// InvalidArgumentError for a capsule or mesh obstacle (scene files have box, cylinder, sphere and
/// mesh files; obstacle meshes are written by the caller and cannot be inlined), a mesh object
/// without its file name (its file is named, not written) or a non-finite number.
[[nodiscard]] inline std::string write_scene_file(const RobotScene& scene,
                                                  const std::string& comment = "") {
  using detail::yaml_number;
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  out += "name: " + scene.name + "\n";
  out += "robot_base: " + detail::yaml_pose(scene.world_T_base) + "\n";
  out += "start:\n";
  for (const auto& [joint, value] : scene.start)
    out += "  " + joint + ": " + yaml_number(value) + "\n";
  out += "fingers: open\n";
  if (!scene.obstacles.empty()) out += "obstacles:\n";
  for (const Shape& shape : scene.obstacles) {
    out += "  - name: " + shape.name + "\n    ";
    std::visit(
        [&](const auto& g) {
          using G = std::decay_t<decltype(g)>;
          if constexpr (std::is_same_v<G, Box>)
            out += "box: {size: " + detail::yaml_numbers(2.0 * g.half_extents) + "}";
          else if constexpr (std::is_same_v<G, Cylinder>)
            out += "cylinder: {radius: " + yaml_number(g.radius) +
                   ", length: " + yaml_number(2.0 * g.half_length) + "}";
          else if constexpr (std::is_same_v<G, Sphere>)
            out += "sphere: {radius: " + yaml_number(g.radius) + "}";
          else
            throw InvalidArgumentError("scene.obstacles '" + shape.name + "'",
                                       "only boxes, cylinders and spheres can be written");
        },
        shape.geometry);
    out += "\n    pose: " + detail::yaml_pose(shape.frame_T_shape) + "\n";
  }
  out += "object:\n  name: " + scene.object.name + "\n  ";
  std::visit(
      [&](const auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, Box>)
          out += "box: {size: " + detail::yaml_numbers(2.0 * g.half_extents) + "}";
        else if constexpr (std::is_same_v<G, Cylinder>)
          out += "cylinder: {radius: " + yaml_number(g.radius) +
                 ", length: " + yaml_number(2.0 * g.half_length) + "}";
        else if constexpr (std::is_same_v<G, Sphere>)
          out += "sphere: {radius: " + yaml_number(g.radius) + "}";
        else if constexpr (std::is_same_v<G, SuperellipsoidObject>)
          out += "superellipsoid: {size: " + detail::yaml_numbers(2.0 * g.half_extents) +
                 ", exponents: [" + yaml_number(g.e1) + ", " + yaml_number(g.e2) + "]}";
        else if (g.file.empty())
          throw InvalidArgumentError("scene.object", "is a mesh without a file name");
        else
          out += "mesh: {file: " + g.file + ", scale: " + yaml_number(g.scale) + "}";
      },
      scene.object.surface);
  out += "\n  pose: " + detail::yaml_pose(scene.object.world_T_object) + "\n";
  if (scene.object.reference_point)
    out += "  reference_point: " + detail::yaml_numbers(*scene.object.reference_point) + "\n";
  if (scene.object.torque_length)
    out += "  torque_length: " + yaml_number(*scene.object.torque_length) + "\n";
  return out;
}

/// The text of a hand file for the groups of `robot` (arm, hand, allowed pairs) and the named
/// `rest` values; `comment` heads it.
[[nodiscard]] inline std::string write_hand_file(
    const RobotDescription& robot, const std::vector<std::pair<std::string, double>>& rest,
    const std::string& comment = "") {
  using detail::yaml_number;
  std::string out;
  if (!comment.empty()) out += "# " + comment + "\n";
  out +=
      "arm:\n  base_link: " + robot.arm.base_link + "\n  tool_link: " + robot.arm.tool_link + "\n";
  out += "hand:\n  frame: " + detail::yaml_pose(robot.hand.tool_T_hand) + "\n";
  out += "  approach_axis: " + detail::yaml_numbers(robot.hand.approach_axis) + "\n";
  out += "  palm_x_axis: " + detail::yaml_numbers(robot.hand.palm_x_axis) + "\n";
  if (robot.hand.uniform_roll) out += "  roll: uniform\n";
  out += "  fingers:\n";
  for (const FingerDescription& f : robot.hand.fingers) {
    out += "    - name: " + f.name + "\n";
    out += "      tip_link: " + f.tip_link + "\n";
    out += "      joints: " + detail::yaml_texts(f.joints) + "\n";
    out += "      contact_point: " + detail::yaml_numbers(f.contact_point) + "\n";
    out += "      force_direction: " + detail::yaml_numbers(f.force_direction) + "\n";
    out += "      fingertip_radius: " + yaml_number(f.fingertip_radius) + "\n";
    out += "      link_radius: " + yaml_number(f.link_radius) + "\n";
    out += "      open: " + detail::yaml_numbers(f.open) + "\n";
    if (!f.contact_links.empty())
      out += "      contact_links: " + detail::yaml_texts(f.contact_links) + "\n";
  }
  if (!robot.allowed_collisions.empty()) {
    out += "allowed_collisions:\n";
    for (const auto& [a, b] : robot.allowed_collisions) out += "  - [" + a + ", " + b + "]\n";
  }
  if (!rest.empty()) {
    out += "rest:\n";
    for (const auto& [joint, value] : rest) out += "  " + joint + ": " + yaml_number(value) + "\n";
  }
  return out;
}

}  // namespace igmp
