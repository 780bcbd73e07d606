// Numeric IK: round trips on the SpaceJustin arm (fixed-size fast path) and through the general
// tree model (dynamic path), determinism, unreachable targets and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <optional>

#include "igmp/core/concepts.hpp"
#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/kinematics/numeric_ik.hpp"
#include "igmp/models/spacejustin/ik.hpp"
#include "igmp/models/spacejustin/robot.hpp"

namespace {

using igmp::spacejustin::Arm;
using igmp::spacejustin::ArmIk;

static_assert(igmp::InverseKinematics<ArmIk, Arm>);

// Errors measured independently of the solver: position distance and the rotation angle of
// R_target^T R.
struct PoseError {
  double position;
  double angle;
};
PoseError measure(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose) {
  const Eigen::AngleAxisd rotation(target.linear().transpose() * pose.linear());
  return {(target.translation() - pose.translation()).norm(), std::abs(rotation.angle())};
}

TEST(ArmIk, RoundTripsFromRandomSeeds) {
  const auto robot = igmp::spacejustin::make_robot();
  const Arm& arm = robot.right_arm;
  const ArmIk ik(arm);
  igmp::Rng rng(2024);
  int solved = 0;
  constexpr int kCases = 1000;
  for (int k = 0; k < kCases; ++k) {
    const Arm::Configuration q = igmp::uniform_in_box(rng, arm.lower_limits(), arm.upper_limits());
    const Arm::Configuration seed =
        igmp::uniform_in_box(rng, arm.lower_limits(), arm.upper_limits());
    const Eigen::Isometry3d target = arm.tool_pose(q);
    const std::optional<Arm::Configuration> solution = ik.solve(target, seed, rng);
    if (!solution) continue;
    ++solved;
    EXPECT_TRUE(arm.within_limits(*solution));
    const PoseError error = measure(target, arm.tool_pose(*solution));
    EXPECT_LE(error.position, 1e-4);
    EXPECT_LE(error.angle, 1e-3);
  }
  EXPECT_GE(solved, 990) << solved << " of " << kCases;
}

TEST(ArmIk, NearbySeedConvergesWithoutRestartsAndHonoursTighterTolerances) {
  const Arm arm;
  ArmIk::Settings settings;
  settings.max_restarts = 0;
  settings.position_tolerance = 1e-8;
  settings.orientation_tolerance = 1e-8;
  const ArmIk ik(arm, settings);
  igmp::Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    // Keep away from the limits so a perturbed seed stays inside them.
    const Arm::Configuration mid = 0.5 * (arm.lower_limits() + arm.upper_limits());
    const Arm::Configuration half = 0.4 * (arm.upper_limits() - arm.lower_limits());
    const Arm::Configuration q =
        igmp::uniform_in_box(rng, Arm::Configuration(mid - half), Arm::Configuration(mid + half));
    Arm::Configuration seed = q;
    for (int i = 0; i < 7; ++i) seed(i) += igmp::uniform(rng, -0.1, 0.1);
    const auto solution = ik.solve(arm.tool_pose(q), seed, rng);
    ASSERT_TRUE(solution) << k;
    const PoseError error = measure(arm.tool_pose(q), arm.tool_pose(*solution));
    EXPECT_LE(error.position, 1e-8);
    EXPECT_LE(error.angle, 1e-8);
  }
}

TEST(ArmIk, SameRngStateSameAnswer) {
  const Arm arm;
  const ArmIk ik(arm);
  igmp::Rng setup(9);
  for (int k = 0; k < 20; ++k) {
    const Arm::Configuration q =
        igmp::uniform_in_box(setup, arm.lower_limits(), arm.upper_limits());
    const Arm::Configuration seed =
        igmp::uniform_in_box(setup, arm.lower_limits(), arm.upper_limits());
    igmp::Rng a(100 + k), b(100 + k);
    const auto first = ik.solve(arm.tool_pose(q), seed, a);
    const auto second = ik.solve(arm.tool_pose(q), seed, b);
    ASSERT_EQ(first.has_value(), second.has_value());
    if (first) {
      EXPECT_EQ(*first, *second);
    }
  }
}

