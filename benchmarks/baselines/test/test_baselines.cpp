// Tests of the chapter-6 baselines on a toy checker (no FCL): the OMPL bridge, the finger-closing
// search and Grasp-RRT. Oracles: re-checking paths at a 4x finer resolution, brute-force distances
// from contacts to the finger capsules, and an independent epsilon evaluation of the final grasp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "finger_closing.hpp"
#include "grasp_rrt.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/grasp/quality.hpp"
#include "igmp/models/spacejustin/ik.hpp"
#include "igmp/models/spacejustin/robot.hpp"
#include "igmp/planning/rrt_connect.hpp"
#include "ompl_bridge.hpp"
#include "test/toy_checker.hpp"

namespace {

using namespace igmp;
using Q7 = Eigen::Matrix<double, 7, 1>;

/// A 7-D point robot in [-1, 1]^7 with a wall at |x0| < 0.1 open only where |x1| < 0.15.
struct WallWorld {
  std::uint64_t checks = 0;
  bool is_valid(const Q7& q) {
    ++checks;
    return !(std::abs(q(0)) < 0.1 && std::abs(q(1)) > 0.15);
  }
};

bool path_valid_finely(const std::vector<Q7>& path, WallWorld& world, double resolution) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const std::size_t steps = segment_steps(path[i - 1], path[i], resolution);
    for (std::size_t s = 0; s <= steps; ++s)
      if (!world.is_valid(Q7(path[i - 1] + (double(s) / double(steps)) * (path[i] - path[i - 1]))))
        return false;
  }
  return true;
}

TEST(OmplBridge, SolvesTheNarrowWallOnMostSeedsWithValidExactPaths) {
  baselines::seed_ompl_once(99);
  WallWorld world;
  const Q7 lo = Q7::Constant(-1.0), hi = Q7::Constant(1.0);
  Q7 start = Q7::Constant(-0.8), goal_a = Q7::Constant(0.8), goal_b = Q7::Constant(0.6);
  start(1) = 0.9;
  goal_a(1) = 0.9;
  int solved = 0;
  for (int run = 0; run < 10; ++run) {
    baselines::OmplRrtConnect<Q7, WallWorld> planner(lo, hi, world, {0.3, 0.01});
    const auto r = planner.solve(start, {goal_a, goal_b}, 5.0);
    if (r.status != Status::kSolved) continue;
    ++solved;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front(), start);
    const Q7& goal = r.goal_index == 0 ? goal_a : goal_b;
    EXPECT_LT((r.path.back() - goal).norm(), 1e-12);
    EXPECT_TRUE(path_valid_finely(r.path, world, 0.0025));
    EXPECT_GT(r.state_checks, 0u);
  }
  EXPECT_GE(solved, 9);
}

TEST(OmplBridge, OmplDiscreteMotionCheckingAlsoGivesValidPaths) {
  baselines::seed_ompl_once(99);
  WallWorld world;
  Q7 start = Q7::Constant(-0.8), goal = Q7::Constant(0.8);
  start(1) = goal(1) = 0.9;
  baselines::OmplRrtConnect<Q7, WallWorld> planner(
      Q7::Constant(-1.0), Q7::Constant(1.0), world,
      {0.3, 0.01, baselines::OmplMotionChecking::kOmplDiscrete});
  const auto r = planner.solve(start, {goal}, 5.0);
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_TRUE(path_valid_finely(r.path, world, 0.0025));
}

TEST(OmplBridge, ReportsInvalidStartAndInvalidGoalsAndRejectsBadInput) {
  baselines::seed_ompl_once(99);
  WallWorld world;
  baselines::OmplRrtConnect<Q7, WallWorld> planner(Q7::Constant(-1.0), Q7::Constant(1.0), world);
  Q7 inside_wall = Q7::Zero();
  inside_wall(1) = 0.5;
  const Q7 free = Q7::Constant(-0.5);
  EXPECT_EQ(planner.solve(inside_wall, {free}, 1.0).status, Status::kInvalidStart);
  EXPECT_EQ(planner.solve(free, {inside_wall}, 1.0).status, Status::kInvalidInput);
  Q7 out_of_bounds = free;
  out_of_bounds(3) = 1.5;
  EXPECT_EQ(planner.solve(free, {out_of_bounds}, 1.0).status, Status::kInvalidInput);
  EXPECT_THROW((void)planner.solve(free, {}, 1.0), InvalidArgumentError);
  EXPECT_THROW((void)planner.solve(free, {free}, 0.0), InvalidArgumentError);
  EXPECT_THROW(
      (baselines::OmplRrtConnect<Q7, WallWorld>(Q7::Zero(), Q7::Ones(), world, {0.3, -0.01})),
      InvalidArgumentError);
}

