// The integrated planner (thesis Alg. 1-3) on SpaceJustin in all eight scene cells of chapter 6,
// with both variants. Statistical (success over fixed seeds, DESIGN.md §Conventions 8): every
// returned path is re-validated 4x finer than planning, and its grasp re-verified as force closure
// with the reported quality by an independent hull evaluation.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>

#include "igmp/grasp/quality.hpp"
#include "igmp/models/spacejustin/planning.hpp"

namespace {

namespace sj = igmp::spacejustin;

#ifdef IGMP_SANITIZED
constexpr int kSeeds = 4;  // the sanitizer build re-runs a subset (it is ~3x slower)
constexpr int kRequiredSuccesses = 4;
#else
constexpr int kSeeds = 20;
constexpr int kRequiredSuccesses = 19;
#endif
// A deterministic budget (no wall clock in tests): iterations of Alg. 1.
constexpr std::uint64_t kIterationBudget = 6000;

const sj::PlanningContext& context() {
  static const sj::PlanningContext instance = [] {
    sj::PlanningContext::Settings settings;
    // Shared by the normal and the sanitizer build, so the map is built once per checkout.
    std::filesystem::create_directories(IGMP_TEST_CACHE_DIR);
    settings.capability_map_path =
        (std::filesystem::path(IGMP_TEST_CACHE_DIR) / sj::kRightArmCapabilityMapFile).string();
    return sj::PlanningContext(settings);
  }();
  return instance;
}

/// Re-checks a solved result independently of the planner's own bookkeeping.
void verify_result(sj::PlanningProblem& problem, const sj::PlanningProblem::Result& result,
                   const sj::Arm::Configuration& start) {
  const sj::Robot& robot = context().robot();
  ASSERT_FALSE(result.path.empty());
  ASSERT_LT(result.approach_begin, result.path.size());
  EXPECT_EQ(result.path.front().arm, start);
  const auto open = sj::start_fingers(robot.hand);

  // 1. The arm path, 4x finer than the planning resolution, fingers open.
  auto collision = problem.settings().collision;
  collision.motion_resolution /= 4.0;
  igmp::fcl_backend::SpaceJustinChecker fine(robot, problem.scene(), collision);
  for (std::size_t i = 0; i < result.approach_begin; ++i) {
    for (std::size_t f = 0; f < open.size(); ++f) ASSERT_EQ(result.path[i].fingers[f], open[f]);
    ASSERT_TRUE(fine.is_valid_motion(result.path[i].arm, result.path[i + 1].arm))
        << "segment " << i << " collides at 4x the planning resolution";
  }
  // 2. The finger closing motion at the goal: arm fixed, fingertips may touch the object.
  const sj::Arm::Configuration& goal = result.path[result.approach_begin].arm;
  for (std::size_t i = result.approach_begin + 1; i < result.path.size(); ++i) {
    ASSERT_EQ(result.path[i].arm, goal);
    igmp::fcl_backend::SpaceJustinChecker::FingerSet fingers;
    for (std::size_t f = 0; f < fingers.size(); ++f) fingers[f] = result.path[i].fingers[f];
    ASSERT_TRUE(fine.is_valid_grasp(goal, fingers)) << "closing waypoint " << i;
  }
  // 3. The arm reaches the hand pose of the grasp (IK tolerances 1e-4 m, 1e-3 rad).
  const Eigen::Isometry3d world_T_hand =
      problem.scene().world_T_object * result.grasp.object_T_hand;
  const Eigen::Isometry3d reached = robot.right_arm.tool_pose(goal);
  EXPECT_LT((reached.translation() - world_T_hand.translation()).norm(), 2e-4);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * world_T_hand.linear()).angle(), 2e-3);
  // 4. The grasp: force closure with the reported epsilon quality (independent hull evaluation),
  //    at least 3 contacts, each inside its region, the fingertip at its contact.
  std::vector<std::uint32_t> contacts;
  for (std::size_t f = 0; f < result.grasp.fingers.size(); ++f) {
    const auto& finger = result.grasp.fingers[f];
    if (!finger.in_contact) continue;
    contacts.push_back(finger.point);
    EXPECT_NE(std::find(finger.region.begin(), finger.region.end(), finger.point),
              finger.region.end());
    const Eigen::Vector3d tip_object =
        result.grasp.object_T_hand *
        (robot.hand.finger_base(f) * robot.hand.fingertip(f, finger.joints));
    EXPECT_LT((tip_object - finger.contact_point).norm(), 0.02) << "finger " << f;
    EXPECT_EQ(result.path.back().fingers[f], finger.joints);
  }
  ASSERT_GE(contacts.size(), 3u);
  igmp::GraspAnalyzer analyzer(problem.settings().grasp.wrench);
  const igmp::GraspQuality quality = analyzer.evaluate(problem.pointshell(), contacts);
  EXPECT_TRUE(quality.force_closure);
  EXPECT_NEAR(quality.epsilon, result.grasp.epsilon_quality, 1e-9);
  EXPECT_GE(result.grasp.epsilon_quality,
            problem.settings().grasp.qs * result.grasp.prototype_quality - 1e-12);
  double q_icr = 1.0;
  for (const auto& finger : result.grasp.fingers)
    if (finger.in_contact) q_icr *= static_cast<double>(finger.region.size());
  EXPECT_DOUBLE_EQ(result.grasp.icr_quality, q_icr);  // eq. (3.1)
  EXPECT_GE(result.grasp.icr_quality, problem.settings().planner.min_icr_quality);
}

