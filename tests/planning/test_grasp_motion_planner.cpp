// The integrated planner (thesis Alg. 1-3) on SpaceJustin in all eight scene cells of chapter 6,
// with both variants. Statistical (success over fixed seeds): every returned path is re-validated
// 4x finer than planning, and its grasp re-verified as force closure with the reported quality by
// an independent hull evaluation.
#include <gtest/gtest.h>

#include "planning/spacejustin_test_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <tuple>

#include "igmp/grasp/quality.hpp"
#include "igmp/models/spacejustin/planning.hpp"
#include "test_support/thrown_argument.hpp"

namespace {

namespace sj = igmp::spacejustin;

#ifdef IGMP_SANITIZED
constexpr int kSeeds = 4;  // the sanitizer build re-runs seeds 1-4 (it is several times slower)
#else
constexpr int kSeeds = 20;
#endif

// Verified successes out of seeds 1-20 (iteration budget below; the runs are deterministic) with
// this test's checks and the problem settings used here (5 mm object margin, 2 mm hand margin,
// 0.25 m retreat chains along the approach axis and along world -x, PCA-RRT drawing both main-axis
// rolls, goal trees extending toward local samples on every turn (probability 1, sigma 0.4 rad,
// around their newest quarter of nodes), up to 64 hand-pose draws per findGoal before the first
// goal, the open hand tested before IK, 1000000 iterations, the start the home posture (-95, 10,
// -110, -115, -10, 60, 0) deg), minus one as a margin. The target is >= 19 of 20 on every cell:
// all 16 cell/variant pairs solve 20 of 20, and every solved run passes the re-check. The counts
// are what the planner does, so a regression fails this test (the margin of one is applied where
// the test computes `required`); a cell with a count of 0 is reported as skipped, not asserted.
int measured_successes(std::size_t cell, sj::PlannerVariant variant) {
  //                                  cap  pca      cell
  static constexpr int kTable[8][2] = {{20, 20},   // tabletop-free-can
                                       {20, 20},   // tabletop-free-bottle
                                       {20, 20},   // tabletop-obstacles-can
                                       {20, 20},   // tabletop-obstacles-bottle
                                       {20, 20},   // cupboard-free-can
                                       {20, 20},   // cupboard-free-bottle
                                       {20, 20},   // cupboard-obstacles-can
                                       {20, 20}};  // cupboard-obstacles-bottle
  return kTable[cell][variant == sj::PlannerVariant::kCapRrt ? 0 : 1];
}
// A deterministic budget (no wall clock in tests): iterations of Alg. 1. A run solved within a
// smaller budget solves identically within a larger one (test SolvedRunIsTheSameInAnyLargerBudget),
// so only the hard runs pay for it. The most iterations a solved run needs is 12624 (CAP-RRT,
// cupboard bottle with obstacles, seed 3; the thesis allowed 100 s per query); PCA-RRT's most is
// 32892 (cupboard can with obstacles, seed 19; next 7363). Before the fingers' reach test before
// IK: 14958 and 6736; with the goal trees' local samples on half of their turns:
// 20715 and 12655; before the local samples around the goal trees' newest nodes:
// 26185 and 11900; before the open-hand test before IK: 38562 and 40049; before
// first_goal_pose_draws CAP-RRT needed 222436, before the goal trees' local sampling 404823. A
// failed run would cost the whole budget: 30-140 s at the rates of those two runs (12624
// iterations in 0.37 s, 32892 in 4.7 s, on the 2-core machine with nothing else running).
constexpr std::uint64_t kIterationBudget = 1'000'000;

const sj::PlanningContext& context() { return igmp::test::shared_planning_context(); }

/// Re-checks a solved result independently of the planner's own bookkeeping. Returns an empty
/// string when every check holds, else what failed (so a failed re-check can be counted as a
/// failed run and reported, rather than aborting the statistics).
std::string verify_result(sj::PlanningProblem& problem, const sj::PlanningProblem::Result& result,
                          const sj::Arm::Configuration& start) {
#define IGMP_CHECK(condition, what)                                   \
  do {                                                                \
    if (!(condition)) return std::string(what) + " (" #condition ")"; \
  } while (false)
  const sj::Robot& robot = context().robot();
  IGMP_CHECK(!result.path.empty(), "empty path");
  IGMP_CHECK(result.approach_begin < result.path.size(), "approach index");
  IGMP_CHECK(result.path.front().arm == start, "path does not begin at the start");
  const auto open = sj::start_fingers(robot.hand);

  // 1. The arm path, 4x finer than the planning resolution, fingers open.
  auto collision = problem.settings().collision;
  collision.motion_resolution /= 4.0;
  collision.object_padding = 0.0;  // the exact geometry, not the planner's safety margins
  collision.obstacle_padding = 0.0;
  collision.hand_obstacle_padding = 0.0;
  igmp::SpaceJustinChecker fine(robot, problem.scene(), collision);
  for (std::size_t i = 0; i < result.approach_begin; ++i) {
    for (std::size_t f = 0; f < open.size(); ++f)
      IGMP_CHECK(result.path[i].fingers[f] == open[f], "fingers move during the arm motion");
    IGMP_CHECK(fine.is_valid_motion(result.path[i].arm, result.path[i + 1].arm),
               "segment " + std::to_string(i) + " collides at 4x the planning resolution");
  }
  // 2. The finger closing motion at the goal: arm fixed, fingertips may touch the object.
  const sj::Arm::Configuration& goal = result.path[result.approach_begin].arm;
  for (std::size_t i = result.approach_begin + 1; i < result.path.size(); ++i) {
    IGMP_CHECK(result.path[i].arm == goal, "arm moves while the fingers close");
    igmp::SpaceJustinChecker::FingerSet fingers;
    for (std::size_t f = 0; f < fingers.size(); ++f) fingers[f] = result.path[i].fingers[f];
    IGMP_CHECK(fine.is_valid_grasp(goal, fingers), "closing waypoint " + std::to_string(i));
  }
  // 3. The arm reaches the hand pose of the grasp (IK tolerances 1e-4 m, 1e-3 rad).
  const Eigen::Isometry3d world_T_hand =
      problem.scene().world_T_object * result.grasp.object_T_hand;
  const Eigen::Isometry3d reached = robot.right_arm.tool_pose(goal);
  IGMP_CHECK((reached.translation() - world_T_hand.translation()).norm() < 2e-4, "IK position");
  IGMP_CHECK(Eigen::AngleAxisd(reached.linear().transpose() * world_T_hand.linear()).angle() < 2e-3,
             "IK orientation");
  // 4. The grasp: force closure with the reported epsilon quality (independent hull evaluation),
  //    at least 3 contacts, each inside its region, the fingertip at its contact.
  std::vector<std::uint32_t> contacts;
  for (std::size_t f = 0; f < result.grasp.fingers.size(); ++f) {
    const auto& finger = result.grasp.fingers[f];
    if (!finger.in_contact) continue;
    contacts.push_back(finger.point);
    IGMP_CHECK(
        std::find(finger.region.begin(), finger.region.end(), finger.point) != finger.region.end(),
        "contact outside its region, finger " + std::to_string(f));
    const Eigen::Vector3d tip_object =
        result.grasp.object_T_hand *
        (robot.hand.finger_base(f) * robot.hand.fingertip(f, finger.joints));
    IGMP_CHECK((tip_object - finger.contact_point).norm() < 0.02,
               "fingertip away from its contact, finger " + std::to_string(f));
    IGMP_CHECK(result.path.back().fingers[f] == finger.joints, "final posture is not the grasp");
  }
  IGMP_CHECK(contacts.size() >= 3u, "fewer than 3 contacts");
  igmp::GraspAnalyzer analyzer(problem.settings().grasp.wrench);
  const igmp::GraspQuality quality = analyzer.evaluate(problem.pointshell(), contacts);
  IGMP_CHECK(quality.force_closure, "grasp is not force closure");
  IGMP_CHECK(std::abs(quality.epsilon - result.grasp.epsilon_quality) <= 1e-9,
             "reported epsilon differs from the re-computed one");
  IGMP_CHECK(result.grasp.epsilon_quality >=
                 problem.settings().grasp.qs * result.grasp.prototype_quality - 1e-12,
             "quality below qs * Q");
  double q_icr = 1.0;
  for (const auto& finger : result.grasp.fingers)
    if (finger.in_contact) q_icr *= static_cast<double>(finger.region.size());
  IGMP_CHECK(result.grasp.icr_quality == q_icr, "Q_ICR is not the product of region sizes (3.1)");
  IGMP_CHECK(result.grasp.icr_quality >= problem.settings().planner.min_icr_quality,
             "Q_ICR below minICRquality");
#undef IGMP_CHECK
  return {};
}

using CellAndVariant = std::tuple<std::size_t, sj::PlannerVariant>;

class PlannerOnEveryCell : public ::testing::TestWithParam<CellAndVariant> {};

TEST_P(PlannerOnEveryCell, SucceedsWithVerifiedPathsOnFixedSeeds) {
  const auto [cell_index, variant] = GetParam();
  const sj::SceneCell cell = sj::SceneCell::all()[cell_index];
  const int measured = measured_successes(cell_index, variant);
  // Of kSeeds seeds at least this many must succeed, given `measured` of 20 (minus the margin).
  const int required = std::max(0, kSeeds - (20 - std::max(0, measured - 1)));
  if (required == 0)
    GTEST_SKIP()
        << cell.name() << " " << sj::to_string(variant) << ": measured " << measured
        << "/20 verified successes; below the issue's 19/20 target (see the comment above)";
  int successes = 0, rejected_by_recheck = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    sj::ProblemSettings settings;
    settings.variant = variant;
    settings.planner.seed = static_cast<std::uint64_t>(seed);
    sj::PlanningProblem problem(context(), cell, settings);
    const auto start = context().robot().right_arm.home();
    const auto result = problem.solve(start, sj::start_fingers(context().robot().hand),
                                      igmp::StopCondition::iteration_limit(kIterationBudget));
    if (!result.solved()) {
      std::printf("  %s %s seed %d: %s after %llu iterations, %zu goals\n", cell.name().c_str(),
                  std::string(sj::to_string(variant)).c_str(), seed,
                  std::string(igmp::to_string(result.status)).c_str(),
                  static_cast<unsigned long long>(result.statistics.iterations),
                  result.statistics.goals_found);
      continue;
    }
    // A solved run counts only when its path and grasp pass the independent re-checks.
    const std::string problem_found = verify_result(problem, result, start);
    if (!problem_found.empty()) {
      std::printf("  %s %s seed %d: solved, but the re-check failed: %s\n", cell.name().c_str(),
                  std::string(sj::to_string(variant)).c_str(), seed, problem_found.c_str());
      ++rejected_by_recheck;
      continue;
    }
    ++successes;
  }
  EXPECT_GE(successes, required) << cell.name() << " " << sj::to_string(variant) << ": "
                                 << successes << " of " << kSeeds << " seeds ("
                                 << rejected_by_recheck << " solved runs failed the re-check)";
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

// The iteration limit counts Alg. 1's iterations only: a run solved in N iterations gives the same
// path within a budget of exactly N as within a large one, also when N is below the 100 shortcut
// attempts (post-processing keeps the deadline and cancel flags, not the iteration limit). The
// run: CAP-RRT with one hand-pose draw per findGoal and no open-hand test before IK
// (first_goal_pose_draws = 1, hand_pose_precheck = false: the settings under which this run shows
// the difference) and the look-up finger joints (refine_fingertips = false, the validGoal this
// run was found with), tabletop can with obstacles, seed 6, solved in 12 iterations; without vertex
// reduction the random shortcuts do all the shortening, so a shortcut phase cut at N attempts
// returns another path (when shortcut_path gets the planner's stop condition with its iteration
// limit: 14 waypoints instead of 13). Of the runs solved in under 100 iterations on the four
// tabletop cells (seeds 1-15, both variants, these settings) it is the only one that shows the
// difference; the others' paths need no random shortcut.
TEST(GraspMotionPlanner, SolvedRunIsTheSameInAnyLargerBudget) {
  sj::ProblemSettings settings;
  settings.variant = sj::PlannerVariant::kCapRrt;
  settings.planner.seed = 6;
  settings.planner.first_goal_pose_draws = 1;
  settings.planner.hand_pose_precheck = false;
  settings.grasp.refine_fingertips = false;
  settings.planner.shortcut_settings.vertex_reduction = false;
  const sj::SceneCell cell{sj::SceneKind::kTabletop, true, sj::ObjectKind::kSodaCan};
  sj::PlanningProblem large(context(), cell, settings);
  const auto a = large.solve(igmp::StopCondition::iteration_limit(kIterationBudget));
  ASSERT_TRUE(a.solved());
  const std::uint64_t needed = a.statistics.iterations;
  // Below the shortcut attempts, or the test would not exercise the case.
  ASSERT_LT(needed, settings.planner.shortcut_settings.max_attempts);
  sj::PlanningProblem exact(context(), cell, settings);
  const auto b = exact.solve(igmp::StopCondition::iteration_limit(needed));
  ASSERT_TRUE(b.solved());
  EXPECT_EQ(b.statistics.iterations, needed);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i].arm, b.path[i].arm);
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
  EXPECT_EQ(s.goal_attempts, s.hand_samples_rejected + s.map_rejections + s.hand_pose_rejections +
                                 s.reach_rejections + s.ik_calls);
  // Every pose the map lets through gets the open-hand test before IK (hand_pose_precheck), and
  // every pose that passes it the fingers' reach test (reach_precheck).
  EXPECT_EQ(s.hand_pose_checks, s.hand_pose_rejections + s.reach_checks);
  EXPECT_EQ(s.reach_checks, s.reach_rejections + s.ik_calls);
  EXPECT_GT(s.hand_pose_rejections, 0u);
  EXPECT_GT(s.reach_rejections, 0u);
  EXPECT_EQ(s.ik_calls, s.ik_failures + s.collision_rejections + s.grasp_rejections +
                            s.closing_rejections + s.goals_found);
  // Every goal tries each retreat chain (approach axis + world directions) at least once and at
  // most retreat_steps times.
  const auto& planner_settings = problem.settings().planner;
  const std::uint64_t chains = 1 + planner_settings.retreat_world_directions.size();
  EXPECT_GE(s.ik_calls_retreat, s.goals_found * chains);
  EXPECT_LE(s.ik_calls_retreat, s.goals_found * chains * planner_settings.retreat_steps);
  double phases = 0.0;
  for (std::size_t p = 0; p < igmp::kPhaseCount; ++p)
    phases += s.phases.seconds(static_cast<igmp::Phase>(p));
  EXPECT_NEAR(phases, s.seconds_total, 1e-9 + 1e-6 * s.seconds_total);
}

