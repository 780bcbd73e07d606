// Hand pose construction (section 4.1.3): the approach axis hits the object centre, the rotation
// is a proper rotation, and the roll rules hold, each checked as a direct geometric statement of
// the rule rather than by repeating the construction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "igmp/core/random.hpp"
#include "igmp/sampling/hand_pose.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

using igmp::ConeBranch;
using igmp::ConeRollSettings;
using igmp::Isometry3;
using igmp::Vector3;
constexpr double kPi = std::numbers::pi;

struct Case {
  Vector3 p, centre, approach, palm_x;
};

// Random hand position around a random centre, random hand axes (palm x at a random angle from
// the approach, never parallel), and every third case the SpaceJustin-like axes (z, x).
Case random_case(igmp::Rng& rng, int i) {
  Case c;
  c.centre = igmp::uniform_in_box(rng, Vector3(-0.1, -0.1, -0.1), Vector3(0.1, 0.1, 0.1));
  c.p = c.centre + igmp::uniform(rng, 0.02, 0.3) * igmp::random_unit_vector(rng);
  if (i % 3 == 0) {
    c.approach = Vector3::UnitZ();
    c.palm_x = Vector3::UnitX();
  } else {
    c.approach = igmp::random_unit_vector(rng);
    Vector3 x;
    do x = igmp::random_unit_vector(rng);
    while (x.cross(c.approach).norm() < 0.05);
    c.palm_x = x * igmp::uniform(rng, 0.5, 2.0);  // any length: normalised inside
    c.approach *= igmp::uniform(rng, 0.5, 2.0);
  }
  return c;
}

