// GraspEvaluator (thesis Alg. 3 validGoal) on the SpaceJustin hand with the soda can and the
// shampoo bottle. Every returned grasp is re-checked with independent oracles: our hull and Qhull
// for force closure, a fresh reachable-point query, hand FK for the fingertip positions, and a
// brute-force sampled capsule distance check for collisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "grasp/test_convex_hull_qhull_oracle.hpp"
#include "igmp/core/random.hpp"
#include "igmp/geometry/pointshell_generators.hpp"
#include "igmp/geometry/superellipsoid.hpp"
#include "igmp/grasp/finger_workspace.hpp"
#include "igmp/grasp/grasp_evaluator.hpp"
#include "igmp/grasp/quality.hpp"
#include "igmp/grasp/reachable_points.hpp"
#include "igmp/grasp/wrench.hpp"
#include "igmp/models/spacejustin/hand.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

using Hand = igmp::spacejustin::Hand;
using igmp::GraspEvaluator;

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

// Palm box of the SpaceJustin collision model: palm frame x_P [-0.015, 0.015], y_P [-0.052,
// 0.047], z_P [0, 0.10].
igmp::GraspEvaluatorSettings settings() {
  igmp::GraspEvaluatorSettings s;
  s.collision.has_palm = true;
  s.collision.hand_T_palm = Hand::hand_T_palm() * Eigen::Translation3d(0.0, -0.0025, 0.05);
  s.collision.palm_half_extents = Eigen::Vector3d(0.015, 0.0495, 0.05);
  return s;
}

// Palm facing the object's side: approach axis z_H = -x_O toward the object axis, palm x axis
// along +-z_O (roll 90 / 270 deg), hand frame `distance` from the axis; the palm surface is then
// about 0.08-0.09 m from the object surface.
Eigen::Isometry3d side_pose(double distance, double roll, double height) {
  Eigen::Matrix3d base;
  base << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = base * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(distance, 0.0, height);
  return pose;
}

std::vector<Eigen::Isometry3d> side_poses(double distance) {
  std::vector<Eigen::Isometry3d> poses;
  for (const double roll : {0.5 * std::numbers::pi, 1.5 * std::numbers::pi})
    for (const double height : {-0.02, 0.0, 0.02})
      poses.push_back(side_pose(distance, roll, height));
  return poses;
}

// Sampled points of a capsule chain of finger i at joints j, hand frame, with the hand's radii;
// the brute-force oracle for the collision model (1 mm steps).
struct SampledBody {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  std::vector<int> segment;  // 0 proximal, 1 medial, 2 distal, 3 tip sphere
};
SampledBody sample_finger(std::size_t i, const Eigen::Vector3d& j) {
  SampledBody body;
  std::array<Eigen::Isometry3d, 3> links;
  hand().finger_link_poses(i, j, links);
  const Eigen::Isometry3d mount = hand().finger_base(i);
  const std::array<Eigen::Vector3d, 4> chain = {
      mount * links[0].translation(), mount * links[1].translation(),
      mount * links[2].translation(), mount * hand().fingertip(i, j)};
  for (int k = 0; k < 3; ++k) {
    const double length = (chain[k + 1] - chain[k]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.001)));
    for (int t = 0; t <= steps; ++t) {
      body.points.push_back(chain[k] + (chain[k + 1] - chain[k]) * (double(t) / steps));
      body.radii.push_back(hand().finger_link_radii()[static_cast<std::size_t>(k)]);
      body.segment.push_back(k);
    }
  }
  body.points.push_back(chain[3]);
  body.radii.push_back(hand().fingertip_radius());
  body.segment.push_back(3);
  return body;
}

double box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