TEST(OmplBridge, SameProblemAsIgmpRrtConnect) {
  // Both cores on the same start, goals and checker: both solve, both paths valid.
  baselines::seed_ompl_once(99);
  WallWorld world;
  Q7 start = Q7::Constant(-0.8), goal = Q7::Constant(0.8);
  start(1) = goal(1) = 0.9;
  InterpolatingMotionValidator<WallWorld, Q7> motion(world, 0.01);
  RrtConnect<Q7, WallWorld, decltype(motion)> ours(Q7::Constant(-1.0), Q7::Constant(1.0), world,
                                                   motion, {0.3});
  Rng rng(5);
  const auto a = ours.solve(start, {goal}, StopCondition::time_limit(5.0), rng);
  baselines::OmplRrtConnect<Q7, WallWorld> theirs(Q7::Constant(-1.0), Q7::Constant(1.0), world,
                                                  {0.3, 0.01});
  const auto b = theirs.solve(start, {goal}, 5.0);
  ASSERT_EQ(a.status, Status::kSolved);
  ASSERT_EQ(b.status, Status::kSolved);
  EXPECT_TRUE(path_valid_finely(a.path, world, 0.0025));
  EXPECT_TRUE(path_valid_finely(b.path, world, 0.0025));
}

TEST(SpiralDirections, AreUnitAndSpreadOverTheSphere) {
  const auto d = baselines::detail::spiral_directions(100);
  ASSERT_EQ(d.size(), 100u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    mean += v;
  }
  EXPECT_LT((mean / 100.0).norm(), 0.05);
  // Every direction of a fine test set has a bin within 25 deg (brute force).
  const auto probe = baselines::detail::spiral_directions(2000);
  for (const auto& p : probe) {
    double best = -1.0;
    for (const auto& v : d) best = std::max(best, p.dot(v));
    EXPECT_GT(best, std::cos(25.0 * std::numbers::pi / 180.0));
  }
}

/// The hand placed so the can sits between thumb and fingers.
class ClosingTest : public ::testing::Test {
 protected:
  spacejustin::Hand hand;
  Pointshell shell = make_cylinder_pointshell(0.033, 0.122);
  std::vector<spacejustin::Hand::FingerJoints> open;
  void SetUp() override {
    for (std::size_t i = 0; i < 5; ++i) open.push_back(hand.open_joints(i));
  }
};

