// Integrated grasp and motion planning for a robot loaded from files (the iiwa example): both
// planners solve every scene, and every plan is re-checked independently: the arm path at 4x the
// planning resolution against the exact geometry, the closing motion, the IK, the grasp (force
// closure by an independent hull evaluation, contacts in their regions, fingertips at their
// contacts), and, in the shelf scenes, that the hand does not come from above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "igmp/core/random.hpp"
#include "igmp/grasp/quality.hpp"
#ifdef IGMP_TESTS_WITH_MESH
#include "igmp/io/mesh/mesh_file.hpp"
#include "igmp/io/yaml/scene_yaml.hpp"
#endif
#include "igmp/io/robot_files.hpp"
#include "igmp/planning/robot_planning.hpp"
#include "robot/robot_test_support.hpp"

namespace {

#ifdef IGMP_SANITIZED
// The sanitizer build (several times slower) checks fewer grasps and seeds; the full counts run in
// the normal build.
constexpr std::size_t kRefinedGrasps = 100, kLookUpGrasps = 200;
constexpr std::uint64_t kMugSeeds = 1;
#else
constexpr std::size_t kRefinedGrasps = 1000, kLookUpGrasps = 200;
constexpr std::uint64_t kMugSeeds = 3;
#endif

const igmp::RobotPlanningContext& context() {
  static const igmp::RobotPlanningContext shared = [] {
    igmp::RobotPlanningContext::Settings settings;
    settings.capability_map_path =
        std::string(IGMP_TEST_CACHE_DIR) + "/igmp_iiwa14_barrett_test.capmap";
    return igmp::RobotPlanningContext(igmp::test::iiwa(), settings);
  }();
  return shared;
}

std::string verify(igmp::RobotPlanningProblem& problem,
                   const igmp::RobotPlanningProblem::Result& result) {
#define IGMP_CHECK(condition, what)                                   \
  do {                                                                \
    if (!(condition)) return std::string(what) + " (" #condition ")"; \
  } while (false)
  const igmp::TreeHand& hand = context().hand();
  IGMP_CHECK(!result.path.empty(), "empty path");
  IGMP_CHECK(result.approach_begin < result.path.size(), "approach index");
  IGMP_CHECK(result.path.front().arm == problem.start(), "path does not begin at the start");
  igmp::RobotCheckerSettings exact;
  exact.motion_resolution = problem.settings().collision.motion_resolution / 4.0;
  igmp::RobotChecker fine(context().robot(), context().allowed_collisions(), problem.scene(),
                          exact);
  for (std::size_t i = 0; i < result.approach_begin; ++i) {
    for (std::size_t f = 0; f < hand.finger_count(); ++f)
      IGMP_CHECK(result.path[i].fingers[f] == hand.open_joints(f), "fingers move with the arm");
    IGMP_CHECK(fine.is_valid_motion(result.path[i].arm, result.path[i + 1].arm),
               "segment " + std::to_string(i) + " collides at 4x the planning resolution");
  }
  const Eigen::VectorXd& goal = result.path[result.approach_begin].arm;
  for (std::size_t i = result.approach_begin + 1; i < result.path.size(); ++i) {
    IGMP_CHECK(result.path[i].arm == goal, "arm moves while the fingers close");
    IGMP_CHECK(fine.is_valid_grasp(goal, result.path[i].fingers),
               "closing waypoint " + std::to_string(i));
  }
  const Eigen::Isometry3d arm_T_hand =
      problem.scene().object.world_T_object * result.grasp.object_T_hand;
  const Eigen::Isometry3d reached = context().arm().tool_pose(goal);
  IGMP_CHECK((reached.translation() - arm_T_hand.translation()).norm() < 2e-4, "IK position");
  IGMP_CHECK(Eigen::AngleAxisd(reached.linear().transpose() * arm_T_hand.linear()).angle() < 2e-3,
             "IK orientation");
  std::vector<std::uint32_t> contacts;
  for (std::size_t f = 0; f < result.grasp.fingers.size(); ++f) {
    const auto& finger = result.grasp.fingers[f];
    if (!finger.in_contact) continue;
    contacts.push_back(finger.point);
    IGMP_CHECK(
        std::find(finger.region.begin(), finger.region.end(), finger.point) != finger.region.end(),
        "contact outside its region");
    const Eigen::Vector3d tip =
        result.grasp.object_T_hand *
        (hand.finger_base(f) *
         (hand.fingertip(f, finger.joints) + context().finger_workspaces()[f].contact_offset() *
                                                 hand.force_direction(f, finger.joints)));
    IGMP_CHECK((tip - finger.contact_point).norm() <= 1e-9, "fingertip away from its contact");
    const Eigen::Vector3d off = finger.contact_point - problem.pointshell().point(finger.point);
    IGMP_CHECK(finger.joints.size() >= 3
                   ? off.norm() <= 2e-4
                   : std::abs(off.dot(problem.pointshell().normal(finger.point))) <= 2e-4 &&
                         off.norm() <= 3e-3,
               "contact away from its pointshell point");
    IGMP_CHECK(result.path.back().fingers[f] == finger.joints, "final posture is not the grasp");
  }
  IGMP_CHECK(contacts.size() >= 2u, "fewer than 2 contacts");
  igmp::GraspAnalyzer analyzer(problem.settings().grasp.wrench);
  const igmp::GraspQuality quality = analyzer.evaluate(problem.pointshell(), contacts);
  IGMP_CHECK(quality.force_closure, "not force closure");
  IGMP_CHECK(std::abs(quality.epsilon - result.grasp.epsilon_quality) <= 1e-9, "epsilon differs");
  return "";
#undef IGMP_CHECK
}

#ifdef IGMP_TESTS_WITH_MESH
// A mesh object (the mug of examples/objects, OBJ through igmp::mesh): both planners solve three
// seeds each (one in the sanitizer build) and every plan holds (verify), the pointshell is the
// mug's own vertices, and the contacts lie on the mesh's vertices.
TEST(RobotPlanning, TheMugFromItsMeshFile) {
  const igmp::RobotScene scene = igmp::load_scene_file(
      igmp::test::iiwa_dir() / "scenes" / "tabletop-mug.yaml", igmp::load_scaled_mesh_file);
  const auto& mug = std::get<igmp::MeshObject>(scene.object.surface);
  EXPECT_TRUE(mug.report.watertight());
  for (const igmp::PlannerKind kind : {igmp::PlannerKind::kCapRrt, igmp::PlannerKind::kPcaRrt}) {
    for (std::uint64_t seed = 1; seed <= kMugSeeds; ++seed) {
      igmp::RobotProblemSettings settings;
      settings.planner_kind = kind;
      settings.planner.seed = seed;
      igmp::RobotPlanningProblem problem(context(), scene, settings);
      ASSERT_EQ(problem.pointshell().size(), mug.mesh.vertices.size());
      const auto result = problem.solve(igmp::StopCondition::iteration_limit(200'000));
      const std::string where = std::string(kind == igmp::PlannerKind::kCapRrt ? "cap" : "pca") +
                                " seed " + std::to_string(seed);
      ASSERT_TRUE(result.solved()) << where << ": " << igmp::to_string(result.status);
      EXPECT_EQ(verify(problem, result), "") << where;
      // The problem re-centres the mug on its bounding box: its points are the file's vertices
      // shifted by one offset, and the object pose moves by it.
      const Eigen::Vector3d shift = problem.pointshell().point(0) - mug.mesh.vertices[0];
      for (const auto& finger : result.grasp.fingers) {
        if (!finger.in_contact) continue;
        EXPECT_LT((finger.contact_point - (mug.mesh.vertices[finger.point] + shift)).norm(),
                  finger.joints.size() >= 3 ? 2e-4 : 3e-3)
            << where;
      }
      EXPECT_LT((problem.world_T_arm() * problem.scene().object.world_T_object *
                     (mug.mesh.vertices[0] + shift) -
                 scene.object.world_T_object * mug.mesh.vertices[0])
                    .norm(),
                1e-12)
          << where;
    }
  }
}
#endif

// Fingertips that touch: validGoal on random hand poses around the soda can (positions in the
// hand's standoff shell, orientations by the cone rule) until 1000 grasps (100 in the sanitizer
// build), for both example robots
// from their files. Every contact finger's fingertip, by the hand's own forward kinematics at
// the returned joints, lies within 0.2 mm of its pointshell point (a finger of two joints, the
// Barrett-sized hand's third: within 0.2 mm of the point's tangent plane and fingertip_slide of
// the point), and the grasp's contact point is that fingertip. Without the refinement (the
// workspace look-up joints alone) the worst fingertip is more than 1 mm off.
TEST(RobotPlanning, FingertipsMeetTheirContactPointsWithin0_2mm) {
  igmp::RobotPlanningContext::Settings no_map;
  no_map.load_capability_map = false;
  const igmp::RobotPlanningContext spacejustin(
      igmp::load_robot(igmp::test::iiwa_dir() / ".." / "spacejustin" / "spacejustin.urdf",
                       igmp::test::iiwa_dir() / ".." / "spacejustin" / "spacejustin.hand.yaml"),
      no_map);
  const igmp::Pointshell can = igmp::make_scene_object_pointshell(igmp::SceneObject{}, {});
  const Eigen::Vector3d half = igmp::SceneObject{}.half_extents();
  for (const igmp::RobotPlanningContext* robot : {&context(), &spacejustin}) {
    const igmp::TreeHand& hand = robot->hand();
    const igmp::HandStandoff standoff = igmp::hand_standoff(hand);
    for (const bool refine : {true, false}) {
      igmp::GraspEvaluatorSettings settings;
      settings.refine_fingertips = refine;
      igmp::GraspEvaluator<igmp::TreeHand> evaluator(hand, robot->finger_workspaces(), can,
                                                     settings);
      igmp::Rng rng(7);
      std::size_t grasps = 0, attempts = 0;
      double worst = 0.0, worst_slide = 0.0;
      while (grasps < (refine ? kRefinedGrasps : kLookUpGrasps) && attempts < 200000) {
        ++attempts;
        const Eigen::Vector3d direction =
            Eigen::Vector3d(igmp::standard_normal(rng), igmp::standard_normal(rng),
                            igmp::standard_normal(rng))
                .normalized();
        const double distance = half.cwiseProduct(direction).norm() + standoff.min +
                                igmp::uniform01(rng) * (standoff.max - standoff.min);
        const Eigen::Isometry3d object_T_hand =
            igmp::planner_hand_pose(hand, {}, distance * direction, rng);
        const auto grasp = evaluator.evaluate(object_T_hand, rng);
        if (!grasp) continue;
        ++grasps;
        for (std::size_t f = 0; f < grasp->fingers.size(); ++f) {
          const auto& finger = grasp->fingers[f];
          if (!finger.in_contact) continue;
          const Eigen::Vector3d tip =
              object_T_hand *
              (hand.finger_base(f) *
               (hand.fingertip(f, finger.joints) + robot->finger_workspaces()[f].contact_offset() *
                                                       hand.force_direction(f, finger.joints)));
          const Eigen::Vector3d off = tip - can.point(finger.point);
          if (finger.joints.size() >= 3) {
            worst = std::max(worst, off.norm());
          } else {  // a planar finger: on the tangent plane, near the point
            worst = std::max(worst, std::abs(off.dot(can.normal(finger.point))));
            worst_slide = std::max(worst_slide, off.norm());
          }
          if (refine) {
            EXPECT_LT((tip - finger.contact_point).norm(), 1e-12);
          }
        }
      }
      const std::string where = robot->robot().name + (refine ? " refined" : " look-up");
      ASSERT_EQ(grasps, refine ? kRefinedGrasps : kLookUpGrasps)
          << where << " after " << attempts << " poses";
      if (refine) {
        EXPECT_LE(worst, 2e-4) << where;
        EXPECT_LE(worst_slide, settings.fingertip_slide) << where;
      } else {
        EXPECT_GT(worst, 1e-3) << where;
      }
    }
  }
}

class IiwaPlanning : public ::testing::TestWithParam<std::string> {};

TEST_P(IiwaPlanning, BothPlannersSolveFiveSeedsAndEveryPlanHolds) {
  const std::string scene_name = GetParam();
  for (const igmp::PlannerKind kind : {igmp::PlannerKind::kCapRrt, igmp::PlannerKind::kPcaRrt}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      igmp::RobotProblemSettings settings;
      settings.planner_kind = kind;
      settings.planner.seed = seed;
      igmp::RobotPlanningProblem problem(context(), igmp::test::iiwa_scene(scene_name), settings);
      const auto result = problem.solve(igmp::StopCondition::iteration_limit(200'000));
      const std::string where = scene_name +
                                (kind == igmp::PlannerKind::kCapRrt ? " cap" : " pca") + " seed " +
                                std::to_string(seed);
      ASSERT_TRUE(result.solved()) << where << ": " << igmp::to_string(result.status);
      EXPECT_EQ(verify(problem, result), "") << where;
      if (scene_name.rfind("shelf", 0) == 0) {
        // The board a hand's height above the object blocks grasps from above: the approach axis
        // (hand frame z) points sideways or up, not down.
        const Eigen::Vector3d approach =
            (problem.scene().object.world_T_object * result.grasp.object_T_hand).linear() *
            context().hand().approach_axis();
        EXPECT_GT(approach.z(), -0.7) << where;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, IiwaPlanning, ::testing::ValuesIn(igmp::test::iiwa_scene_names()),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(RobotPlanning, SameSeedSamePlan) {
  igmp::RobotProblemSettings settings;
  settings.planner.seed = 3;
  auto run = [&] {
    igmp::RobotPlanningProblem problem(context(), igmp::test::iiwa_scene("shelf-bottle"), settings);
    return problem.solve(igmp::StopCondition::iteration_limit(200'000));
  };
  const auto a = run(), b = run();
  ASSERT_TRUE(a.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i].arm, b.path[i].arm);
  EXPECT_EQ(a.statistics.iterations, b.statistics.iterations);
}

TEST(RobotPlanning, AStartOutOfLimitsOrInCollisionIsReportedNotPlanned) {
  igmp::RobotScene scene = igmp::test::iiwa_scene("tabletop-obstacles-can");
  for (auto& [name, value] : scene.start)
    if (name == "iiwa_joint_2") value = 2.5;  // beyond +-120 deg
  igmp::RobotPlanningProblem out_of_limits(context(), scene);
  EXPECT_EQ(out_of_limits.solve(igmp::StopCondition::iteration_limit(1000)).status,
            igmp::Status::kInvalidStart);
  for (auto& [name, value] : scene.start)
    if (name == "iiwa_joint_2") value = 1.9;  // the arm folded down into the table
  igmp::RobotPlanningProblem in_collision(context(), scene);
  EXPECT_EQ(in_collision.solve(igmp::StopCondition::iteration_limit(1000)).status,
            igmp::Status::kInvalidStart);
  scene.start.pop_back();
  EXPECT_THROW(igmp::RobotPlanningProblem(context(), scene), igmp::InvalidArgumentError);
}

}  // namespace
