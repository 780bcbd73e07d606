// Each concept of core/concepts.hpp is checked against a minimal archetype: the smallest type that
// should model it, and near-misses that must not.
#include <gtest/gtest.h>

#include "igmp/core/concepts.hpp"

namespace {

using Q2 = Eigen::Vector2d;

struct MinimalArm {
  using Configuration = Q2;
  std::size_t dof() const { return 2; }
  Q2 lower_limits() const { return Q2::Constant(-1); }
  Q2 upper_limits() const { return Q2::Constant(1); }
  Eigen::Isometry3d tool_pose(const Q2&) const { return Eigen::Isometry3d::Identity(); }
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Q2&) const {
    return Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 2);
  }
  std::size_t link_count() const { return 1; }
  void link_poses(const Q2&, std::vector<Eigen::Isometry3d>& out) const {
    out.assign(1, Eigen::Isometry3d::Identity());
  }
};

struct ArmWithoutJacobian {
  using Configuration = Q2;
  std::size_t dof() const { return 2; }
  Q2 lower_limits() const { return Q2::Constant(-1); }
  Q2 upper_limits() const { return Q2::Constant(1); }
  Eigen::Isometry3d tool_pose(const Q2&) const { return Eigen::Isometry3d::Identity(); }
  std::size_t link_count() const { return 1; }
  void link_poses(const Q2&, std::vector<Eigen::Isometry3d>&) const {}
};

struct MinimalIk {
  std::optional<Q2> solve(const Eigen::Isometry3d&, const Q2& seed, igmp::Rng&) const {
    return seed;
  }
};
struct IkReturningBool {
  bool solve(const Eigen::Isometry3d&, const Q2&, igmp::Rng&) const { return true; }
};

struct MinimalHand {
  using FingerJoints = Eigen::Vector3d;
  std::size_t finger_count() const { return 1; }
  Eigen::Isometry3d finger_base(std::size_t) const { return Eigen::Isometry3d::Identity(); }
  Eigen::Vector3d fingertip(std::size_t, const FingerJoints& j) const { return j; }
  Eigen::Vector3d force_direction(std::size_t, const FingerJoints&) const {
    return Eigen::Vector3d::UnitZ();
  }
  FingerJoints finger_lower_limits(std::size_t) const { return FingerJoints::Zero(); }
  FingerJoints finger_upper_limits(std::size_t) const { return FingerJoints::Ones(); }
  Eigen::Vector3d approach_axis() const { return Eigen::Vector3d::UnitZ(); }
};

struct MinimalChecker {
  bool is_valid(const Q2& q) const { return q.norm() < 1.0; }
};
struct MinimalMotionValidator {
  bool is_valid_motion(const Q2&, const Q2&) { return true; }
};
struct MinimalSampler {
  std::optional<Eigen::Vector3d> sample(igmp::Rng&) { return Eigen::Vector3d::Zero(); }
  void feedback(bool) {}
};
struct SamplerWithoutFeedback {
  std::optional<Eigen::Vector3d> sample(igmp::Rng&) { return std::nullopt; }
};
struct MinimalNeighbors {
  void add(const Q2&, std::size_t) {}
  std::size_t nearest(const Q2&) const { return 0; }
  std::size_t size() const { return 0; }
  void clear() {}
};

static_assert(igmp::Kinematics<MinimalArm>);
static_assert(!igmp::Kinematics<ArmWithoutJacobian>);
static_assert(igmp::InverseKinematics<MinimalIk, MinimalArm>);
static_assert(!igmp::InverseKinematics<IkReturningBool, MinimalArm>);
static_assert(igmp::Hand<MinimalHand>);
static_assert(!igmp::Hand<MinimalArm>);
static_assert(igmp::StateValidityChecker<MinimalChecker, Q2>);
static_assert(!igmp::StateValidityChecker<MinimalMotionValidator, Q2>);
static_assert(igmp::MotionValidator<MinimalMotionValidator, Q2>);
static_assert(igmp::HandPositionSampler<MinimalSampler>);
static_assert(!igmp::HandPositionSampler<SamplerWithoutFeedback>);
static_assert(igmp::NearestNeighbors<MinimalNeighbors, Q2>);
static_assert(!igmp::EigenVector<Eigen::Vector3f>);

TEST(Concepts, ArchetypesAreUsableThroughTheConcepts) {
  // The static_asserts above are the test; this exercises the archetypes through constrained code.
  auto tool_x = [](const igmp::Kinematics auto& k) { return k.tool_pose(k.lower_limits()); };
  EXPECT_TRUE(tool_x(MinimalArm{}).isApprox(Eigen::Isometry3d::Identity()));
  igmp::Rng rng(1);
  MinimalSampler sampler;
  EXPECT_TRUE(sampler.sample(rng).has_value());
}

}  // namespace
