/// @file grasp.hpp
/// The result of a successful goal evaluation (thesis Alg. 3 `validGoal`): a hand pose relative to
/// the object, one contact per participating finger inside its Independent Contact Region, the
/// finger joints that put the fingertips there, and the two qualities the planner uses.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace igmp {

/// A reachable, force-closure, collision-free grasp for one hand pose (thesis sections 3.2, 4.2.1).
///
/// `fingers` has one entry per finger of the hand, in the hand's finger order (for SpaceJustin:
/// thumb, index, middle, ring, little). Fingers that take no part in the grasp have
/// `in_contact == false`, an empty `region`, and `joints` set to a parked posture in which they
/// touch neither the other fingers, the palm nor the object.
struct Grasp {
  /// One finger of the grasp.
  struct Finger {
    /// True when this finger holds a contact (it has an ICR and its fingertip is on `point`).
    bool in_contact = false;
    /// Index of the contact point in the object's pointshell (meaningful only when in contact).
    std::uint32_t point = 0;
    /// Contact position in the object frame: where the refined fingertip touches
    /// (GraspEvaluatorSettings::refine_fingertips): within fingertip_tolerance of the pointshell
    /// point `point`, or, for a finger of fewer than three joints, on its tangent plane within
    /// fingertip_slide of it; the point itself without refinement.
    Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
    /// Outward unit surface normal at the contact, object frame.
    Eigen::Vector3d contact_normal = Eigen::Vector3d::Zero();
    /// The finger's reachable Independent Contact Region: pointshell indices (thesis section 3.2,
    /// "reachable ICR"). Any choice of one point per region is force closure with a quality of at
    /// least qs * Q of the prototype grasp. Always contains `point` when in contact.
    std::vector<std::uint32_t> region;
    /// Actuated finger joints, as many as the hand's finger has (coupled joints are derived by the
    /// hand model). From the finger workspace voxel of the contact (the IK look-up table of
    /// section 3.2), refined onto the contact, or the parked posture.
    Eigen::VectorXd joints;
  };

  /// Pose of the hand (palm) frame in the object frame.
  Eigen::Isometry3d object_T_hand = Eigen::Isometry3d::Identity();
  /// Per finger of the hand, in the hand's finger order.
  std::vector<Finger> fingers;
  /// Largest-ball (epsilon) quality of the chosen contacts (distance from the wrench-space origin
  /// to the nearest facet of the hull of their primitive wrenches, thesis section 3.2).
  double epsilon_quality = 0.0;
  /// Epsilon quality Q of the prototype force-closure grasp the regions grow from; the
  /// regions guarantee a quality of at least qs * Q for every choice of one point per region.
  double prototype_quality = 0.0;
  /// Q_ICR, the product of the region sizes (thesis eq. (3.1)); the planner weighs goal trees by it
  /// (eq. (4.5)). A double because the product of five region sizes can exceed 32 bits.
  double icr_quality = 0.0;

  /// Number of fingers in contact.
  [[nodiscard]] std::size_t contact_count() const noexcept {
    std::size_t count = 0;
    for (const Finger& finger : fingers) count += finger.in_contact ? 1u : 0u;
    return count;
  }
};

}  // namespace igmp
