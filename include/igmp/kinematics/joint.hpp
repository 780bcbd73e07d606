/// @file joint.hpp
/// One joint of a kinematic tree (revolute, prismatic or fixed, optionally coupled to another
/// joint) and its motion transform. The thesis' robot needs the coupling for the DLR-HIT II hand,
/// whose distal joint follows the middle one 1:1 (thesis section 3.1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

namespace igmp {

/// How a joint moves its child link relative to the joint frame.
enum class JointType {
  kRevolute,   ///< Rotation by the joint value (rad) about `axis`.
  kPrismatic,  ///< Translation by the joint value (m) along `axis`.
  kFixed,      ///< No motion; the child is rigidly attached.
};

/// Coupling of a joint to an independent ("master") joint: value = ratio * master + offset.
/// A coupled joint adds no variable to the configuration (thesis section 3.1: the DLR-HIT II
/// distal joint is coupled 1:1 to the middle joint).
struct JointMimic {
  std::size_t master_joint = 0;  ///< Index of the independent joint it follows.
  double ratio = 1.0;            ///< Multiplier of the master value.
  double offset = 0.0;           ///< Added after the multiplication (rad or m).
};

/// A joint of a `KinematicTree`. Frames follow URDF: the child link frame is
/// parent_link_T_child = parent_T_joint * motion(value), so the joint axis is expressed in both the
/// joint frame and the child link frame (they coincide at value 0).
struct Joint {
  std::string name;                                                  ///< For reports.
  JointType type = JointType::kFixed;                                ///< Motion kind.
  std::size_t parent_link = 0;                                       ///< Index of the parent link.
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();  ///< Joint frame in the parent.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< Unit motion axis in the joint frame.
  double lower = 0.0;                               ///< Lower limit (rad or m).
  double upper = 0.0;                               ///< Upper limit (rad or m).
  std::optional<JointMimic> mimic;                  ///< Set for coupled joints.
};

/// The motion part of a joint: a rotation about or a translation along the unit `axis`.
inline Eigen::Isometry3d joint_motion(JointType type, const Eigen::Vector3d& axis, double value) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (type == JointType::kRevolute)
    motion.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
  else if (type == JointType::kPrismatic)
    motion.translation() = value * axis;
  return motion;
}

}  // namespace igmp