using CellAndVariant = std::tuple<std::size_t, sj::PlannerVariant>;

class PlannerOnEveryCell : public ::testing::TestWithParam<CellAndVariant> {};

TEST_P(PlannerOnEveryCell, SucceedsOnNineteenOfTwentySeedsWithVerifiedPaths) {
  const auto [cell_index, variant] = GetParam();
  const sj::SceneCell cell = sj::SceneCell::all()[cell_index];
  int successes = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    sj::ProblemSettings settings;
    settings.variant = variant;
    settings.planner.seed = static_cast<std::uint64_t>(seed);
    sj::PlanningProblem problem(context(), cell, settings);
    const auto start = context().robot().right_arm.home();
    const auto result = problem.solve(start, sj::start_fingers(context().robot().hand),
                                      igmp::StopCondition::iteration_limit(kIterationBudget));
    if (!result.solved()) {
      ADD_FAILURE() << cell.name() << " " << sj::to_string(variant) << " seed " << seed << ": "
                    << igmp::to_string(result.status) << " after " << result.statistics.iterations
                    << " iterations, " << result.statistics.goals_found << " goals";
      continue;
    }
    ++successes;
    SCOPED_TRACE(cell.name() + " seed " + std::to_string(seed));
    verify_result(problem, result, start);
  }
  EXPECT_GE(successes, kRequiredSuccesses) << cell.name() << " " << sj::to_string(variant);
}

std::string cell_test_name(const ::testing::TestParamInfo<CellAndVariant>& info) {
  std::string name = sj::SceneCell::all()[std::get<0>(info.param)].name() + "_" +
                     std::string(sj::to_string(std::get<1>(info.param)));
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllCells, PlannerOnEveryCell,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 8),
                                            ::testing::Values(sj::PlannerVariant::kCapRrt,
                                                              sj::PlannerVariant::kPcaRrt)),
                         cell_test_name);

TEST(GraspMotionPlanner, SameSeedGivesTheIdenticalPath) {
  for (const auto variant : {sj::PlannerVariant::kCapRrt, sj::PlannerVariant::kPcaRrt}) {
    sj::ProblemSettings settings;
    settings.variant = variant;
    settings.planner.seed = 7;
    sj::PlanningProblem first(context(), sj::SceneCell::default_cell(), settings);
    sj::PlanningProblem second(context(), sj::SceneCell::default_cell(), settings);
    const auto a = first.solve(igmp::StopCondition::iteration_limit(kIterationBudget));
    const auto b = second.solve(igmp::StopCondition::iteration_limit(kIterationBudget));
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_EQ(a.path[i].arm, b.path[i].arm);
      for (std::size_t f = 0; f < a.path[i].fingers.size(); ++f)
        EXPECT_EQ(a.path[i].fingers[f], b.path[i].fingers[f]);
    }
    EXPECT_EQ(a.statistics.iterations, b.statistics.iterations);
    EXPECT_EQ(a.grasp.icr_quality, b.grasp.icr_quality);
  }
}

TEST(GraspMotionPlanner, StartInCollisionIsRejected) {
  sj::PlanningProblem problem(context(), sj::SceneCell::default_cell());
  // Find a configuration that collides (the hand pushed through the table, say) by search.
  igmp::Rng rng(3);
  const sj::Arm& arm = context().robot().right_arm;
  sj::Arm::Configuration colliding;
  do {
    colliding = igmp::uniform_in_box(rng, arm.lower_limits(), arm.upper_limits());
  } while (problem.checker().is_valid(colliding));
  const auto result = problem.solve(colliding, sj::start_fingers(context().robot().hand),
                                    igmp::StopCondition::iteration_limit(10));
  EXPECT_EQ(result.status, igmp::Status::kInvalidStart);
  EXPECT_TRUE(result.path.empty());
}

TEST(GraspMotionPlanner, StatisticsAddUp) {
  sj::PlanningProblem problem(context(), sj::SceneCell::default_cell());
  const auto result = problem.solve(igmp::StopCondition::iteration_limit(kIterationBudget));
  ASSERT_TRUE(result.solved());
  const auto& s = result.statistics;
  EXPECT_GE(s.goals_found, 1u);
  EXPECT_GE(s.goal_attempts, s.goals_found);
  EXPECT_GE(s.ik_calls, s.goals_found);
  EXPECT_EQ(s.goal_attempts, s.hand_samples_rejected + s.map_rejections + s.ik_calls);
  EXPECT_EQ(s.ik_calls, s.ik_failures + s.collision_rejections + s.grasp_rejections +
                            s.closing_rejections + s.goals_found);
  double phases = 0.0;
  for (std::size_t p = 0; p < igmp::kPhaseCount; ++p)
    phases += s.phases.seconds(static_cast<igmp::Phase>(p));
  EXPECT_NEAR(phases, s.seconds_total, 1e-9 + 1e-6 * s.seconds_total);
}

}  // namespace