// All properties a returned grasp must have (see the task list in the test names).
void check_grasp(const igmp::Grasp& grasp, const igmp::Pointshell& shell,
                 const igmp::GraspEvaluatorSettings& s, const Eigen::Isometry3d& pose) {
  ASSERT_EQ(grasp.fingers.size(), 5u);
  EXPECT_TRUE(grasp.object_T_hand.isApprox(pose, 0.0));
  ASSERT_GE(grasp.contact_count(), s.min_fingers);
  ASSERT_LE(grasp.contact_count(), s.max_fingers);
  std::vector<std::uint32_t> contacts;
  double product = 1.0;
  const igmp::ReachablePointQuery<Hand> fresh(workspaces(), shell.points(), shell.normals());
  igmp::ReachablePoints reachable;
  fresh.compute(pose, reachable);
  const double res = workspaces()[0].resolution();
  for (std::size_t i = 0; i < 5; ++i) {
    const igmp::Grasp::Finger& f = grasp.fingers[i];
    EXPECT_TRUE((f.joints.array() >= hand().finger_lower_limits(i).array() - 1e-12).all());
    EXPECT_TRUE((f.joints.array() <= hand().finger_upper_limits(i).array() + 1e-12).all());
    if (!f.in_contact) {
      EXPECT_TRUE(f.region.empty());
      continue;
    }
    contacts.push_back(f.point);
    product *= static_cast<double>(f.region.size());
    ASSERT_LT(f.point, shell.size());
    // The refined fingertip touches its point (3-joint fingers: within fingertip_tolerance).
    EXPECT_LE((f.contact_point - shell.point(f.point)).norm(), s.fingertip_tolerance);
    EXPECT_EQ(f.contact_normal, shell.normal(f.point));
    // The contact lies in its region; the region lies in the finger's reachable points.
    EXPECT_NE(std::find(f.region.begin(), f.region.end(), f.point), f.region.end());
    std::vector<std::uint32_t> reach;
    for (const auto& rp : reachable.fingers[i]) reach.push_back(rp.point);
    for (const std::uint32_t r : f.region)
      ASSERT_TRUE(std::binary_search(reach.begin(), reach.end(), r)) << "finger " << i << " " << r;
    // The finger's FK (contact on the fingertip sphere's pad) is the contact point, within one
    // voxel diagonal of the pointshell point, and the 45-degree test holds for its force
    // direction.
    const Eigen::Isometry3d base_T_object = (pose * hand().finger_base(i)).inverse(Eigen::Isometry);
    const Eigen::Vector3d fd = hand().force_direction(i, f.joints);
    const Eigen::Vector3d tip = hand().fingertip(i, f.joints) + hand().fingertip_radius() * fd;
    EXPECT_LE((base_T_object * f.contact_point - tip).norm(), 1e-12) << "finger " << i;
    EXPECT_LE((base_T_object * shell.point(f.point) - tip).norm(), std::sqrt(3.0) * res + 1e-12)
        << "finger " << i;
    EXPECT_GE((-(base_T_object.linear() * f.contact_normal)).dot(fd),
              std::cos(std::numbers::pi / 4.0) - 1e-12);
  }
  EXPECT_DOUBLE_EQ(grasp.icr_quality, product);
  // Force closure, re-checked with our hull and with Qhull.
  const igmp::GraspQuality ours = igmp::evaluate_grasp(shell, contacts, s.wrench);
  ASSERT_TRUE(ours.force_closure);
  EXPECT_NEAR(ours.epsilon, grasp.epsilon_quality, 1e-9);
  std::vector<igmp::Wrench> wrenches;
  igmp::FrictionCone(s.wrench).grasp_wrenches(shell, contacts, wrenches);
  const auto qhull = igmp_test::run_qhull<6>(std::span<const igmp::Wrench>(wrenches));
  ASSERT_TRUE(qhull.ok);
  EXPECT_GT(qhull.min_offset(), 1e-10);
  EXPECT_NEAR(qhull.min_offset(), grasp.epsilon_quality, 1e-9);
  // Quality of the chosen contacts >= qs * Q of the prototype (the ICR guarantee).
  EXPECT_GE(grasp.epsilon_quality, s.qs * grasp.prototype_quality - 1e-12);
  // A few random picks inside the regions keep the guarantee too.
  igmp::Rng rng(5);
  for (int pick = 0; pick < 5; ++pick) {
    std::vector<std::uint32_t> choice;
    for (const auto& f : grasp.fingers)
      if (f.in_contact) choice.push_back(f.region[igmp::uniform_index(rng, f.region.size())]);
    const igmp::GraspQuality q = igmp::evaluate_grasp(shell, choice, s.wrench);
    EXPECT_TRUE(q.force_closure);
    EXPECT_GE(q.epsilon, s.qs * grasp.prototype_quality - 1e-9);
  }
  // Collision-free finger configuration (sampled brute force): finger-finger, finger-palm except
  // the proximal phalanx, and the object kept off parked fingers and contact fingers' proximal
  // and medial phalanges. Sampling at 1 mm underestimates distances by at most 0.5 mm, so the
  // oracle allows that much of the clearance.
  std::array<SampledBody, 5> bodies;
  for (std::size_t i = 0; i < 5; ++i) bodies[i] = sample_finger(i, grasp.fingers[i].joints);
  const Eigen::Isometry3d palm_T_hand = s.collision.hand_T_palm.inverse();
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t k = i + 1; k < 5; ++k)
      for (std::size_t a = 0; a < bodies[i].points.size(); ++a)
        for (std::size_t b = 0; b < bodies[k].points.size(); ++b)
          ASSERT_GE((bodies[i].points[a] - bodies[k].points[b]).norm(),
                    bodies[i].radii[a] + bodies[k].radii[b])
              << "fingers " << i << " and " << k << " collide";
    for (std::size_t a = 0; a < bodies[i].points.size(); ++a) {
      if (bodies[i].segment[a] == 0) continue;
      ASSERT_GE(box_distance(palm_T_hand * bodies[i].points[a], s.collision.palm_half_extents),
                bodies[i].radii[a])
          << "finger " << i << " hits the palm";
    }
    const bool contact = grasp.fingers[i].in_contact;
    for (std::size_t a = 0; a < bodies[i].points.size(); ++a) {
      if (contact && bodies[i].segment[a] >= 2) continue;
      const Eigen::Vector3d p = pose * bodies[i].points[a];
      for (std::size_t q = 0; q < shell.size(); ++q)
        ASSERT_GE((shell.point(q) - p).norm(), bodies[i].radii[a] + s.object_clearance - 5e-4)
            << "finger " << i << " segment " << bodies[i].segment[a] << " touches the object";
    }
  }
}

