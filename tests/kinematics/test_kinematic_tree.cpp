// KinematicTree and SerialChain: forward kinematics against hand computations, branching,
// prismatic and coupled joints, Jacobians against finite differences, input validation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "igmp/core/error.hpp"
#include "igmp/core/random.hpp"
#include "igmp/kinematics/kinematic_tree.hpp"
#include "igmp/kinematics/serial_chain.hpp"

namespace {

using igmp::InvalidArgumentError;
using igmp::Joint;
using igmp::JointMimic;
using igmp::JointType;
using igmp::KinematicTree;

Eigen::Isometry3d translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

Joint revolute(std::string name, std::size_t parent, const Eigen::Isometry3d& origin,
               const Eigen::Vector3d& axis, double lower = -3.0, double upper = 3.0) {
  Joint j;
  j.name = std::move(name);
  j.type = JointType::kRevolute;
  j.parent_link = parent;
  j.parent_T_joint = origin;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  return j;
}

// A planar arm in the x-y plane: two revolute joints about z (link lengths 0.5 and 0.3), a
// prismatic joint along the second link, and a branch: a coupled joint (ratio -2, offset 0.1) on
// link 1 carrying a 0.2 m stub. Variables: q0, q1, q2 (prismatic).
KinematicTree planar_tree() {
  KinematicTree tree("base");
  const std::size_t j0 = tree.add_joint(
      revolute("j0", 0, Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ()), "link1");
  tree.add_joint(revolute("j1", 1, translation(0.5, 0, 0), Eigen::Vector3d::UnitZ()), "link2");
  Joint slide;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.parent_link = 2;
  slide.axis = Eigen::Vector3d(2, 0, 0);  // normalised by add_joint
  slide.lower = 0.0;
  slide.upper = 0.3;
  tree.add_joint(slide, "link3");
  Joint coupled = revolute("coupled", 1, translation(0.25, 0, 0), Eigen::Vector3d::UnitZ());
  coupled.mimic = JointMimic{j0, -2.0, 0.1};
  tree.add_joint(coupled, "stub");
  Joint tip;
  tip.name = "stub_tip";
  tip.parent_link = 4;
  tip.parent_T_joint = translation(0.2, 0, 0);
  tree.add_joint(tip, "stub_tip");
  return tree;
}

TEST(KinematicTree, CountsNamesAndVariables) {
  const KinematicTree tree = planar_tree();
  EXPECT_EQ(tree.link_count(), 6u);
  EXPECT_EQ(tree.joint_count(), 5u);
  EXPECT_EQ(tree.dof(), 3u);
  EXPECT_EQ(tree.link_name(0), "base");
  EXPECT_EQ(tree.find_link("stub").value(), 4u);
  EXPECT_FALSE(tree.find_link("nothing"));
  EXPECT_EQ(tree.variable_of(2).value(), 2u);
  EXPECT_FALSE(tree.variable_of(3));  // coupled
  EXPECT_FALSE(tree.variable_of(4));  // fixed
  EXPECT_EQ(tree.parent_link(4).value(), 1u);
  EXPECT_FALSE(tree.parent_link(0));
  EXPECT_EQ(tree.joint(2).axis, Eigen::Vector3d::UnitX());
  EXPECT_DOUBLE_EQ(tree.upper_limits()(2), 0.3);
}

TEST(KinematicTree, ForwardKinematicsEqualsHandComputation) {
  const KinematicTree tree = planar_tree();
  const Eigen::Vector3d q(0.4, -0.7, 0.12);
  std::vector<Eigen::Isometry3d> poses;
  tree.link_poses(q, poses);
  const double a = q(0), b = q(0) + q(1);
  const Eigen::Vector3d elbow(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
  EXPECT_LT((poses[2].translation() - elbow).norm(), 1e-14);
  const Eigen::Vector3d slider = elbow + q(2) * Eigen::Vector3d(std::cos(b), std::sin(b), 0);
  EXPECT_LT((poses[3].translation() - slider).norm(), 1e-14);
  EXPECT_NEAR(Eigen::AngleAxisd(poses[3].linear()).angle(), std::abs(b), 1e-14);
  // Coupled stub: angle a + (-2 a + 0.1) about z at 0.25 m along link 1.
  const double c = a + (-2.0 * a + 0.1);
  EXPECT_DOUBLE_EQ(tree.joint_value(3, q), -2.0 * a + 0.1);
  const Eigen::Vector3d stub_tip = 0.25 * Eigen::Vector3d(std::cos(a), std::sin(a), 0) +
                                   0.2 * Eigen::Vector3d(std::cos(c), std::sin(c), 0);
  EXPECT_LT((poses[5].translation() - stub_tip).norm(), 1e-14);
  for (std::size_t link = 0; link < tree.link_count(); ++link)
    EXPECT_TRUE(tree.link_pose(q, link).isApprox(poses[link], 1e-14)) << link;
}

TEST(KinematicTree, JacobianWithPrismaticAndCoupledJointsEqualsFiniteDifferences) {
  const KinematicTree tree = planar_tree();
  igmp::Rng rng(3);
  constexpr double h = 1e-6;
  const Eigen::Vector3d offset(0.01, -0.02, 0.03);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = igmp::uniform_in_box(rng, tree.lower_limits(), tree.upper_limits());
    for (std::size_t link : {3u, 5u}) {
      const igmp::Matrix6X jac = tree.jacobian(q, link, offset);
      for (int i = 0; i < 3; ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus(i) += h;
        minus(i) -= h;
        const Eigen::Isometry3d tp = tree.link_pose(plus, link), tm = tree.link_pose(minus, link);
        const Eigen::Vector3d linear = (tp * offset - tm * offset) / (2 * h);
        const Eigen::AngleAxisd turn(tp.linear() * tm.linear().transpose());
        const Eigen::Vector3d angular = turn.angle() * turn.axis() / (2 * h);
        EXPECT_LT((jac.block<3, 1>(0, i) - linear).norm(), 1e-6) << link << " " << i;
        EXPECT_LT((jac.block<3, 1>(3, i) - angular).norm(), 1e-6) << link << " " << i;
      }
    }
    // The stub does not move with the joints of the other branch.
    EXPECT_EQ(tree.jacobian(q, 5).col(1).norm(), 0.0);
    EXPECT_EQ(tree.jacobian(q, 5).col(2).norm(), 0.0);
  }
}

// A 4-DoF spatial chain with general (non-z) axes, a prismatic joint and fixed joints, for the
// fixed-size SerialChain against the general tree.
KinematicTree spatial_chain() {
  KinematicTree tree("base");
  Eigen::Isometry3d origin = translation(0.1, 0.2, 0.3);
  origin.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  Joint fixed;
  fixed.name = "mount";
  fixed.parent_T_joint = origin;
  tree.add_joint(fixed, "mount");
  tree.add_joint(revolute("a", 1, translation(0, 0, 0.2), Eigen::Vector3d(0, 1, 1)), "l1");
  // A DH-style twist Rx(0.7) before joint b (SerialChain's cheaper x-rotation step).
  Eigen::Isometry3d twisted = translation(0.3, 0, 0);
  twisted.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  tree.add_joint(revolute("b", 2, twisted, Eigen::Vector3d::UnitZ()), "l2");
  Joint slide;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.parent_link = 3;
  slide.parent_T_joint = translation(0.0, 0.1, 0.0);
  slide.axis = Eigen::Vector3d(1, -1, 0);
  slide.lower = -0.1;
  slide.upper = 0.2;
  tree.add_joint(slide, "l3");
  tree.add_joint(revolute("c", 4, translation(0.05, 0.05, 0.1), Eigen::Vector3d(1, 0, 0)), "l4");
  Joint tool = fixed;
  tool.name = "tool";
  tool.parent_link = 5;
  tool.parent_T_joint = translation(0, 0, 0.12);
  tree.add_joint(tool, "tool");
  return tree;
}

TEST(SerialChain, EqualsTreeForwardKinematicsAndJacobian) {
  const KinematicTree tree = spatial_chain();
  const igmp::SerialChain<4> chain(tree, tree.find_link("tool").value());
  ASSERT_EQ(chain.link_count(), 6u);
  igmp::Rng rng(5);
  std::vector<Eigen::Isometry3d> tree_poses;
  std::vector<Eigen::Isometry3d> chain_poses(chain.link_count());
  const Eigen::Vector3d offset(0.0, 0.01, 0.02);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector4d q = igmp::uniform_in_box(rng, Eigen::Vector4d(tree.lower_limits()),
                                                   Eigen::Vector4d(tree.upper_limits()));
    tree.link_poses(q, tree_poses);
    chain.link_poses(q, chain_poses);
    for (std::size_t i = 0; i < chain.link_count(); ++i)
      EXPECT_TRUE(chain_poses[i].isApprox(tree_poses[chain.tree_link(i)], 1e-12));
    EXPECT_TRUE(chain.tip_pose(q).isApprox(tree_poses.back(), 1e-12));
    Eigen::Isometry3d pose;
    igmp::SerialChain<4>::Jacobian jac;
    chain.pose_and_jacobian(q, pose, jac, offset);
    EXPECT_LT((jac - tree.jacobian(q, 6, offset)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(SerialChain, RejectsPathsThatAreNotTheChain) {
  const KinematicTree tree = planar_tree();
  // The stub path holds a coupled joint; link 3's path has 3 variables, not 2.
  EXPECT_THROW(igmp::SerialChain<3>(tree, 5), InvalidArgumentError);
  EXPECT_THROW(igmp::SerialChain<2>(tree, 3), InvalidArgumentError);
  EXPECT_THROW(igmp::SerialChain<3>(tree, 0), InvalidArgumentError);
}

TEST(KinematicTree, RejectsBadJoints) {
  KinematicTree tree;
  auto expect_rejected = [&](const Joint& joint, const std::string& argument_part) {
    try {
      tree.add_joint(joint, "child_" + std::to_string(tree.link_count()));
      ADD_FAILURE() << "accepted " << argument_part;
    } catch (const InvalidArgumentError& e) {
      EXPECT_NE(e.argument().find(argument_part), std::string::npos) << e.what();
    }
  };
  const Joint good = revolute("good", 0, translation(0, 0, 1), Eigen::Vector3d::UnitZ());
  Joint bad = good;
  bad.lower = 1.0;
  bad.upper = -1.0;
  expect_rejected(bad, "limits");  // lower > upper
  bad = good;
  bad.upper = std::nan("");
  expect_rejected(bad, "limits");
  bad = good;
  bad.axis = Eigen::Vector3d::Zero();
  expect_rejected(bad, "axis");
  bad = good;
  bad.axis = Eigen::Vector3d(0, std::nan(""), 1);
  expect_rejected(bad, "axis");
  bad = good;
  bad.parent_T_joint.translation().x() = std::nan("");
  expect_rejected(bad, "parent_T_joint");
  bad = good;
  bad.parent_T_joint.linear() *= 2.0;
  expect_rejected(bad, "parent_T_joint");
  bad = good;
  bad.parent_link = 7;
  expect_rejected(bad, "parent_link");
  bad = good;
  bad.upper = std::numeric_limits<double>::infinity();
  expect_rejected(bad, "upper");
  bad = good;
  bad.mimic = JointMimic{0, 1.0, 0.0};  // no joint 0 yet
  expect_rejected(bad, "mimic");
  EXPECT_EQ(tree.link_count(), 1u);  // nothing was added

  tree.add_joint(good, "a");
  Joint fixed;
  fixed.name = "fixed";
  tree.add_joint(fixed, "b");
  bad = good;
  bad.mimic = JointMimic{1, 1.0, 0.0};  // master is the fixed joint
  expect_rejected(bad, "mimic");
  EXPECT_THROW(tree.add_joint(good, "a"), InvalidArgumentError);  // duplicate link name
}

TEST(KinematicTree, RejectsBadConfigurationsAndBuffers) {
  const KinematicTree tree = planar_tree();
  std::vector<Eigen::Isometry3d> poses;
  EXPECT_THROW(tree.link_poses(Eigen::Vector2d(0, 0), poses), InvalidArgumentError);
  EXPECT_THROW(tree.link_poses(Eigen::Vector3d(0, std::nan(""), 0), poses), InvalidArgumentError);
  std::vector<Eigen::Isometry3d> small(2);
  EXPECT_THROW(tree.link_poses(Eigen::Vector3d(0, 0, 0), std::span<Eigen::Isometry3d>(small)),
               InvalidArgumentError);
  EXPECT_THROW((void)tree.jacobian(Eigen::Vector3d(0, 0, 0), 99), InvalidArgumentError);
  EXPECT_FALSE(tree.within_limits(Eigen::Vector3d(0, 0, 0.5)));  // slide upper 0.3
  EXPECT_TRUE(tree.within_limits(Eigen::Vector3d(0, 0, 0.2)));
}

}  // namespace