// The redraws of findGoal (Settings::first_goal_pose_draws), iteration by iteration: a run within
// k iterations is the first k iterations of any longer run (SolvedRunIsTheSameInAnyLargerBudget),
// so the counters' differences between budgets k - 1 and k are what iteration k did. Before the
// first goal an iteration draws until a pose passes the checks before IK (map, open hand, reach)
// and then calls IK once, or stops after first_goal_pose_draws rejections; after it, at most one
// draw.
// One problem serves every budget: CAP-RRT's sampler keeps no state between solves at its default
// failure_weight_factor of 1 (a PCA sampler would carry its region over).
TEST(GraspMotionPlanner, PosesAreRedrawnOnlyBeforeTheFirstGoal) {
  sj::ProblemSettings settings;
  settings.planner.first_goal_pose_draws = 16;
  const sj::SceneCell cell{sj::SceneKind::kCupboard, false, sj::ObjectKind::kSodaCan};
  sj::PlanningProblem problem(context(), cell, settings);
  igmp::GraspPlanStatistics before;
  int redrawn = 0, exhausted = 0, after_goal = 0;
  std::uint64_t hand_rejected_before_goal = 0, reach_rejected_before_goal = 0;
  for (std::uint64_t k = 1; k <= 600 && after_goal < 30; ++k) {
    const auto result = problem.solve(igmp::StopCondition::iteration_limit(k));
    const igmp::GraspPlanStatistics& now = result.statistics;
    ASSERT_EQ(now.iterations, k);
    const std::uint64_t draws = now.goal_attempts - before.goal_attempts;
    const std::uint64_t ik = now.ik_calls - before.ik_calls;
    const std::uint64_t rejected = (now.map_rejections - before.map_rejections) +
                                   (now.hand_pose_rejections - before.hand_pose_rejections) +
                                   (now.reach_rejections - before.reach_rejections);
    ASSERT_EQ(now.hand_samples_rejected, 0u);
    ASSERT_EQ(draws, rejected + ik) << "iteration " << k;
    ASSERT_LE(ik, 1u) << "iteration " << k;
    if (before.goals_found == 0) {
      ASSERT_LE(draws, settings.planner.first_goal_pose_draws) << "iteration " << k;
      // Fewer draws than allowed only when the last one went on to IK.
      if (draws > 0 && ik == 0) {
        ASSERT_EQ(draws, settings.planner.first_goal_pose_draws) << "iteration " << k;
      }
      redrawn += draws > 1;
      hand_rejected_before_goal += now.hand_pose_rejections - before.hand_pose_rejections;
      reach_rejected_before_goal += now.reach_rejections - before.reach_rejections;
      exhausted += draws == settings.planner.first_goal_pose_draws && ik == 0;
    } else {
      ASSERT_LE(draws, 1u) << "iteration " << k;
      after_goal += draws == 1;
    }
    before = now;
    if (result.solved()) break;
  }
  EXPECT_GT(redrawn, 0);                      // the loop redraws
  EXPECT_GT(exhausted, 0);                    // and gives up after first_goal_pose_draws
  EXPECT_GT(hand_rejected_before_goal, 0u);   // the open-hand test's rejections are redrawn too
  EXPECT_GT(reach_rejected_before_goal, 0u);  // and the reach test's
  EXPECT_EQ(after_goal, 30);  // goal search goes on after the first goal, one draw at a time
}