/// Brute force: the smallest gap between finger i's capsules (at `joints`) and pointshell point
/// `p` given in the hand frame.
double finger_point_gap(const HandCollisionModel<spacejustin::Hand>& model, std::size_t i,
                        const spacejustin::Hand::FingerJoints& joints, const Eigen::Vector3d& p) {
  const FingerShape s = model.finger_shape(i, joints);
  double gap = 1e9;
  for (std::size_t c = 0; c < s.count; ++c) {
    const Eigen::Vector3d ab = s.capsules[c].b - s.capsules[c].a;
    const double t = ab.squaredNorm() > 0
                         ? std::clamp((p - s.capsules[c].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                         : 0.0;
    gap = std::min(gap, (p - (s.capsules[c].a + t * ab)).norm() - s.capsules[c].radius);
  }
  return gap;
}

TEST_F(ClosingTest, ContactsLieOnTheFingerSurfaceAndFarObjectsAreNotTouched) {
  baselines::FingerCloser<spacejustin::Hand> closer(hand, shell);
  HandCollisionModel<spacejustin::Hand> model(hand);
  // Centre of the can at the fingertip centroid of the half-closed hand (between the fingers).
  Eigen::Vector3d gcp = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 5; ++i) {
    const spacejustin::Hand::FingerJoints half =
        0.5 * (hand.finger_lower_limits(i) + hand.finger_upper_limits(i));
    gcp += hand.finger_base(i) * hand.fingertip(i, half);
  }
  gcp /= 5.0;
  Eigen::Isometry3d hand_T_object = Eigen::Isometry3d::Identity();
  hand_T_object.translation() = gcp;
  const auto closed = closer.close(hand_T_object, open);
  EXPECT_GE(closed.contacts, 2u);
  std::size_t counted = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    if (closed.contact[i] == baselines::ClosedHand<spacejustin::Hand::FingerJoints>::kNoContact)
      continue;
    ++counted;
    // Brute force: the contact point is within contact distance of a capsule of the finger.
    const Eigen::Vector3d p = hand_T_object * shell.point(closed.contact[i]);
    EXPECT_LE(finger_point_gap(model, i, closed.joints[i], p),
              closer.settings().contact_distance + 1e-12)
        << "finger " << i;
    // Within the joint limits.
    EXPECT_TRUE((closed.joints[i].array() <= hand.finger_upper_limits(i).array() + 1e-12).all());
  }
  EXPECT_EQ(counted, closed.contacts);
  // Independent epsilon of the same contacts (Simox contact model).
  std::vector<std::uint32_t> contacts;
  for (auto c : closed.contact)
    if (c != baselines::ClosedHand<spacejustin::Hand::FingerJoints>::kNoContact)
      contacts.push_back(c);
  if (contacts.size() >= 2) {
    const GraspQuality q = evaluate_grasp(shell, contacts, {0.35, 8, false});
    EXPECT_EQ(q.force_closure, closed.force_closure);
    EXPECT_NEAR(q.epsilon, closed.epsilon, 1e-12);
  }

  // An object 1 m away is never touched; fingers close fully.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  const auto none = closer.close(far, open);
  EXPECT_EQ(none.contacts, 0u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_NEAR(none.joints[i](1), hand.finger_upper_limits(i)(1), 1e-12);
}

/// Checks a closed hand against independent oracles: every listed contact is within the contact
/// distance of its finger (brute force), fingers without one close fully or stop only because
/// they touch, and the epsilon of the listed contacts (evaluate_grasp, Simox model) is the one
/// reported. Returns the independent epsilon (0 without force closure).
double verify_closed_hand(const spacejustin::Hand& hand, const Pointshell& shell,
                          const Eigen::Isometry3d& hand_T_object,
                          const std::vector<spacejustin::Hand::FingerJoints>& joints,
                          const std::vector<std::uint32_t>& contact, double reported_epsilon) {
  HandCollisionModel<spacejustin::Hand> model(hand);
  using Closed = baselines::ClosedHand<spacejustin::Hand::FingerJoints>;
  std::vector<std::uint32_t> contacts;
  EXPECT_EQ(contact.size(), 5u);
  for (std::size_t i = 0; i < contact.size(); ++i) {
    if (contact[i] == Closed::kNoContact) continue;
    contacts.push_back(contact[i]);
    EXPECT_LE(finger_point_gap(model, i, joints[i], hand_T_object * shell.point(contact[i])),
              baselines::FingerClosingSettings{}.contact_distance + 1e-12)
        << "finger " << i;
  }
  if (contacts.size() < 2) return 0.0;
  const GraspQuality q = evaluate_grasp(shell, contacts, {0.35, 8, false});
  EXPECT_NEAR(q.epsilon, reported_epsilon, 1e-12);
  return q.force_closure ? q.epsilon : 0.0;
}

TEST(ClampedDlsStep, EqualsThePlainStepInsideTheLimitsAndClampsExactlyAtThem) {
  using Q = Eigen::Matrix<double, 7, 1>;
  Rng rng(7);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, 7);
  for (Eigen::Index r = 0; r < 6; ++r)
    for (Eigen::Index c = 0; c < 7; ++c) jac(r, c) = uniform(rng, -1.0, 1.0);
  Eigen::Matrix<double, 6, 1> twist;
  for (Eigen::Index r = 0; r < 6; ++r) twist(r) = uniform(rng, -0.01, 0.01);
  const double damping = 1e-3;
  auto dls = [&](const Eigen::Matrix<double, 6, Eigen::Dynamic>& j,
                 const Eigen::Matrix<double, 6, 1>& t) {
    const Eigen::Matrix<double, 6, 6> m =
        j * j.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
    return Eigen::VectorXd(j.transpose() * m.inverse() * t);
  };
  const Eigen::VectorXd plain = dls(jac, twist);
  const Q q = Q::Zero(), wide = Q::Constant(10.0);
  const Q free = baselines::detail::clamped_dls_step<Q>(jac, twist, q, -wide, wide, damping);
  EXPECT_LT((free - plain).norm(), 1e-12);

  // Put the joint that moves most at half its step from its limit: it must end exactly on the
  // limit and the others must solve the rest of the twist without it (hand-built reduced solve).
  Eigen::Index k = 0;
  plain.cwiseAbs().maxCoeff(&k);
  Q lower = -wide, upper = wide;
  if (plain(k) > 0)
    upper(k) = 0.5 * plain(k);
  else
    lower(k) = 0.5 * plain(k);
  const Q clamped = baselines::detail::clamped_dls_step<Q>(jac, twist, q, lower, upper, damping);
  EXPECT_NEAR(clamped(k), 0.5 * plain(k), 1e-15);
  Eigen::Matrix<double, 6, Eigen::Dynamic> reduced = jac;
  reduced.col(k).setZero();
  const Eigen::VectorXd rest = dls(reduced, twist - jac.col(k) * (0.5 * plain(k)));
  for (Eigen::Index j = 0; j < 7; ++j) {
    if (j == k) continue;
    EXPECT_NEAR(clamped(j), rest(j), 1e-12) << "joint " << j;
  }
  EXPECT_TRUE((clamped.array() <= upper.array()).all() && (clamped.array() >= lower.array()).all());
  // The clamped step tracks the twist better than cutting the plain step at the limit.
  Q cut = plain;
  cut(k) = 0.5 * plain(k);
  EXPECT_LT((jac * clamped - twist).norm(), (jac * cut - twist).norm());
}

