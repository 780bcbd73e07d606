// Kinematics micro benchmarks (SpaceJustin right arm): hand-frame FK, all link poses (the
// collision checker's per-state transforms), the hand Jacobian, the IK solve from a nearby seed
// (the planner's typical case: the seed is the tree node being extended or the last goal) and from
// a random seed (restarts included), and the fingertip FK of the hand (finger workspace maps).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <array>
#include <span>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/kinematics/numeric_ik.hpp"
#include "igmp/models/spacejustin/ik.hpp"
#include "igmp/models/spacejustin/robot.hpp"

namespace {

using igmp::spacejustin::Arm;

const igmp::spacejustin::Robot& kin_robot() {
  static const igmp::spacejustin::Robot robot = igmp::spacejustin::make_robot();
  return robot;
}

std::vector<Arm::Configuration> kin_configurations(std::size_t n, std::uint64_t seed) {
  const Arm& arm = kin_robot().right_arm;
  igmp::Rng rng(seed);
  std::vector<Arm::Configuration> qs(n);
  for (auto& q : qs) q = igmp::uniform_in_box(rng, arm.lower_limits(), arm.upper_limits());
  return qs;
}

void BM_Kinematics_ToolPose(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const auto qs = kin_configurations(1024, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arm.tool_pose(qs[i++ & 1023]));
  }
}
BENCHMARK(BM_Kinematics_ToolPose);

void BM_Kinematics_LinkPoses(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const auto qs = kin_configurations(1024, 2);
  std::array<Eigen::Isometry3d, Arm::kLinkCount> poses;
  std::size_t i = 0;
  for (auto _ : state) {
    arm.link_poses(qs[i++ & 1023], std::span<Eigen::Isometry3d>(poses));
    benchmark::DoNotOptimize(poses.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Kinematics_LinkPoses);

void BM_Kinematics_LinkPosesGeneralTree(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const auto qs = kin_configurations(1024, 2);
  std::vector<Eigen::Isometry3d> poses(arm.tree().link_count());
  std::size_t i = 0;
  for (auto _ : state) {
    arm.tree().link_poses(qs[i++ & 1023], std::span<Eigen::Isometry3d>(poses));
    benchmark::DoNotOptimize(poses.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Kinematics_LinkPosesGeneralTree);

void BM_Kinematics_PoseAndJacobian(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const auto qs = kin_configurations(1024, 3);
  Eigen::Isometry3d pose;
  Arm::FixedJacobian jac;
  std::size_t i = 0;
  for (auto _ : state) {
    arm.pose_and_jacobian(qs[i++ & 1023], pose, jac);
    benchmark::DoNotOptimize(jac.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Kinematics_PoseAndJacobian);

// Targets: FK of random configurations; seeds: the same configuration moved by up to +-0.2 rad
// per joint (kept in the limits).
void BM_Kinematics_IkNearbySeed(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const igmp::spacejustin::ArmIk ik(arm);
  const auto qs = kin_configurations(256, 4);
  igmp::Rng rng(5);
  std::vector<Eigen::Isometry3d> targets;
  std::vector<Arm::Configuration> seeds;
  for (const auto& q : qs) {
    targets.push_back(arm.tool_pose(q));
    Arm::Configuration seed = q;
    for (int j = 0; j < 7; ++j) seed(j) += igmp::uniform(rng, -0.2, 0.2);
    seeds.push_back(seed.cwiseMax(arm.lower_limits()).cwiseMin(arm.upper_limits()));
  }
  std::size_t i = 0, solved = 0, calls = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 255;
    const auto solution = ik.solve(targets[k], seeds[k], rng);
    solved += solution.has_value();
    ++calls;
    benchmark::DoNotOptimize(solution);
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(calls);
}
BENCHMARK(BM_Kinematics_IkNearbySeed);

void BM_Kinematics_IkRandomSeed(benchmark::State& state) {
  const Arm& arm = kin_robot().right_arm;
  const igmp::spacejustin::ArmIk ik(arm);
  const auto qs = kin_configurations(256, 6);
  const auto seeds = kin_configurations(256, 7);
  std::vector<Eigen::Isometry3d> targets;
  for (const auto& q : qs) targets.push_back(arm.tool_pose(q));
  igmp::Rng rng(8);
  std::size_t i = 0, solved = 0, calls = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 255;
    const auto solution = ik.solve(targets[k], seeds[k], rng);
    solved += solution.has_value();
    ++calls;
    benchmark::DoNotOptimize(solution);
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(calls);
}
BENCHMARK(BM_Kinematics_IkRandomSeed);

void BM_Kinematics_HandFingertip(benchmark::State& state) {
  const auto& hand = kin_robot().hand;
  igmp::Rng rng(9);
  std::vector<Eigen::Vector3d> joints(1024);
  for (auto& j : joints)
    j = igmp::uniform_in_box(rng, hand.finger_lower_limits(1), hand.finger_upper_limits(1));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& j = joints[i++ & 1023];
    benchmark::DoNotOptimize(hand.fingertip(1, j));
    benchmark::DoNotOptimize(hand.force_direction(1, j));
  }
}
BENCHMARK(BM_Kinematics_HandFingertip);

}  // namespace