// The goal trees' local samples are drawn around the newest nodes: the window is the smallest
// count that covers the fraction of the tree, never empty, never more than the tree, and the
// whole tree at fraction 1 (the draw is then the one of every node alike, as before the window).
TEST(GraspMotionPlanner, NewestNodeWindowIsTheSmallestCoveringCount) {
  constexpr std::uint64_t kScale = 1'000'000'000'000;
  for (const double fraction : {1e-12, 1e-6, 0.07, 0.1, 0.14, 0.25, 0.5, 0.999, 1.0}) {
    for (std::size_t n = 1; n <= 300; ++n) {
      const std::size_t k = igmp::detail::newest_node_count(n, fraction);
      ASSERT_GE(k, 1u) << n << " " << fraction;
      ASSERT_LE(k, n) << n << " " << fraction;
      // Covers the fraction: k >= fraction * n, i.e. k * 1e12 >= fraction * 1e12 * n in integers.
      const auto scaled = static_cast<std::uint64_t>(std::llround(fraction * 1e12));
      ASSERT_GE(k * kScale, scaled * n) << n << " " << fraction;
      // Smallest such count (k - 1 would not cover it), unless the floor of 1 decides.
      if (k > 1) {
        ASSERT_LT((k - 1) * kScale, scaled * n) << n << " " << fraction;
      }
    }
  }
  EXPECT_EQ(igmp::detail::newest_node_count(1000, 1.0), 1000u);
  EXPECT_EQ(igmp::detail::newest_node_count(1000, 0.25), 250u);
  EXPECT_EQ(igmp::detail::newest_node_count(1001, 0.25), 251u);
  EXPECT_EQ(igmp::detail::newest_node_count(3, 0.25), 1u);
  EXPECT_EQ(igmp::detail::newest_node_count(100, 0.07), 7u);  // 0.07 * 100 is 7.000000000000001
}