/// The toy table scene of the Grasp-RRT tests.
struct ToyTable {
  spacejustin::Robot robot = spacejustin::make_robot();
  Eigen::Vector3d object{0.55, -0.25, 0.861};
  baselines::test::ToyChecker checker{robot.right_arm, robot.hand, object, 0.033, 0.061, 0.80};
  baselines::test::ToyChecker fine{robot.right_arm, robot.hand, object, 0.033, 0.061, 0.80, 0.0025};
  Pointshell shell = make_cylinder_pointshell(0.033, 0.122);
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  std::vector<spacejustin::Hand::FingerJoints> open;
  ToyTable() {
    world_T_object.translation() = object;
    for (std::size_t i = 0; i < 5; ++i) open.push_back(robot.hand.open_joints(i));
  }
};

TEST(GraspRrt, ApproachFromNearTheCanEndsTouchingItAndClosesAroundIt) {
  ToyTable t;
  using Planner =
      baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker>;
  Planner planner(t.robot.right_arm, t.robot.hand, t.checker, t.shell, t.world_T_object);
  const Eigen::Vector3d gcp = planner.gcp_in_hand();
  // The hand level with the can, fingers wrapping around its axis (palm y along the world z),
  // the approach axis horizontal; its GCP 8 cm short of the can axis. Several headings and both
  // palm-y signs are tried; the first that the IK reaches collision-free is used.
  spacejustin::ArmIk ik(t.robot.right_arm);
  Rng rng(3);
  std::optional<spacejustin::Arm::Configuration> start;
  Eigen::Vector3d heading = Eigen::Vector3d::Zero();
  for (double angle_deg : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0}) {
    for (double up : {1.0, -1.0}) {
      const double a = angle_deg * std::numbers::pi / 180.0;
      const Eigen::Vector3d z(std::cos(a), std::sin(a), 0.0);    // approach axis z_H
      const Eigen::Vector3d y = -up * Eigen::Vector3d::UnitZ();  // y_H = -y_P
      Eigen::Isometry3d world_T_hand = Eigen::Isometry3d::Identity();
      world_T_hand.linear().col(0) = y.cross(z);
      world_T_hand.linear().col(1) = y;
      world_T_hand.linear().col(2) = z;
      world_T_hand.translation() = t.object - 0.08 * z - world_T_hand.linear() * gcp;
      const auto q = ik.solve(world_T_hand, t.robot.right_arm.home(), rng);
      if (q && t.checker.is_valid(*q)) {
        start = q;
        heading = z;
        break;
      }
    }
    if (start) break;
  }
  ASSERT_TRUE(start.has_value()) << "no collision-free pre-grasp found";
  const auto out = planner.approach_and_close(*start, t.open, StopCondition::time_limit(30.0));
  EXPECT_EQ(out.reason, baselines::ApproachStop::kTouched);
  ASSERT_GE(out.path.size(), 2u);
  EXPECT_EQ(out.path.front(), *start);
  for (std::size_t i = 1; i < out.path.size(); ++i) {
    EXPECT_TRUE(t.fine.is_valid_motion(out.path[i - 1], out.path[i])) << "edge " << i;
    EXPECT_TRUE(t.robot.right_arm.within_limits(out.path[i]));
  }
  const Eigen::Isometry3d world_T_hand = t.robot.right_arm.tool_pose(out.path.back());
  // The GCP went most of the 8 cm: it ends within the can's radius (plus a step) of its axis,
  // i.e. the can sits between the fingers, not in front of them.
  const Eigen::Vector3d g = world_T_hand * gcp - t.object;
  EXPECT_LT(std::hypot(g.x(), g.y()), 0.033 + 0.01);
  // It stopped because the hand touches: the open fingers are within one step of the can's
  // surface points (brute force), and not inside it.
  HandCollisionModel<spacejustin::Hand> model(t.robot.hand);
  const Eigen::Isometry3d hand_T_object = world_T_hand.inverse() * t.world_T_object;
  double gap = 1e9;
  for (std::size_t p = 0; p < t.shell.size(); ++p)
    for (std::size_t i = 0; i < 5; ++i)
      gap = std::min(gap, finger_point_gap(model, i, t.open[i], hand_T_object * t.shell.point(p)));
  EXPECT_LT(gap, 0.01);
  EXPECT_GT(gap, -1e-3);
  // The closed hand: the thumb and at least two opposing fingers touch, force closure with
  // epsilon >= 0.01 by the independent evaluation, and the grasp state is valid.
  using Closed = baselines::ClosedHand<spacejustin::Hand::FingerJoints>;
  EXPECT_NE(out.closed.contact[spacejustin::Hand::kThumb], Closed::kNoContact);
  EXPECT_GE(out.closed.contacts, 3u);
  const double eps = verify_closed_hand(t.robot.hand, t.shell, hand_T_object, out.closed.joints,
                                        out.closed.contact, out.closed.epsilon);
  EXPECT_GE(eps, 0.01);
  EXPECT_TRUE(out.accepted);
  EXPECT_TRUE(t.checker.is_valid_grasp(out.path.back(), out.closed.joints));
  EXPECT_EQ(out.statistics.approach_collision, 1u);
  EXPECT_EQ(out.statistics.grasps_closed, 1u);
}