// Common properties of every constructed pose.
void expect_valid_aimed_pose(const Isometry3& T, const Case& c) {
  const auto R = T.linear();
  EXPECT_LT((R.transpose() * R - igmp::Matrix3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT((T.translation() - c.p).norm(), 1e-15);
  EXPECT_NO_THROW(igmp::require_valid_pose(T, "pose"));
  // The approach line p + t * (R a) passes through the centre, in front of the palm.
  const Vector3 a = R * c.approach.normalized();
  const Vector3 to_centre = c.centre - c.p;
  EXPECT_LT(a.cross(to_centre).norm(), 1e-9) << "distance of the approach line to the centre";
  EXPECT_GT(a.dot(to_centre), 0.0);
}

Vector3 unit_perpendicular(const Vector3& v, const Vector3& d) {
  return (v - v.dot(d) * d).normalized();
}

TEST(ConePlaneIntersection, DirectionsAreHorizontalAtTheConeAngle) {
  igmp::Rng rng(1);
  int exact = 0, missed = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vector3 d = igmp::random_unit_vector(rng);
    const double angle = igmp::uniform(rng, 0.05, kPi - 0.05);
    const auto cut = igmp::cone_plane_intersection(d * 3.0, angle);
    const double h = std::hypot(d.x(), d.y());
    ASSERT_EQ(cut.exact, h >= std::abs(std::cos(angle)));
    for (const Vector3& u : cut.directions) {
      EXPECT_NEAR(u.norm(), 1.0, 1e-12);
      EXPECT_NEAR(u.z(), 0.0, 1e-15);
    }
    if (cut.exact) {
      ++exact;
      for (const Vector3& u : cut.directions) EXPECT_NEAR(std::acos(u.dot(d)), angle, 1e-6);
      EXPECT_GE(d.cross(cut.directions[0]).z(), -1e-12);
      EXPECT_LE(d.cross(cut.directions[1]).z(), 1e-12);
    } else {
      ++missed;
      // Nearest plane direction to the cone: the angle to d is as close to the cone angle as any
      // horizontal direction gets (brute force over azimuths).
      const double best =
          std::abs(std::acos(std::clamp(cut.directions[0].dot(d), -1.0, 1.0)) - angle);
      for (int k = 0; k < 360; ++k) {
        const Vector3 u(std::cos(k * kPi / 180), std::sin(k * kPi / 180), 0);
        EXPECT_LE(best, std::abs(std::acos(std::clamp(u.dot(d), -1.0, 1.0)) - angle) + 1e-9);
      }
    }
  }
  EXPECT_GT(exact, 1000);
  EXPECT_GT(missed, 500);
}

TEST(ConePlaneIntersection, VerticalApproachFallsBackToObjectX) {
  const auto cut = igmp::cone_plane_intersection(Vector3(0, 0, -1), kPi / 3);
  EXPECT_FALSE(cut.exact);
  EXPECT_EQ(cut.directions[0], Vector3::UnitX());
}

TEST(HandPoseConeRule, RuleHoldsOnRandomPositions) {
  igmp::Rng rng(2);
  int checked_exact = 0, checked_fallback = 0;
  for (int i = 0; i < 3000; ++i) {
    const Case c = random_case(rng, i);
    ConeRollSettings settings;
    settings.cone_angle = (i % 2) ? kPi / 3 : igmp::uniform(rng, 0.2, 1.5);
    settings.branch = (i % 4 < 2) ? ConeBranch::kPositive : ConeBranch::kNegative;
    const Isometry3 T = igmp::hand_pose_cone_rule(c.p, c.centre, c.approach, c.palm_x, settings);
    expect_valid_aimed_pose(T, c);
    const Vector3 d = (c.centre - c.p).normalized();
    const Vector3 X = T.linear() * c.palm_x.normalized();  // palm x axis in the object frame
    const Vector3 Xp = unit_perpendicular(X, d);
    const double b = settings.cone_angle;
    const double h = std::hypot(d.x(), d.y());
    if (h >= std::abs(std::cos(b)) + 1e-9) {
      // Seen along the approach, the palm x axis points at a direction of the cone (cos b d +
      // sin b Xp makes the cone angle with d) that lies in the object's x-y plane, on the branch.
      const Vector3 x_new = std::cos(b) * d + std::sin(b) * Xp;
      EXPECT_NEAR(x_new.z(), 0.0, 1e-9) << "case " << i;
      const double side = d.cross(x_new).z();
      if (settings.branch == ConeBranch::kPositive)
        EXPECT_GE(side, -1e-9);
      else
        EXPECT_LE(side, 1e-9);
      ++checked_exact;
    } else if (h > 1e-6) {
      // Fallback: the palm x axis turns toward the horizontal direction of d (or away from it
      // for cones wider than 90 deg), in the vertical plane through d.
      const Vector3 e1 = Vector3(d.x(), d.y(), 0).normalized();
      const Vector3 e2 = Vector3::UnitZ().cross(e1);
      EXPECT_NEAR(Xp.dot(e2), 0.0, 1e-9);
      EXPECT_GT(Xp.dot(e1) * std::cos(b), 0.0);
      ++checked_fallback;
    }
  }
  EXPECT_GT(checked_exact, 1000);
  EXPECT_GT(checked_fallback, 100);
}

TEST(HandPoseConeRule, PalmOnTheConeLandsExactlyOnXNew) {
  // A hand whose palm x axis makes exactly the cone angle with its approach axis: after the roll
  // the palm x axis itself lies in the object's x-y plane at the cone angle from the approach
  // (the thesis' literal statement, "the x-axis of the palm lying on the plane of the object").
  igmp::Rng rng(3);
  const double b = kPi / 3;
  for (int i = 0; i < 2000; ++i) {
    const Vector3 a = igmp::random_unit_vector(rng);
    const Vector3 w = a.unitOrthogonal();
    const Vector3 palm_x = std::cos(b) * a + std::sin(b) * w;
    const Vector3 centre(0.01, -0.02, 0.0);
    const Vector3 p = centre + igmp::uniform(rng, 0.05, 0.2) * igmp::random_unit_vector(rng);
    const Vector3 d = (centre - p).normalized();
    if (std::hypot(d.x(), d.y()) < std::cos(b) + 1e-6) continue;  // cone misses the plane
    const Isometry3 T = igmp::hand_pose_cone_rule(p, centre, a, palm_x);
    const Vector3 X = T.linear() * palm_x;
    EXPECT_NEAR(X.z(), 0.0, 1e-9);
    EXPECT_NEAR(X.dot(d), std::cos(b), 1e-9);
    EXPECT_GE(d.cross(X).z(), -1e-9);  // default branch kPositive
  }
}

TEST(HandPoseConeRule, SpaceJustinAxesSideGraspKeepsPalmXHorizontal) {
  // Approach along z, palm x along x (perpendicular). From the side (horizontal approach) the
  // palm x axis is horizontal; 90 deg to the left of the approach seen from above for kPositive.
  const Vector3 p(0.15, 0.05, 0.0), centre = Vector3::Zero();
  const Isometry3 T = igmp::hand_pose_cone_rule(p, centre, Vector3::UnitZ(), Vector3::UnitX());
  const Vector3 d = (centre - p).normalized();
  const Vector3 X = T.linear().col(0);
  EXPECT_NEAR(X.z(), 0.0, 1e-12);
  EXPECT_NEAR(X.dot(d), 0.0, 1e-12);
  EXPECT_LT((X - Vector3::UnitZ().cross(d)).norm(), 1e-12);
  ConeRollSettings negative;
  negative.branch = ConeBranch::kNegative;
  const Isometry3 T2 =
      igmp::hand_pose_cone_rule(p, centre, Vector3::UnitZ(), Vector3::UnitX(), negative);
  EXPECT_LT((T2.linear().col(0) + Vector3::UnitZ().cross(d)).norm(), 1e-12);
}

TEST(HandPoseConeRule, ApproachOppositeToTheHandAxis) {
  // The aiming rotation has to turn the approach axis by 180 deg (a = +z, d = -z), a special case
  // of the shortest-arc rotation; with a vertical approach the roll falls back to object x.
  const Case c{Vector3(0, 0, 0.2), Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitX()};
  const Isometry3 T = igmp::hand_pose_cone_rule(c.p, c.centre, c.approach, c.palm_x);
  expect_valid_aimed_pose(T, c);
  EXPECT_LT((T.linear().col(0) - Vector3::UnitX()).norm(), 1e-12);
}

TEST(HandPose, AimRotationIsExactEvenForNearlyOppositeAxes) {
  // The aiming rotation alone: a onto d for random pairs, including d = -a and d within 1e-9 of
  // -a (the half-turn branch), checked as R a == d, and for acute pairs as the shortest arc
  // (rotation angle == angle(a, d)).
  igmp::Rng rng(6);
  for (int i = 0; i < 3000; ++i) {
    const Vector3 a = igmp::random_unit_vector(rng);
    Vector3 d = igmp::random_unit_vector(rng);
    if (i % 3 == 1) d = -a;
    if (i % 3 == 2)
      d = (-a + std::pow(10.0, -(i % 10)) * igmp::random_unit_vector(rng)).normalized();
    const Eigen::Quaterniond q = igmp::detail::pca_aim_rotation(a, d);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    EXPECT_LT((q * a - d).norm(), 1e-14) << "case " << i;
    if (a.dot(d) < 0.0) continue;
    const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
    EXPECT_NEAR(angle, std::atan2(a.cross(d).norm(), a.dot(d)), 1e-12) << "case " << i;
  }
}

TEST(HandPoseMainAxis, PalmXParallelToProjectedAxis) {
  igmp::Rng rng(4);
  for (int i = 0; i < 3000; ++i) {
    const Case c = random_case(rng, i);
    const Vector3 axis = igmp::random_unit_vector(rng) * igmp::uniform(rng, 0.1, 3.0);
    const Isometry3 T = igmp::hand_pose_main_axis(c.p, c.centre, c.approach, c.palm_x, axis);
    expect_valid_aimed_pose(T, c);
    const Vector3 d = (c.centre - c.p).normalized();
    const Vector3 X = T.linear() * c.palm_x.normalized();
    const Vector3 axis_perp = axis - axis.dot(d) * d;
    if (axis_perp.norm() < 1e-6) continue;
    const Vector3 Xp = unit_perpendicular(X, d);
    EXPECT_LT(Xp.cross(axis_perp.normalized()).norm(), 1e-9) << "case " << i;
    EXPECT_GT(Xp.dot(axis_perp), 0.0);
    if (i % 3 == 0) {  // palm x perpendicular to the approach: X itself is the projected axis
      EXPECT_LT((X - axis_perp.normalized()).norm(), 1e-9);
    }
  }
}

TEST(HandPoseMainAxis, CanMainAxisFromTheSide) {
  // The can's main axis is z; grasped from the side the palm x axis (toward the fingers) runs up.
  const Isometry3 T =
      igmp::hand_pose_main_axis(Vector3(-0.1, -0.1, 0.02), Vector3::Zero(), Vector3::UnitZ(),
                                Vector3::UnitX(), Vector3::UnitZ());
  const Vector3 d = Vector3(0.1, 0.1, -0.02).normalized();
  const Vector3 expected = unit_perpendicular(Vector3::UnitZ(), d);
  EXPECT_LT((T.linear().col(0) - expected).norm(), 1e-12);
  EXPECT_GT(T.linear().col(0).z(), 0.9);
}

TEST(HandPoseMainAxis, FingersAroundWrapTheAxis) {
  igmp::Rng rng(14);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Case c = random_case(rng, i);
    const Vector3 axis = igmp::random_unit_vector(rng) * igmp::uniform(rng, 0.1, 3.0);
    const Isometry3 T = igmp::hand_pose_main_axis(c.p, c.centre, c.approach, c.palm_x, axis,
                                                  igmp::MainAxisRoll::kFingersAround);
    expect_valid_aimed_pose(T, c);
    const Vector3 d = (c.centre - c.p).normalized();
    if (d.cross(axis).norm() < 1e-6 * axis.norm()) continue;
    ++checked;
    // Seen along the approach the palm x axis is perpendicular to the main axis, on the
    // documented side: it is d x axis / |d x axis|, so d x X points along -axis.
    const Vector3 Xp = unit_perpendicular(T.linear() * c.palm_x.normalized(), d);
    EXPECT_LT(std::abs(Xp.dot(axis.normalized())), 1e-9) << "case " << i;
    EXPECT_LT((Xp - d.cross(axis).normalized()).norm(), 1e-9) << "case " << i;
    EXPECT_LT(d.cross(Xp).dot(axis), 0.0);
  }
  EXPECT_GT(checked, 2500);
}

