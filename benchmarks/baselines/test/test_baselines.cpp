// Tests of the chapter-6 baselines on a toy checker (no FCL): the OMPL bridge, the finger-closing
// search and Grasp-RRT. Oracles: re-checking paths at a 4x finer resolution, brute-force distances
// from contacts to the finger capsules, and an independent epsilon evaluation of the final grasp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "finger_closing.hpp"
#include "grasp_rrt.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/grasp/quality.hpp"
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
    const FingerShape s = model.finger_shape(i, closed.joints[i]);
    double gap = 1e9;
    for (std::size_t c = 0; c < s.count; ++c) {
      const Eigen::Vector3d ab = s.capsules[c].b - s.capsules[c].a;
      const double t = ab.squaredNorm() > 0
                           ? std::clamp((p - s.capsules[c].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      gap = std::min(gap, (p - (s.capsules[c].a + t * ab)).norm() - s.capsules[c].radius);
    }
    EXPECT_LE(gap, closer.settings().contact_distance + 1e-12) << "finger " << i;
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
}

}  // namespace