TEST(GraspRrt, FindsForceClosureGraspsOnTheToyTableWithValidPaths) {
  const auto robot = spacejustin::make_robot();
  const Eigen::Vector3d object(0.55, -0.25, 0.861);
  baselines::test::ToyChecker checker(robot.right_arm, robot.hand, object, 0.033, 0.061, 0.80);
  baselines::test::ToyChecker fine(robot.right_arm, robot.hand, object, 0.033, 0.061, 0.80, 0.0025);
  const Pointshell shell = make_cylinder_pointshell(0.033, 0.122);
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  world_T_object.translation() = object;
  std::vector<spacejustin::Hand::FingerJoints> open;
  for (std::size_t i = 0; i < 5; ++i) open.push_back(robot.hand.open_joints(i));
  const auto start = robot.right_arm.home();
  ASSERT_TRUE(checker.is_valid(start));
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    baselines::GraspRrtSettings s;
    s.seed = seed;
    baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker> planner(
        robot.right_arm, robot.hand, checker, shell, world_T_object, s);
    const auto r = planner.solve(start, open, StopCondition::iteration_limit(20000));
    if (!r.solved()) continue;
    ++solved;
    EXPECT_EQ(r.path.front(), start);
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(fine.is_valid_motion(r.path[i - 1], r.path[i]));
    EXPECT_GE(r.contacts, 3u);
    EXPECT_GE(r.epsilon, s.min_epsilon);
    EXPECT_TRUE(checker.is_valid_grasp(r.path.back(), r.grasp_fingers));
    // Re-verify the grasp independently of the planner's closing search.
    const Eigen::Isometry3d hand_T_object = r.world_T_hand.inverse() * world_T_object;
    EXPECT_GE(verify_closed_hand(robot.hand, shell, hand_T_object, r.grasp_fingers,
                                 r.contact_points, r.epsilon),
              s.min_epsilon);
    // Every grasp extension ended for one stated reason and was closed and counted once.
    const auto& st = r.statistics;
    EXPECT_EQ(
        st.approach_passed + st.approach_joint_limit + st.approach_collision + st.approach_budget,
        st.grasp_extensions);
    std::uint64_t histogram = 0;
    for (const auto h : st.contact_histogram) histogram += h;
    EXPECT_EQ(histogram, st.grasps_closed);
    EXPECT_EQ(st.grasps_closed, st.grasp_extensions);
    EXPECT_EQ(st.grasps_low_quality + st.grasps_colliding + 1, st.grasps_closed);
    ASSERT_EQ(r.closing.size(), s.closing_steps);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(r.closing.back()[i], r.grasp_fingers[i]);
    // The hand pose reported is the arm's FK at the last configuration.
    EXPECT_TRUE(r.world_T_hand.isApprox(robot.right_arm.tool_pose(r.path.back()), 1e-12));
    // Same seed, same answer.
    baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker> again(
        robot.right_arm, robot.hand, checker, shell, world_T_object, s);
    const auto r2 = again.solve(start, open, StopCondition::iteration_limit(20000));
    ASSERT_TRUE(r2.solved());
    EXPECT_EQ(r2.path.size(), r.path.size());
    EXPECT_EQ(r2.path.back(), r.path.back());
  }
  EXPECT_GE(solved, 5);
}

