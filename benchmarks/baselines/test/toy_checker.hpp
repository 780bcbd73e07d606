/// @file toy_checker.hpp
/// A small stand-in collision checker for the baselines' tests: SpaceJustin's right arm links as
/// capsules (from Arm::link_poses) and the hand's finger capsules against a table half-space and
/// an upright cylinder (the target), no self-collision. It has the interface of the integrated
/// planner's checker (is_valid, is_valid_motion, set_finger_joints, is_valid_grasp), so the
/// baselines can be tested without FCL. Not a model of the real geometry.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "igmp/grasp/hand_collision.hpp"
#include "igmp/models/spacejustin/arm.hpp"
#include "igmp/models/spacejustin/hand.hpp"
#include "igmp/planning/interpolating_motion_validator.hpp"

namespace igmp::baselines::test {

class ToyChecker {
 public:
  using Q = spacejustin::Arm::Configuration;
  using F = spacejustin::Hand::FingerJoints;

  ToyChecker(const spacejustin::Arm& arm, const spacejustin::Hand& hand, Eigen::Vector3d object,
             double radius, double half_height, double table_top, double resolution = 0.01)
      : arm_(arm),
        hand_(hand),
        model_(hand),
        object_(object),
        radius_(radius),
        half_height_(half_height),
        table_top_(table_top),
        resolution_(resolution) {
    for (std::size_t i = 0; i < 5; ++i) fingers_[i] = hand.open_joints(i);
    poses_.resize(arm.link_count());
  }

  void set_finger_joints(std::span<const F> fingers) {
    for (std::size_t i = 0; i < 5; ++i) fingers_[i] = fingers[i];
  }
  bool is_valid(const Q& q) {
    ++checks_;
    return arm_.within_limits(q) && free(q, fingers_, false);
  }
  bool is_valid_grasp(const Q& q, std::span<const F> fingers) {
    std::array<F, 5> f;
    for (std::size_t i = 0; i < 5; ++i) f[i] = fingers[i];
    return arm_.within_limits(q) && free(q, f, true);
  }
  bool is_valid_motion(const Q& a, const Q& b) {
    const std::size_t steps = segment_steps(a, b, resolution_);
    for (std::size_t s = 1; s <= steps; ++s)
      if (!is_valid(Q(a + (double(s) / double(steps)) * (b - a)))) return false;
    return true;
  }
  std::size_t checks() const { return checks_; }

 private:
  // Signed distance of a capsule to the cylinder (approximate: point-segment in the xy plane after
  // clamping z), and whether it is below the table top in the table region x > 0.3.
  bool capsule_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                    bool object) const {
    for (int k = 0; k <= 8; ++k) {
      const Eigen::Vector3d p = a + (k / 8.0) * (b - a);
      if (p.x() > 0.3 && p.z() - r < table_top_) return false;
      if (object) {
        const double dz = std::max(0.0, std::abs(p.z() - object_.z()) - half_height_);
        const double dxy =
            std::max(0.0, std::hypot(p.x() - object_.x(), p.y() - object_.y()) - radius_);
        if (std::hypot(dz, dxy) < r) return false;
      }
    }
    return true;
  }
  bool free(const Q& q, const std::array<F, 5>& fingers, bool grasp) {
    arm_.link_poses(q, poses_);
    const std::array<double, 9> radii = {0, 0, 0.07, 0, 0.065, 0, 0.06, 0.045, 0};
    for (std::size_t l = 2; l + 1 < poses_.size(); ++l)
      if (radii[l] > 0 &&
          !capsule_free(poses_[l].translation(), poses_[l + 1].translation(), radii[l], true))
        return false;
    const Eigen::Isometry3d world_T_hand = poses_.back();
    // palm as a sphere of 5 cm at 5 cm along the palm z
    const Eigen::Vector3d palm =
        world_T_hand * (spacejustin::Hand::hand_T_palm() * Eigen::Vector3d(0, 0, 0.05));
    if (!capsule_free(palm, palm, 0.05, true)) return false;
    for (std::size_t i = 0; i < 5; ++i) {
      const FingerShape s = model_.finger_shape(i, fingers[i]);
      for (std::size_t c = 0; c < s.count; ++c) {
        const bool tip_part = c >= 2;
        if (!capsule_free(world_T_hand * s.capsules[c].a, world_T_hand * s.capsules[c].b,
                          s.capsules[c].radius, !(grasp && tip_part)))
          return false;
      }
    }
    return true;
  }

  const spacejustin::Arm& arm_;
  const spacejustin::Hand& hand_;
  HandCollisionModel<spacejustin::Hand> model_;
  Eigen::Vector3d object_;
  double radius_, half_height_, table_top_, resolution_;
  std::array<F, 5> fingers_;
  std::vector<Eigen::Isometry3d> poses_;
  std::size_t checks_ = 0;
};

}  // namespace igmp::baselines::test