void check_object(const igmp::Pointshell& shell, double radius, std::size_t min_valid) {
  const auto s = settings();
  GraspEvaluator<Hand> evaluator(hand(), workspaces(), shell, s);
  igmp::Rng rng(2026);
  std::size_t valid = 0;
  std::vector<Eigen::Isometry3d> poses;
  for (const double standoff : {0.13, 0.14, 0.15})
    for (const auto& pose : side_poses(radius + standoff)) poses.push_back(pose);
  for (const auto& pose : poses) {
    const auto grasp = evaluator.evaluate(pose, rng);
    const auto& report = evaluator.last_report();
    EXPECT_EQ(report.reaching_fingers, evaluator.reaching_fingers(pose));
    // The planner's reach test before IK counts up to min(2, min_fingers).
    EXPECT_EQ(evaluator.reaching_fingers(pose, 2),
              std::min<std::size_t>(report.reaching_fingers, 2));
    EXPECT_GE(report.reaching_fingers, 3u);
    if (!grasp) {
      EXPECT_NE(report.outcome, igmp::GraspEvaluation::kValid);
      continue;
    }
    ++valid;
    EXPECT_EQ(report.outcome, igmp::GraspEvaluation::kValid);
    SCOPED_TRACE(testing::Message() << "pose\n" << pose.matrix());
    check_grasp(*grasp, shell, s, pose);
  }
  EXPECT_GE(valid, min_valid);
}