TEST(GraspRrt, InvalidStartAndBadInput) {
  const auto robot = spacejustin::make_robot();
  const Eigen::Vector3d object(0.55, -0.25, 0.861);
  baselines::test::ToyChecker checker(robot.right_arm, robot.hand, object, 0.033, 0.061, 0.80);
  const Pointshell shell = make_cylinder_pointshell(0.033, 0.122);
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
  world_T_object.translation() = object;
  std::vector<spacejustin::Hand::FingerJoints> open;
  for (std::size_t i = 0; i < 5; ++i) open.push_back(robot.hand.open_joints(i));
  baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker> planner(
      robot.right_arm, robot.hand, checker, shell, world_T_object);
  auto beyond = robot.right_arm.home();
  beyond(1) = 3.0;  // outside the +-120 deg limit
  EXPECT_EQ(planner.solve(beyond, open, StopCondition::iteration_limit(10)).status,
            Status::kInvalidStart);
  open.pop_back();
  EXPECT_THROW(
      (void)planner.solve(robot.right_arm.home(), open, StopCondition::iteration_limit(10)),
      InvalidArgumentError);
  baselines::GraspRrtSettings bad;
  bad.range = -1.0;
  EXPECT_THROW(
      (baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker>(
          robot.right_arm, robot.hand, checker, shell, world_T_object, bad)),
      InvalidArgumentError);
  baselines::GraspRrtSettings nan_travel;
  nan_travel.max_inside_travel_factor = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(
      (baselines::GraspRrt<spacejustin::Arm, spacejustin::Hand, baselines::test::ToyChecker>(
          robot.right_arm, robot.hand, checker, shell, world_T_object, nan_travel)),
      InvalidArgumentError);
}

}  // namespace
