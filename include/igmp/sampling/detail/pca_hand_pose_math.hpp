/// @file pca_hand_pose_math.hpp
/// Internal geometry of hand_pose.hpp: aiming the approach axis and rolling about it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>

#include "igmp/core/error.hpp"
#include "igmp/core/types.hpp"

namespace igmp::detail {

/// The hand aimed at the object but not yet rolled (section 4.1.3, before step 1).
struct PcaApproachFrame {
  Vector3 direction;  ///< unit approach direction d = (centre - p) / |centre - p|, object frame
  Eigen::Quaterniond aim;  ///< shortest rotation taking the hand's approach axis onto d
  Vector3 palm_x;          ///< the palm x axis after `aim`, object frame (unit)
};

/// v minus its component along the unit vector d.
inline Vector3 pca_perpendicular_part(const Vector3& v, const Vector3& d) {
  return v - v.dot(d) * d;
}

/// A rotation taking the unit vector a onto the unit vector d. For a . d >= 0 it is the shortest
/// arc, the quaternion (1 + a.d, a x d) normalised, which is well conditioned there. For obtuse
/// angles the shortest arc's axis is ill-conditioned (a x d -> 0 as d -> -a), so the rotation is
/// split into a half turn about an axis perpendicular to a (a -> -a) and the now acute arc from -a
/// to d: exact for d = -a and accurate near it, at the price of some twist about d, which the roll
/// step fixes afterwards anyway. (Written out instead of Eigen's Quaternion::FromTwoVectors, whose
/// SVD fallback makes GCC 12 warn -Wmaybe-uninitialized inside Eigen.)
inline Eigen::Quaterniond pca_aim_rotation(const Vector3& a, const Vector3& d) {
  const auto acute = [](const Vector3& from, const Vector3& to) {
    const Vector3 axis = from.cross(to);
    return Eigen::Quaterniond(1.0 + from.dot(to), axis.x(), axis.y(), axis.z()).normalized();
  };
  if (a.dot(d) >= 0.0) return acute(a, d);
  const Vector3 u = a.unitOrthogonal();
  const Eigen::Quaterniond half_turn(0.0, u.x(), u.y(), u.z());
  return acute(-a, d) * half_turn;
}

/// Validates the inputs shared by all hand-pose rules and aims the approach axis at the centre.
inline PcaApproachFrame pca_approach_frame(const Vector3& object_p_hand,
                                           const Vector3& object_p_centre,
                                           const Vector3& hand_approach,
                                           const Vector3& hand_palm_x) {
  require_finite(object_p_hand, "object_p_hand");
  require_finite(object_p_centre, "object_p_centre");
  require_finite(hand_approach, "hand_approach");
  require_finite(hand_palm_x, "hand_palm_x");
  const Vector3 to_centre = object_p_centre - object_p_hand;
  const double distance = to_centre.norm();
  if (!(distance > 1e-12))
    throw InvalidArgumentError("object_p_hand", "coincides with the object centre " +
                                                    format_values(object_p_centre) +
                                                    ": no approach direction is defined");
  const double approach_norm = hand_approach.norm();
  if (!(approach_norm > 1e-12))
    throw InvalidArgumentError("hand_approach", "is zero: " + format_values(hand_approach));
  const double palm_norm = hand_palm_x.norm();
  if (!(palm_norm > 1e-12))
    throw InvalidArgumentError("hand_palm_x", "is zero: " + format_values(hand_palm_x));
  const Vector3 a = hand_approach / approach_norm;
  const Vector3 x = hand_palm_x / palm_norm;
  // A palm x axis along the approach axis does not move when the hand rolls: no roll rule can act.
  if (!(a.cross(x).norm() > 1e-9))
    throw InvalidArgumentError("hand_palm_x", "is parallel to hand_approach " + format_values(a) +
                                                  ": " + format_values(hand_palm_x));
  PcaApproachFrame frame;
  frame.direction = to_centre / distance;
  frame.aim = pca_aim_rotation(a, frame.direction);
  frame.palm_x = frame.aim * x;
  return frame;
}

/// Steps 2-4 of section 4.1.3: the roll angle about d from the projected palm x axis to
/// `target_perpendicular` (already perpendicular to d, non-zero), composed with the aim.
inline Isometry3 pca_rolled_pose(const Vector3& object_p_hand, const PcaApproachFrame& frame,
                                 const Vector3& target_perpendicular) {
  const Vector3& d = frame.direction;
  const Vector3 x = pca_perpendicular_part(frame.palm_x, d);
  const double angle =
      std::atan2(d.dot(x.cross(target_perpendicular)), x.dot(target_perpendicular));
  const Eigen::Quaterniond rotation =
      (Eigen::Quaterniond(Eigen::AngleAxisd(angle, d)) * frame.aim).normalized();
  Isometry3 object_T_hand = Isometry3::Identity();
  object_T_hand.linear() = rotation.toRotationMatrix();
  object_T_hand.translation() = object_p_hand;
  return object_T_hand;
}

}  // namespace igmp::detail