TEST(ReachEvaluator, CanGraspsAtGoodPosesAreReachableForceClosureAndCollisionFree) {
  check_object(can(), 0.033, 4);
}

TEST(ReachEvaluator, BottleGraspsAtGoodPosesAreReachableForceClosureAndCollisionFree) {
  check_object(bottle(), 0.024, 2);
}

TEST(ReachEvaluator, FarPoseHasNoGrasp) {
  GraspEvaluator<Hand> evaluator(hand(), workspaces(), can(), settings());
  igmp::Rng rng(1);
  const Eigen::Isometry3d far = side_pose(0.5, 0.5 * std::numbers::pi, 0.0);
  EXPECT_FALSE(evaluator.evaluate(far, rng).has_value());
  EXPECT_EQ(evaluator.last_report().outcome, igmp::GraspEvaluation::kTooFewReachingFingers);
  EXPECT_EQ(evaluator.last_report().reaching_fingers, 0u);
  EXPECT_EQ(evaluator.reaching_fingers(far), 0u);
  // Facing away from the object (approach axis pointing away): the pads cannot push on it.
  const Eigen::Isometry3d away = side_pose(0.033 + 0.14, 0.5 * std::numbers::pi, 0.0) *
                                 Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY());
  EXPECT_FALSE(evaluator.evaluate(away, rng).has_value());
}

// Two evaluations' results and reports agree exactly; returns whether they found a grasp.
bool expect_same_evaluation(const std::optional<igmp::Grasp>& ga, const GraspEvaluator<Hand>& a,
                            const std::optional<igmp::Grasp>& gb, const GraspEvaluator<Hand>& b) {
  EXPECT_EQ(ga.has_value(), gb.has_value());
  EXPECT_EQ(a.last_report().outcome, b.last_report().outcome);
  EXPECT_EQ(a.last_report().reaching_fingers, b.last_report().reaching_fingers);
  EXPECT_EQ(a.last_report().search_evaluations, b.last_report().search_evaluations);
  if (!ga || !gb) return false;
  EXPECT_EQ(ga->epsilon_quality, gb->epsilon_quality);
  EXPECT_EQ(ga->icr_quality, gb->icr_quality);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(ga->fingers[i].in_contact, gb->fingers[i].in_contact);
    EXPECT_EQ(ga->fingers[i].point, gb->fingers[i].point);
    EXPECT_EQ(ga->fingers[i].joints, gb->fingers[i].joints);
    EXPECT_EQ(ga->fingers[i].region, gb->fingers[i].region);
  }
  return true;
}

TEST(ReachEvaluator, DeterministicForAFixedSeed) {
  const auto s = settings();
  GraspEvaluator<Hand> a(hand(), workspaces(), can(), s), b(hand(), workspaces(), can(), s);
  const auto poses = side_poses(0.033 + 0.14);
  igmp::Rng rng_a(77), rng_b(77);
  std::size_t valid = 0;
  for (const auto& pose : poses) {
    const auto ga = a.evaluate(pose, rng_a);
    const auto gb = b.evaluate(pose, rng_b);
    valid += expect_same_evaluation(ga, a, gb, b) ? 1u : 0u;
  }
  EXPECT_GE(valid, 1u);
}

// An absolute task-wrench radius above every prototype's quality ends each evaluation that
// reaches the ICR step with kBelowTaskWrench; a small one still gives grasps.
TEST(ReachEvaluator, TaskWrenchRadiusIsEnforced) {
  auto s = settings();
  s.task_wrench_radius = 10.0;  // a wrench-space ball of radius 10: no grasp of unit forces
  GraspEvaluator<Hand> strict(hand(), workspaces(), can(), s);
  s.task_wrench_radius = 1e-6;
  GraspEvaluator<Hand> loose(hand(), workspaces(), can(), s);
  igmp::Rng rng(5);
  std::size_t below = 0, valid = 0;
  for (const auto& pose : side_poses(0.033 + 0.14)) {
    EXPECT_FALSE(strict.evaluate(pose, rng).has_value());
    const auto outcome = strict.last_report().outcome;
    EXPECT_TRUE(outcome == igmp::GraspEvaluation::kBelowTaskWrench ||
                outcome == igmp::GraspEvaluation::kTooFewReachingFingers ||
                outcome == igmp::GraspEvaluation::kNoForceClosure)
        << to_string(outcome);
    below += outcome == igmp::GraspEvaluation::kBelowTaskWrench ? 1u : 0u;
    valid += loose.evaluate(pose, rng).has_value() ? 1u : 0u;
  }
  EXPECT_GE(below, 1u);
  EXPECT_GE(valid, 1u);
  EXPECT_EQ(to_string(igmp::GraspEvaluation::kBelowTaskWrench), "below_task_wrench");
}

