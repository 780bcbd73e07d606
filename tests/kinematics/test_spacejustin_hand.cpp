// SpaceJustin DLR-HIT II hand: coupling, fingertips against hand computation, thumb opposition,
// frames and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>

#include "igmp/core/concepts.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/models/spacejustin/hand.hpp"

namespace {

using igmp::spacejustin::Hand;
using FingerJoints = Hand::FingerJoints;

static_assert(igmp::Hand<Hand>);

constexpr double kDeg = std::numbers::pi / 180;

TEST(SpaceJustinHand, DistalJointFollowsTheMiddleJoint) {
  const Hand hand;
  igmp::Rng rng(1);
  for (std::size_t i = 0; i < Hand::kFingers; ++i) {
    for (int k = 0; k < 20; ++k) {
      const FingerJoints j =
          igmp::uniform_in_box(rng, hand.finger_lower_limits(i), hand.finger_upper_limits(i));
      std::array<Eigen::Isometry3d, 3> links;
      hand.finger_link_poses(i, j, links);
      // Angle between consecutive link axes: proximal->medial = middle joint, medial->distal =
      // distal joint, which must equal the middle one (1:1 coupling).
      const double middle =
          std::acos(std::clamp(links[0].linear().col(2).dot(links[1].linear().col(2)), -1.0, 1.0));
      const double distal =
          std::acos(std::clamp(links[1].linear().col(2).dot(links[2].linear().col(2)), -1.0, 1.0));
      EXPECT_NEAR(middle, j(2), 1e-7);
      EXPECT_NEAR(distal, j(2), 1e-7);
      EXPECT_DOUBLE_EQ(Hand::distal_joint(j), j(2));
      // All three flexion axes are the same line direction (planar finger).
      EXPECT_LT((links[0].linear().col(1) - links[2].linear().col(1)).norm(), 1e-12);
      // Link origins are the joint positions along the previous links.
      EXPECT_LT((links[1].translation() - 0.055 * links[0].linear().col(2)).norm(), 1e-12);
      EXPECT_LT((links[2].translation() - links[1].translation() - 0.025 * links[1].linear().col(2))
                    .norm(),
                1e-12);
      EXPECT_LT((hand.fingertip(i, j) - links[2] * Eigen::Vector3d(0, 0, 0.025)).norm(), 1e-12);
    }
  }
}

TEST(SpaceJustinHand, FingertipsEqualHandComputation) {
  const Hand hand;
  // Stretched finger: the tip sphere centre is 0.055 + 0.025 + 0.025 m along z.
  EXPECT_LT((hand.fingertip(1, FingerJoints(0, 0, 0)) - Eigen::Vector3d(0, 0, 0.105)).norm(),
            1e-15);
  // t1 = t2 = 30 deg: segment angles 30, 60, 90 deg from z toward x.
  const double x = 0.055 * 0.5 + 0.025 * std::sqrt(3.0) / 2 + 0.025;
  const double z = 0.055 * std::sqrt(3.0) / 2 + 0.025 * 0.5;
  EXPECT_LT(
      (hand.fingertip(2, FingerJoints(0, 30 * kDeg, 30 * kDeg)) - Eigen::Vector3d(x, 0, z)).norm(),
      1e-15);
  // Abduction of 20 deg rotates that point about the base x axis.
  const double s = std::sin(20 * kDeg), c = std::cos(20 * kDeg);
  EXPECT_LT((hand.fingertip(0, FingerJoints(20 * kDeg, 30 * kDeg, 30 * kDeg)) -
             Eigen::Vector3d(x, -s * z, c * z))
                .norm(),
            1e-15);
  // Force direction at that posture: the distal link's normal, 90 deg flexed: -z in the plane.
  EXPECT_LT(
      (hand.force_direction(3, FingerJoints(0, 30 * kDeg, 30 * kDeg)) - Eigen::Vector3d(0, 0, -1))
          .norm(),
      1e-15);
  EXPECT_LT((hand.force_direction(4, FingerJoints(0, 0, 0)) - Eigen::Vector3d(1, 0, 0)).norm(),
            1e-15);
}

TEST(SpaceJustinHand, ForceDirectionIsAUnitPadNormal) {
  const Hand hand;
  igmp::Rng rng(2);
  for (int k = 0; k < 100; ++k) {
    const std::size_t i = igmp::uniform_index(rng, Hand::kFingers);
    const FingerJoints j =
        igmp::uniform_in_box(rng, hand.finger_lower_limits(i), hand.finger_upper_limits(i));
    const Eigen::Vector3d f = hand.force_direction(i, j);
    EXPECT_NEAR(f.norm(), 1.0, 1e-14);
    std::array<Eigen::Isometry3d, 3> links;
    hand.finger_link_poses(i, j, links);
    EXPECT_NEAR(f.dot(links[2].linear().col(2)), 0.0, 1e-14);  // normal to the distal link
    EXPECT_NEAR(f.dot(links[2].linear().col(1)), 0.0, 1e-14);  // in the flexion plane
    // It points the way the tip moves when the finger flexes further (finite difference).
    FingerJoints more = j;
    more(2) += 1e-6;
    EXPECT_GT((hand.fingertip(i, more) - hand.fingertip(i, j)).dot(f), 0.0);
  }
}

TEST(SpaceJustinHand, ThumbIsOpposedToTheIndexFinger) {
  const Hand hand;
  auto in_hand = [&](std::size_t i, const FingerJoints& j) {
    return Eigen::Vector3d(hand.finger_base(i).linear() * hand.force_direction(i, j));
  };
  // Mid flexion (distal link at 45 deg): pads exactly face each other.
  const FingerJoints mid(0, 15 * kDeg, 15 * kDeg);
  EXPECT_NEAR(in_hand(Hand::kThumb, mid).dot(in_hand(Hand::kIndex, mid)), -1.0, 1e-12);
  // Around that posture they stay roughly anti-parallel.
  EXPECT_LT(in_hand(Hand::kThumb, FingerJoints(0, 20 * kDeg, 20 * kDeg))
                .dot(in_hand(Hand::kIndex, FingerJoints(0, 10 * kDeg, 10 * kDeg))),
            -0.9);
  // The tips can meet: at some common posture thumb and index sphere centres come within two
  // fingertip radii of each other (they close onto small objects).
  double closest = 1.0;
  for (double t1 = 0; t1 <= 75; t1 += 2.5)
    for (double t2 = 0; t2 <= 75; t2 += 2.5) {
      const FingerJoints j(0, t1 * kDeg, t2 * kDeg);
      const Eigen::Vector3d thumb = hand.finger_base(Hand::kThumb) * hand.fingertip(0, j);
      const Eigen::Vector3d index = hand.finger_base(Hand::kIndex) * hand.fingertip(1, j);
      closest = std::min(closest, (thumb - index).norm());
    }
  EXPECT_LT(closest, 2 * hand.fingertip_radius());
  // The thumb stands out of the palm side: its stretched direction is the palm normal x_P.
  const Eigen::Isometry3d palm_T_thumb = Hand::palm_T_hand() * hand.finger_base(Hand::kThumb);
  EXPECT_LT((palm_T_thumb.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(palm_T_thumb.translation().x(), Hand::kThumbBaseHeight, 1e-12);
}

TEST(SpaceJustinHand, FrameConventions) {
  const Hand hand;
  EXPECT_EQ(hand.finger_count(), 5u);
  EXPECT_EQ(hand.approach_axis(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(hand.palm_x_axis(), Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d palm_T_hand = Hand::palm_T_hand();
  EXPECT_NEAR(palm_T_hand.linear().determinant(), 1.0, 1e-15);
  // Approach 30 deg from the wrist axis (palm z), toward the palm side (+x_P).
  const Eigen::Vector3d approach = palm_T_hand.linear() * hand.approach_axis();
  EXPECT_NEAR(approach.z(), std::cos(30 * kDeg), 1e-15);
  EXPECT_GT(approach.x(), 0.0);
  // Palm x: the finger direction made orthogonal to the approach axis.
  const Eigen::Vector3d fingers = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d expected_x = (fingers - fingers.dot(approach) * approach).normalized();
  EXPECT_LT((palm_T_hand.linear() * hand.palm_x_axis() - expected_x).norm(), 1e-15);
  // Finger bases 1-4 at the URDF positions (palm frame), splay about x_P.
  const std::array<Eigen::Vector3d, 4> urdf = {
      Eigen::Vector3d(-0.0025, 0.0368, 0.1087), Eigen::Vector3d(-0.0037, 0.0100, 0.1190),
      Eigen::Vector3d(-0.0025, -0.0168, 0.1140), Eigen::Vector3d(0.0010, -0.0434, 0.0950)};
  const std::array<double, 4> splay = {5, 0, -5, -10};
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigen::Isometry3d palm_T_base = palm_T_hand * hand.finger_base(k + 1);
    EXPECT_LT((palm_T_base.translation() - urdf[k]).norm(), 1e-15);
    EXPECT_NEAR(std::atan2(palm_T_base.linear()(1, 2), palm_T_base.linear()(2, 2)), splay[k] * kDeg,
                1e-12);
    // Fingers 1-4 flex toward the palm side.
    EXPECT_LT((palm_T_base.linear().col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  }
  for (std::size_t i = 0; i < 5; ++i) {
    const Eigen::Matrix3d r = hand.finger_base(i).linear();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    const FingerJoints open = hand.open_joints(i);
    EXPECT_TRUE((open.array() >= hand.finger_lower_limits(i).array()).all());
    EXPECT_TRUE((open.array() <= hand.finger_upper_limits(i).array()).all());
  }
  EXPECT_NEAR(hand.finger_upper_limits(1)(1), 75 * kDeg, 1e-15);
  EXPECT_NEAR(hand.finger_lower_limits(1)(0), -20 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(hand.link_length(0), 0.055);
  EXPECT_DOUBLE_EQ(hand.link_length(2), 0.035);
  EXPECT_DOUBLE_EQ(hand.fingertip_radius(), 0.01);
  EXPECT_EQ(Hand::finger_name(0), "thumb");
  EXPECT_EQ(Hand::finger_name(4), "little");
}

TEST(SpaceJustinHand, RejectsBadInput) {
  const Hand hand;
  EXPECT_THROW((void)hand.finger_base(5), igmp::InvalidArgumentError);
  EXPECT_THROW((void)hand.fingertip(7, FingerJoints::Zero()), igmp::InvalidArgumentError);
  EXPECT_THROW((void)hand.fingertip(1, FingerJoints(0, std::nan(""), 0)),
               igmp::InvalidArgumentError);
  EXPECT_THROW((void)hand.force_direction(1, FingerJoints(0, 0, INFINITY)),
               igmp::InvalidArgumentError);
  EXPECT_THROW((void)hand.link_length(3), igmp::InvalidArgumentError);
  EXPECT_THROW((void)Hand::finger_name(5), igmp::InvalidArgumentError);
}

}  // namespace
