// Micro benchmarks of the reachability layer (thesis section 3.2, Alg. 3): the finger-workspace
// query (reachable points of a pointshell for one hand pose) and the whole validGoal evaluation
// for the soda can and the shampoo bottle with the SpaceJustin hand.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <numbers>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/geometry/superellipsoid.hpp"
#include "igmp/grasp/finger_workspace.hpp"
#include "igmp/grasp/grasp_evaluator.hpp"
#include "igmp/grasp/reachable_points.hpp"
#include "igmp/models/spacejustin/hand.hpp"

namespace {

using Hand = igmp::spacejustin::Hand;

const Hand& hand() {
  static const Hand h;
  return h;
}

const igmp::FingerWorkspaces<Hand>& workspaces() {
  static const igmp::FingerWorkspaces<Hand> ws(hand());
  return ws;
}

const igmp::Pointshell& can() {
  static const igmp::Pointshell shell = igmp::make_cylinder_pointshell(0.033, 0.122);
  return shell;
}

const igmp::Pointshell& bottle() {
  static const igmp::Pointshell shell = igmp::make_superellipsoid_pointshell(
      igmp::Superellipsoid(Eigen::Vector3d(0.024, 0.033, 0.0915), 0.25, 0.25));
  return shell;
}

// The palm box of the SpaceJustin collision model (palm frame: x_P in [-0.015, 0.015], y_P in
// [-0.052, 0.047], z_P in [0, 0.10]).
igmp::GraspEvaluatorSettings settings() {
  igmp::GraspEvaluatorSettings s;
  s.collision.has_palm = true;
  s.collision.hand_T_palm = Hand::hand_T_palm() * Eigen::Translation3d(0.0, -0.0025, 0.05);
  s.collision.palm_half_extents = Eigen::Vector3d(0.015, 0.0495, 0.05);
  return s;
}

// Hand poses facing the object's side: approach axis z_H toward the object axis (-x), the palm x
// axis along +-z_O (roll 90 / 270 deg about z_H), the hand frame 0.14 m from the surface (the palm
// itself sits about 0.05 m in front of the hand frame), at three heights.
std::vector<Eigen::Isometry3d> side_poses(double surface_distance) {
  std::vector<Eigen::Isometry3d> poses;
  for (const double roll : {0.5 * std::numbers::pi, 1.5 * std::numbers::pi})
    for (const double height : {-0.02, 0.0, 0.02}) {
      Eigen::Matrix3d base;
      base << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX();
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = base * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      pose.translation() = Eigen::Vector3d(surface_distance, 0.0, height);
      poses.push_back(pose);
    }
  return poses;
}

void BM_ReachablePoints_Can(benchmark::State& state) {
  const igmp::ReachablePointQuery<Hand> query(workspaces(), can().points(), can().normals());
  const auto poses = side_poses(0.033 + 0.14);
  igmp::ReachablePoints out;
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    query.compute(poses[i++ % poses.size()], out);
    for (const auto& f : out.fingers) points += f.size();
    benchmark::DoNotOptimize(out.fingers.data());
  }
  state.counters["reachable_per_query"] =
      static_cast<double>(points) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ReachablePoints_Can);

// The same poses 0.1 m farther out, where no finger reaches the can: most of the poses the
// planner's reach test before IK rejects look like this.
void BM_ReachablePoints_CanOutOfReach(benchmark::State& state) {
  const igmp::ReachablePointQuery<Hand> query(workspaces(), can().points(), can().normals());
  const auto poses = side_poses(0.033 + 0.24);
  igmp::ReachablePoints out;
  std::size_t i = 0, reaching = 0;
  for (auto _ : state) {
    query.compute(poses[i++ % poses.size()], out);
    reaching += out.reaching_fingers();
    benchmark::DoNotOptimize(out.fingers.data());
  }
  state.counters["reaching_fingers_per_query"] =
      static_cast<double>(reaching) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ReachablePoints_CanOutOfReach);

void BM_CountReachingFingers_Can(benchmark::State& state) {
  const igmp::ReachablePointQuery<Hand> query(workspaces(), can().points(), can().normals());
  const auto poses = side_poses(0.033 + 0.14);
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(query.count_reaching_fingers(poses[i++ % poses.size()]));
}
BENCHMARK(BM_CountReachingFingers_Can);

void run_valid_goal(benchmark::State& state, const igmp::Pointshell& shell, double radius) {
  igmp::GraspEvaluator<Hand> evaluator(hand(), workspaces(), shell, settings());
  const auto poses = side_poses(radius + 0.14);
  igmp::Rng rng(42);
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const auto grasp = evaluator.evaluate(poses[i++ % poses.size()], rng);
    valid += grasp ? 1u : 0u;
    benchmark::DoNotOptimize(grasp);
  }
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}

void BM_ValidGoal_Can(benchmark::State& state) { run_valid_goal(state, can(), 0.033); }
BENCHMARK(BM_ValidGoal_Can)->Unit(benchmark::kMicrosecond);

void BM_ValidGoal_Bottle(benchmark::State& state) { run_valid_goal(state, bottle(), 0.024); }
BENCHMARK(BM_ValidGoal_Bottle)->Unit(benchmark::kMicrosecond);

}  // namespace