TEST(HandPoseMainAxis, CanFromTheSideWithFingersAround) {
  // Can axis z, hand at (-0.1, -0.1, 0.02): d x z = (1, -1, 0) / sqrt 2 by hand, and the hand's y
  // axis (toward the little finger on SpaceJustin) points down the axis.
  const Isometry3 T = igmp::hand_pose_main_axis(
      Vector3(-0.1, -0.1, 0.02), Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitX(),
      Vector3::UnitZ(), igmp::MainAxisRoll::kFingersAround);
  EXPECT_LT((T.linear().col(0) - Vector3(1.0, -1.0, 0.0) / std::sqrt(2.0)).norm(), 1e-12);
  EXPECT_LT(T.linear().col(1).z(), -0.9);
  // Along the axis both readings fall back to the object's x axis.
  const Isometry3 top = igmp::hand_pose_main_axis(
      Vector3(0, 0, 0.15), Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitX(), Vector3::UnitZ(),
      igmp::MainAxisRoll::kFingersAround);
  EXPECT_LT((top.linear().col(0) - Vector3::UnitX()).norm(), 1e-12);
}

TEST(HandPoseMainAxis, AxisAlongTheApproachFallsBackToObjectX) {
  // Top grasp of a can: approach along -z, main axis z: the roll uses the object's x axis.
  const Isometry3 T = igmp::hand_pose_main_axis(
      Vector3(0, 0, 0.15), Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitX(), Vector3::UnitZ());
  EXPECT_LT((T.linear().col(0) - Vector3::UnitX()).norm(), 1e-12);
  EXPECT_LT((T.linear().col(2) + Vector3::UnitZ()).norm(), 1e-12);
  // Approach along -x with main axis x: object x is parallel too, so object y is used.
  const Isometry3 T2 = igmp::hand_pose_main_axis(
      Vector3(0.15, 0, 0), Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitX(), Vector3::UnitX());
  EXPECT_LT((T2.linear().col(0) - Vector3::UnitY()).norm(), 1e-12);
}