// The local samples' centres come from the newest end of the tree (nodes are numbered in the order
// they were added), and every node of that window is drawn.
TEST(GraspMotionPlanner, NewestNodeIndexIsDrawnFromTheNewestEnd) {
  igmp::Rng rng(7);
  for (const auto& [n, fraction, first] :
       {std::tuple<std::size_t, double, std::size_t>{100, 0.25, 75},
        {101, 0.25, 75},
        {10, 1.0, 0},
        {1, 0.25, 0},
        {7, 1e-12, 6}}) {
    std::vector<int> hits(n, 0);
    for (int draw = 0; draw < 4000; ++draw) {
      const std::size_t i = igmp::detail::newest_node_index(n, fraction, rng);
      ASSERT_LT(i, n);
      ASSERT_GE(i, first) << n << " " << fraction;
      ++hits[i];
    }
    for (std::size_t i = first; i < n; ++i)
      EXPECT_GT(hits[i], 0) << n << " " << fraction << " " << i;
  }
}

TEST(GraspMotionPlanner, BadSettingsAreNamed) {
  auto argument_of = [](const igmp::GraspMotionPlannerSettings& settings) {
    return igmp::test::thrown_argument([&] { settings.validate(); });
  };
  igmp::GraspMotionPlannerSettings ok = sj::default_planner_settings();
  EXPECT_EQ(argument_of(ok), igmp::test::kNoThrow);
  ASSERT_EQ(ok.retreat_world_directions.size(), 1u);
  auto bad = ok;
  bad.retreat_world_directions.push_back(Eigen::Vector3d::Zero());
  EXPECT_EQ(argument_of(bad), "settings.retreat_world_directions[1]");
  bad = ok;
  bad.retreat_world_directions[0].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(argument_of(bad), "settings.retreat_world_directions[0]");
  bad = ok;
  bad.retreat_world_directions[0].x() = 1e200;  // finite, but its norm overflows
  EXPECT_EQ(argument_of(bad), "settings.retreat_world_directions[0]");
  bad = ok;
  bad.retreat_distance = -0.1;
  EXPECT_EQ(argument_of(bad), "settings.retreat_distance");
  bad = ok;
  bad.range = 0.0;
  EXPECT_EQ(argument_of(bad), "settings.range");
  bad = ok;
  bad.goal_local_probability = 1.5;
  EXPECT_EQ(argument_of(bad), "settings.goal_local_probability");
  bad.goal_local_probability = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(argument_of(bad), "settings.goal_local_probability");
  bad = ok;
  bad.goal_local_sigma = 0.0;
  EXPECT_EQ(argument_of(bad), "settings.goal_local_sigma");
  for (const double fraction : {0.0, -0.25, 1.0 + 1e-9, std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::infinity()}) {
    bad = ok;
    bad.goal_local_recent_fraction = fraction;
    EXPECT_EQ(argument_of(bad), "settings.goal_local_recent_fraction") << fraction;
  }
  for (const double fraction : {1.0, 1e-12}) {  // the interval's closed end, and a tiny fraction
    igmp::GraspMotionPlannerSettings good = ok;
    good.goal_local_recent_fraction = fraction;
    EXPECT_NO_THROW(good.validate()) << fraction;
  }
  bad = ok;
  bad.first_goal_pose_draws = 0;
  EXPECT_EQ(argument_of(bad), "settings.first_goal_pose_draws");
  bad.first_goal_pose_draws = igmp::GraspMotionPlannerSettings::kMaxFirstGoalPoseDraws + 1;
  EXPECT_EQ(argument_of(bad), "settings.first_goal_pose_draws");
  bad.first_goal_pose_draws = igmp::GraspMotionPlannerSettings::kMaxFirstGoalPoseDraws;
  EXPECT_EQ(argument_of(bad), igmp::test::kNoThrow);
  // The planner refuses them too, when solve() builds it, before any planning.
  sj::ProblemSettings problem_settings;
  problem_settings.planner.retreat_world_directions = {Eigen::Vector3d::Zero()};
  sj::PlanningProblem problem(context(), sj::SceneCell::default_cell(), problem_settings);
  EXPECT_THROW((void)problem.solve(igmp::StopCondition::iteration_limit(10)),
               igmp::InvalidArgumentError);
}

}  // namespace