TEST(ReachEvaluator, MinimumIcrQualityAndFingerCountAreEnforced) {
  const Eigen::Isometry3d pose = side_pose(0.033 + 0.14, 0.5 * std::numbers::pi, 0.0);
  auto s = settings();
  s.min_icr_quality = 1e30;  // no five regions reach that product
  GraspEvaluator<Hand> strict(hand(), workspaces(), can(), s);
  igmp::Rng rng(3);
  EXPECT_FALSE(strict.evaluate(pose, rng).has_value());
  const auto outcome = strict.last_report().outcome;
  EXPECT_TRUE(outcome == igmp::GraspEvaluation::kLowIcrQuality ||
              outcome == igmp::GraspEvaluation::kNoForceClosure)
      << to_string(outcome);
  s = settings();
  s.min_fingers = 6;
  s.max_fingers = 6;
  GraspEvaluator<Hand> six(hand(), workspaces(), can(), s);
  EXPECT_FALSE(six.evaluate(pose, rng).has_value());
  EXPECT_EQ(six.last_report().outcome, igmp::GraspEvaluation::kTooFewReachingFingers);
  // Three fingers at most: the grasp uses exactly three.
  s = settings();
  s.max_fingers = 3;
  GraspEvaluator<Hand> three(hand(), workspaces(), can(), s);
  std::size_t valid = 0;
  for (const auto& p : side_poses(0.033 + 0.14)) {
    const auto grasp = three.evaluate(p, rng);
    if (!grasp) continue;
    ++valid;
    EXPECT_EQ(grasp->contact_count(), 3u);
    check_grasp(*grasp, can(), s, p);
  }
  EXPECT_GE(valid, 1u);
}

TEST(ReachEvaluator, BadInputThrows) {
  auto s = settings();
  using Evaluator = GraspEvaluator<Hand>;
  s.qs = 0.0;
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  s.qs = 1.5;
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  s.qs = 1.0;  // only the prototype keeps the quality: rejected, under the evaluator's own name
  EXPECT_EQ(igmp::test::thrown_argument([&] { Evaluator(hand(), workspaces(), can(), s); }),
            "settings.qs");
  s = settings();
  s.task_wrench_radius = -1.0;
  EXPECT_EQ(igmp::test::thrown_argument([&] { Evaluator(hand(), workspaces(), can(), s); }),
            "settings.task_wrench_radius");
  s = settings();
  s.max_fingers = 2;
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  s = settings();
  s.min_icr_quality = std::nan("");
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  s = settings();
  s.wrench.cone_edges = 2;
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  s = settings();
  s.collision.palm_half_extents = Eigen::Vector3d(0.01, 0.0, 0.01);
  EXPECT_THROW(Evaluator(hand(), workspaces(), can(), s), igmp::InvalidArgumentError);
  Evaluator evaluator(hand(), workspaces(), can(), settings());
  igmp::Rng rng(1);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_EQ(igmp::test::thrown_argument([&] { (void)evaluator.evaluate(bad, rng); }),
            "object_T_hand");
  EXPECT_EQ(igmp::test::thrown_argument([&] { (void)evaluator.reaching_fingers(bad, 2); }),
            "object_T_hand");
}

}  // namespace