TEST(HandPoseRollTarget, ArbitraryTarget) {
  igmp::Rng rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Case c = random_case(rng, i);
    const Vector3 target = igmp::random_unit_vector(rng);
    const Vector3 d = (c.centre - c.p).normalized();
    if ((target - target.dot(d) * d).norm() < 1e-6) continue;
    const Isometry3 T =
        igmp::hand_pose_with_roll_target(c.p, c.centre, c.approach, c.palm_x, target);
    expect_valid_aimed_pose(T, c);
    const Vector3 Xp = unit_perpendicular(T.linear() * c.palm_x.normalized(), d);
    EXPECT_LT((Xp - unit_perpendicular(target, d)).norm(), 1e-9);
  }
}

// A hand without palm_x_axis() (the palm x axis is then the hand frame's x) and one with it.
struct HandBase {
  using FingerJoints = Eigen::Vector3d;
  std::size_t finger_count() const { return 1; }
  Eigen::Isometry3d finger_base(std::size_t) const { return Eigen::Isometry3d::Identity(); }
  Eigen::Vector3d fingertip(std::size_t, const FingerJoints& j) const { return j; }
  Eigen::Vector3d force_direction(std::size_t, const FingerJoints&) const {
    return Eigen::Vector3d::UnitZ();
  }
  FingerJoints finger_lower_limits(std::size_t) const { return FingerJoints::Zero(); }
  FingerJoints finger_upper_limits(std::size_t) const { return FingerJoints::Ones(); }
  Eigen::Vector3d approach_axis() const { return Vector3(0, 0.5, std::sqrt(0.75)); }
};
struct HandWithPalmX : HandBase {
  Eigen::Vector3d palm_x_axis() const { return Vector3(0, std::sqrt(0.75), -0.5); }
};
static_assert(igmp::Hand<HandBase> && igmp::Hand<HandWithPalmX>);