TEST(ArmIk, UnreachableTargetGivesNullopt) {
  const Arm arm;
  const ArmIk ik(arm);
  igmp::Rng rng(3);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 1.0);  // 3 m away, the arm reaches ~1 m
  EXPECT_FALSE(ik.solve(far, arm.home(), rng));
}

TEST(ArmIk, TimeBudgetStopsEarly) {
  const Arm arm;
  ArmIk::Settings settings;
  settings.max_restarts = 1000000;  // only the budget can end this
  settings.time_budget = 0.02;
  const ArmIk ik(arm, settings);
  igmp::Rng rng(4);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 1.0);
  EXPECT_FALSE(ik.solve(far, arm.home(), rng));  // returns (the test would hang otherwise)
}

TEST(ArmIk, RejectsBadInput) {
  const Arm arm;
  const ArmIk ik(arm);
  igmp::Rng rng(1);
  Arm::Configuration seed = arm.home();
  Eigen::Isometry3d target = arm.tool_pose(seed);
  seed(2) = std::nan("");
  EXPECT_THROW((void)ik.solve(target, seed, rng), igmp::InvalidArgumentError);
  Eigen::Isometry3d sheared = target;
  sheared.linear()(0, 1) += 0.1;
  EXPECT_THROW((void)ik.solve(sheared, arm.home(), rng), igmp::InvalidArgumentError);
  ArmIk::Settings bad;
  bad.position_tolerance = -1.0;
  EXPECT_THROW(ArmIk(arm, bad), igmp::InvalidArgumentError);
  bad = {};
  bad.max_iterations = 0;
  EXPECT_THROW(ArmIk(arm, bad), igmp::InvalidArgumentError);
}

// The generic (dynamic-size) path of NumericIk: a Kinematics model over the general tree.
struct TreeArm {
  using Configuration = Eigen::VectorXd;
  const igmp::KinematicTree* tree;
  std::size_t tip;
  std::size_t dof() const { return tree->dof(); }
  const Eigen::VectorXd& lower_limits() const { return tree->lower_limits(); }
  const Eigen::VectorXd& upper_limits() const { return tree->upper_limits(); }
  Eigen::Isometry3d tool_pose(const Configuration& q) const { return tree->link_pose(q, tip); }
  igmp::Matrix6X jacobian(const Configuration& q) const { return tree->jacobian(q, tip); }
  std::size_t link_count() const { return tree->link_count(); }
  void link_poses(const Configuration& q, std::vector<Eigen::Isometry3d>& out) const {
    tree->link_poses(q, out);
  }
};
static_assert(igmp::Kinematics<TreeArm>);

TEST(NumericIk, WorksThroughTheGenericDynamicPath) {
  const Arm arm;
  const TreeArm model{&arm.tree(), arm.tree().find_link("hand").value()};
  const igmp::NumericIk<TreeArm> ik(model);
  igmp::Rng rng(6);
  int solved = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = igmp::uniform_in_box(rng, model.lower_limits(), model.upper_limits());
    const Eigen::VectorXd seed =
        igmp::uniform_in_box(rng, model.lower_limits(), model.upper_limits());
    const auto solution = ik.solve(model.tool_pose(q), seed, rng);
    if (!solution) continue;
    ++solved;
    EXPECT_TRUE(arm.tree().within_limits(*solution));
    const PoseError error = measure(model.tool_pose(q), model.tool_pose(*solution));
    EXPECT_LE(error.position, 1e-4);
    EXPECT_LE(error.angle, 1e-3);
  }
  EXPECT_GE(solved, 48);
  EXPECT_THROW(
      (void)ik.solve(model.tool_pose(Eigen::VectorXd::Zero(7)), Eigen::VectorXd::Zero(6), rng),
      igmp::InvalidArgumentError);
}

}  // namespace