TEST(HandPose, HandOverloadsUseTheHandsAxes) {
  const Vector3 p(0.1, -0.08, 0.05), centre(0.0, 0.0, 0.01), axis(0.2, 0.1, 1.0);
  const HandBase plain;
  const HandWithPalmX with_x;
  EXPECT_TRUE(
      igmp::hand_pose_cone_rule(plain, p, centre)
          .isApprox(igmp::hand_pose_cone_rule(p, centre, plain.approach_axis(), Vector3::UnitX()),
                    1e-15));
  EXPECT_TRUE(igmp::hand_pose_cone_rule(with_x, p, centre)
                  .isApprox(igmp::hand_pose_cone_rule(p, centre, with_x.approach_axis(),
                                                      with_x.palm_x_axis()),
                            1e-15));
  EXPECT_TRUE(igmp::hand_pose_main_axis(with_x, p, centre, axis)
                  .isApprox(igmp::hand_pose_main_axis(p, centre, with_x.approach_axis(),
                                                      with_x.palm_x_axis(), axis),
                            1e-15));
  EXPECT_FALSE(igmp::hand_pose_cone_rule(plain, p, centre)
                   .isApprox(igmp::hand_pose_cone_rule(with_x, p, centre), 1e-6));
}

TEST(HandPose, BadInputThrowsNamingTheArgument) {
  const Vector3 p(0.1, 0, 0), c = Vector3::Zero(), a = Vector3::UnitZ(), x = Vector3::UnitX();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using igmp::test::thrown_argument;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(c, c, a, x); }), "object_p_hand");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_main_axis(c, c, a, x, a); }),
            "object_p_hand");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(Vector3(nan, 0, 0), c, a, x); }),
            "object_p_hand");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, Vector3(0, nan, 0), a, x); }),
            "object_p_centre");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, Vector3::Zero(), x); }),
            "hand_approach");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, a, Vector3::Zero()); }),
            "hand_palm_x");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, a, -2.0 * a); }),
            "hand_palm_x");
  ConeRollSettings bad;
  bad.cone_angle = 0.0;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, a, x, bad); }),
            "cone_angle");
  bad.cone_angle = kPi;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, a, x, bad); }),
            "cone_angle");
  bad.cone_angle = nan;
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_cone_rule(p, c, a, x, bad); }),
            "cone_angle");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_main_axis(p, c, a, x, Vector3::Zero()); }),
            "object_main_axis");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::hand_pose_with_roll_target(p, c, a, x, -p); }),
            "object_roll_target");
  EXPECT_EQ(thrown_argument([&] { (void)igmp::cone_plane_intersection(Vector3::Zero(), 1.0); }),
            "approach_direction");
}

}  // namespace
